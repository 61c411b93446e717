#include "kingen/derive/kernels.hpp"

#include "kingen/derive/chain_walker.hpp"
#include "kingen/derive/closure.hpp"
#include "kingen/derive/differentiate.hpp"
#include "kingen/derive/jacobian.hpp"
#include "kingen/derive/orientation.hpp"
#include "kingen/derive/program.hpp"
#include "kingen/symbolic/is_a.hpp"
#include "kingen/symbolic/select.hpp"
#include "kingen/symbolic/stable_order.hpp"
#include "kingen/symbolic/temporary.hpp"
#include "kingen/model/transform.hpp"

namespace kingen::derive {
namespace {

// Parameter folding: fixed parameters become their exact values before anything is derived, so that
// cos(alpha) with alpha = pi/2 folds to 0 like any literal.
std::vector<model::Motion> fold_fixed(const model::Model& model, std::vector<model::Motion> motions) {
    const GiNaC::exmap values = model.fixed_parameter_values();
    for (model::Motion& m : motions) {
        m.amount = m.amount.subs(values);
        for (GiNaC::ex& a : m.axis) a = a.subs(values);
    }
    return motions;
}

// A program walked along the chain to a target, with the walker's results at hand.
struct Walk {
    Program program;
    ChainWalker walker;

    Walk(const model::Model& model, const std::vector<model::Motion>& motions, const Pose& start = Pose::identity())
        : program(joint_symbols(model)), walker(program, joint_symbols(model), start) {
        walker.apply_all(fold_fixed(model, motions));
    }
};

std::vector<GiNaC::ex> pose_entries(const Pose& pose) {
    std::vector<GiNaC::ex> out;
    for (int i = 0; i < 3; ++i) {
        for (int j = 0; j < 3; ++j) out.push_back(pose.R[i][j]);
        out.push_back(pose.p[i]);
    }
    for (int j = 0; j < 4; ++j) out.push_back(j == 3 ? 1 : 0);
    return out;
}

std::vector<GiNaC::ex> jacobian_entries(const Jacobian& j, int dof) {
    std::vector<GiNaC::ex> out;
    for (int row = 0; row < 6; ++row)
        for (int col = 0; col < dof; ++col) out.push_back(row < 3 ? j.linear[col][row] : j.angular[col][row - 3]);
    return out;
}

// The kernel of `kind` for `target` with the program's steps and the entries of each output in signature order.
ir::Kernel finish(const model::Model& model, ir::KernelKind kind, std::string target, std::string summary,
                  const Program& program, std::vector<std::vector<GiNaC::ex>> entries) {
    ir::Kernel k;
    k.kind = kind;
    k.target = std::move(target);
    k.summary = std::move(summary);
    k.steps = program.steps();
    for (std::size_t i = 0; i < entries.size(); ++i)
        k.outputs.push_back(ir::make_output(kind, i, model.dof(), model.constraint_count(), std::move(entries[i])));
    return k;
}

// "frame 'x'", and the link's name in the robot description where that differs (printable characters only: the
// summary becomes a comment).
std::string frame_named(const model::Frame& f) {
    if (f.original_name == f.name) return "frame '" + f.name + "'";
    std::string original;
    for (const char c : f.original_name) original += c >= 0x20 && c < 0x7f ? c : '?';
    return "frame '" + f.name + "' (link '" + original + "')";
}

std::string describe(const model::Model& model, const model::Target& t) {
    return t.kind == model::Target::Kind::frame ? "the origin of " + frame_named(model.frames[t.index])
                                                : "point '" + model.points[t.index].name + "'";
}

}  // namespace

std::vector<GiNaC::symbol> joint_symbols(const model::Model& model) {
    std::vector<GiNaC::symbol> out;
    for (const model::Joint& j : model.joints) out.push_back(j.symbol);
    return out;
}

std::vector<GiNaC::symbol> velocity_symbols(const model::Model& model) {
    std::vector<GiNaC::symbol> out;
    for (const model::Joint& j : model.joints) out.push_back(j.velocity);
    return out;
}

std::vector<model::Motion> motions_to_frame(const model::Model& model, int frame) {
    std::vector<model::Motion> motions;
    for (int f : model.path_from_root(frame))
        motions.insert(motions.end(), model.frames[f].motions.begin(), model.frames[f].motions.end());
    return motions;
}

std::vector<model::Motion> motions_from_frame(const model::Model& model, int point) {
    const model::Point& p = model.points[point];
    std::vector<model::Motion> motions;
    for (int k = 0; k < 3; ++k) motions.push_back(model::translation(k, p.at[k], model.frames[p.frame].where));
    return motions;
}

std::vector<model::Motion> motions_to_point(const model::Model& model, int point) {
    std::vector<model::Motion> motions = motions_to_frame(model, model.points[point].frame);
    const std::vector<model::Motion> offset = motions_from_frame(model, point);
    motions.insert(motions.end(), offset.begin(), offset.end());
    return motions;
}

std::vector<model::Motion> motions_to(const model::Model& model, const model::Target& t) {
    return t.kind == model::Target::Kind::frame ? motions_to_frame(model, t.index) : motions_to_point(model, t.index);
}

ir::Kernel pose_kernel(const model::Model& model, int frame) {
    const std::string& name = model.frames[frame].name;
    const std::string summary = "H_world^" + name + ": the pose of " + frame_named(model.frames[frame]) + " in world coordinates";
    if (static_cast<int>(model.path_from_root(frame).size()) <= straight_line_depth) {
        Walk w(model, motions_to_frame(model, frame));
        return finish(model, ir::KernelKind::pose, name, summary, w.program, {pose_entries(w.walker.pose())});
    }
    // H_world^parent · H_parent^frame, H_world^parent from the parent's kernel.
    const std::string& parent = model.frames[model.frames[frame].parent].name;
    ir::Base base{ir::KernelKind::pose, parent, {}};
    Pose start;
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) {
            base.entries.push_back(symbolic::make_temporary("H_world_" + parent + "_" + std::to_string(i) + std::to_string(j)));
            if (i < 3) (j < 3 ? start.R[i][j] : start.p[i]) = base.entries.back();
        }
    Walk w(model, model.frames[frame].motions, start);
    ir::Kernel k = finish(model, ir::KernelKind::pose, name,
                          summary + ", H_world^" + parent + " (" + base.name() + ") times H_" + parent + "^" + name, w.program,
                          {pose_entries(w.walker.pose())});
    k.base = std::move(base);
    return k;
}

ir::Kernel position_kernel(const model::Model& model, int point) {
    Walk w(model, motions_to_point(model, point));
    const Vec3& p = w.walker.position();
    const std::string& name = model.points[point].name;
    return finish(model, ir::KernelKind::position, name, "The world position of point '" + name + "'", w.program,
                  {{p[0], p[1], p[2]}});
}

ir::Kernel jacobian_kernel(const model::Model& model, const model::Target& t) {
    Walk w(model, motions_to(model, t));
    const Jacobian j = geometric_jacobian(w.program, w.walker.events(), model.dof());
    return finish(model, ir::KernelKind::jacobian, model.name_of(t),
                  "The geometric Jacobian [J_v; J_w] of " + describe(model, t) + ", world coordinates", w.program,
                  {jacobian_entries(j, model.dof())});
}

ir::Kernel body_jacobian_kernel(const model::Model& model, int frame) {
    Walk w(model, motions_to_frame(model, frame));
    const Jacobian j = geometric_jacobian(w.program, w.walker.events(), model.dof());
    const Mat3 R = w.walker.pose().R;
    // [R^T J_v; R^T J_w]: each column expressed in the frame's own axes.
    Jacobian body{j.position, {}, {}};
    for (int c = 0; c < model.dof(); ++c) {
        Vec3 v, a;
        for (int i = 0; i < 3; ++i) {
            v[i] = w.program.bind(R[0][i] * j.linear[c][0] + R[1][i] * j.linear[c][1] + R[2][i] * j.linear[c][2]);
            a[i] = w.program.bind(R[0][i] * j.angular[c][0] + R[1][i] * j.angular[c][1] + R[2][i] * j.angular[c][2]);
        }
        body.linear.push_back(v);
        body.angular.push_back(a);
    }
    const std::string& name = model.frames[frame].name;
    return finish(model, ir::KernelKind::body_jacobian, name,
                  "The geometric Jacobian of frame '" + name + "' in its own coordinates", w.program,
                  {jacobian_entries(body, model.dof())});
}

ir::Kernel jacobian_dot_qdot_kernel(const model::Model& model, const model::Target& t) {
    Walk w(model, motions_to(model, t));
    const auto a = jacobian_dot_qdot(w.program, w.walker.events(), velocity_symbols(model));
    return finish(model, ir::KernelKind::jacobian_dot_qdot, model.name_of(t),
                  "J̇(q, q̇)·q̇ of " + describe(model, t) + ", world coordinates", w.program, {{a.begin(), a.end()}});
}

ir::Kernel pose_and_jacobian_kernel(const model::Model& model, const model::Target& t) {
    Walk w(model, motions_to(model, t));
    const Jacobian j = geometric_jacobian(w.program, w.walker.events(), model.dof());
    std::vector<GiNaC::ex> J = jacobian_entries(j, model.dof());
    if (t.kind == model::Target::Kind::point)
        return finish(model, ir::KernelKind::position_and_jacobian, model.name_of(t),
                      "The position x and the Jacobian J of " + describe(model, t) + ", sharing all work", w.program,
                      {{j.position[0], j.position[1], j.position[2]}, std::move(J)});
    Pose pose = w.walker.pose();
    pose.p = j.position;  // the Jacobian's suffix sums already add up to the position
    return finish(model, ir::KernelKind::pose_and_jacobian, model.name_of(t),
                  "The pose H and the Jacobian J of " + describe(model, t) + ", sharing all work", w.program,
                  {pose_entries(pose), std::move(J)});
}

namespace {

ir::KernelKind orientation_kind(const Parametrisation& as) {
    switch (as.kind) {
        case Parametrisation::Kind::quaternion: return ir::KernelKind::quaternion;
        case Parametrisation::Kind::axis_angle: return ir::KernelKind::axis_angle;
        case Parametrisation::Kind::euler:
        case Parametrisation::Kind::rpy: break;
    }
    return ir::KernelKind::euler_angles;
}

// Binds the branches and condition operands of every select before the select itself, so that nested
// selects (Shepperd's case analysis) share their candidates instead of repeating them.
struct BindBranches : GiNaC::map_function {
    Program& program;
    explicit BindBranches(Program& p) : program(p) {}
    GiNaC::ex operator()(const GiNaC::ex& e) override {
        if (GiNaC::is_a<GiNaC::relational>(e)) return e.map(*this);
        if (is_ex_the_function(e, symbolic::select)) return program.bind(symbolic::select(e.op(0).map(*this), (*this)(e.op(1)), (*this)(e.op(2))));
        if (!e.has(symbolic::select(GiNaC::wild(0), GiNaC::wild(1), GiNaC::wild(2)))) return program.bind(e);
        if (!symbolic::is_a<GiNaC::add>(e) && !symbolic::is_a<GiNaC::mul>(e)) return program.bind(e.map(*this));
        // Temporaries are numbered in creation order: visit operands in stable order, not GiNaC's.
        GiNaC::ex combined = symbolic::is_a<GiNaC::add>(e) ? 0 : 1;
        for (const GiNaC::ex& operand : symbolic::sorted_operands(e))
            combined = symbolic::is_a<GiNaC::add>(e) ? combined + (*this)(operand) : combined * (*this)(operand);
        return program.bind(combined);
    }
};

}  // namespace

ir::Kernel orientation_kernel(const model::Model& model, const model::OrientationOutput& o) {
    Walk w(model, motions_to_frame(model, o.frame));
    const Pose pose = w.walker.pose();
    GiNaC::matrix R(3, 3);
    for (unsigned i = 0; i < 3; ++i)
        for (unsigned j = 0; j < 3; ++j) R(i, j) = pose.R[i][j];
    const Inverse inv = inverse(o.as, R);
    // Where there is a singular set, select its convention when the distance to it is below precision.
    const GiNaC::ex distance = w.program.bind(inv.distance);
    const GiNaC::ex singular = inv.singular.empty() ? GiNaC::ex() : GiNaC::ex(distance < ir::precision());
    std::vector<GiNaC::ex> angles;
    for (std::size_t n = 0; n < inv.robust.size(); ++n) {
        const GiNaC::ex regular = inv.robust[n].subs(inv.distance == distance);
        const bool same = singular.is_zero() || inv.singular[n].is_equal(inv.robust[n]);
        BindBranches bind(w.program);
        angles.push_back(bind(same ? regular : symbolic::select(singular, inv.singular[n].subs(inv.distance == distance), regular)));
    }
    const std::string& name = model.frames[o.frame].name;
    const std::string& as = model::to_string(o.as);
    std::string list;
    for (const std::string& c : components(o.as)) list += (list.empty() ? "" : ", ") + c;
    ir::Kernel k = finish(model, orientation_kind(o.as), name,
                          "The orientation of frame '" + name + "' as " + as + " (" + list + ")", w.program, {angles});
    k.variant = as;
    k.flag = singular;
    return k;
}

namespace {

// Φ and its Jacobian in one program: column j is the derivative along q_j.
struct Constraints {
    Program program;
    std::vector<GiNaC::ex> phi;
    std::vector<std::vector<GiNaC::ex>> columns;

    explicit Constraints(const model::Model& model) : program(joint_symbols(model)) {
        model::Model folded = model;  // loops fold fixed parameters like every other kernel
        for (model::Frame& f : folded.frames) f.motions = fold_fixed(model, f.motions);
        for (model::Point& p : folded.points)
            for (GiNaC::ex& x : p.at) x = x.subs(model.fixed_parameter_values());
        phi = closures(program, folded);
    }

    void differentiate(const model::Model& model) {
        for (const model::Joint& j : model.joints) columns.push_back(directional_derivative(program, phi, {{j.symbol, 1}}));
    }

    std::vector<GiNaC::ex> jacobian(int dof) const {
        std::vector<GiNaC::ex> out;
        for (std::size_t i = 0; i < phi.size(); ++i)
            for (int j = 0; j < dof; ++j) out.push_back(columns[j][i]);
        return out;
    }
};

}  // namespace

ir::Kernel constraints_kernel(const model::Model& model) {
    Constraints c(model);
    return finish(model, ir::KernelKind::constraints, "",
                  "Phi(q): the closure constraints of every loop, zero when the loops are closed", c.program, {c.phi});
}

ir::Kernel constraint_jacobian_kernel(const model::Model& model) {
    Constraints c(model);
    c.differentiate(model);
    return finish(model, ir::KernelKind::constraint_jacobian, "", "Phi_q(q) = dPhi/dq", c.program,
                  {c.jacobian(model.dof())});
}

ir::Kernel constraint_bias_kernel(const model::Model& model) {
    Constraints c(model);
    c.differentiate(model);
    // d/dt (Phi_q q̇) with q̈ = 0: the directional derivative of Phi_q·q̇ along q̇.
    std::vector<GiNaC::ex> product;
    for (std::size_t i = 0; i < c.phi.size(); ++i) {
        GiNaC::ex sum = 0;
        for (int j = 0; j < model.dof(); ++j) sum += c.columns[j][i] * model.joints[j].velocity;
        product.push_back(c.program.bind(sum));
    }
    GiNaC::exmap along;
    for (const model::Joint& j : model.joints) along[j.symbol] = j.velocity;
    const std::vector<GiNaC::ex> bias = directional_derivative(c.program, product, along);
    return finish(model, ir::KernelKind::constraint_bias, "",
                  "Phi_q_dot(q, q̇)·q̇, the velocity-product term of the constraint accelerations", c.program, {bias});
}

std::vector<ir::Kernel> all_kernels(const model::Model& model) {
    std::vector<ir::Kernel> out;
    for (int f = 1; f < static_cast<int>(model.frames.size()); ++f) out.push_back(pose_kernel(model, f));  // parents first
    for (int p = 0; p < static_cast<int>(model.points.size()); ++p) out.push_back(position_kernel(model, p));
    for (const model::Target& t : model.jacobians) {
        out.push_back(jacobian_kernel(model, t));
        if (t.kind == model::Target::Kind::frame) out.push_back(body_jacobian_kernel(model, t.index));
        out.push_back(jacobian_dot_qdot_kernel(model, t));
        out.push_back(pose_and_jacobian_kernel(model, t));
    }
    for (const model::OrientationOutput& o : model.orientations) out.push_back(orientation_kernel(model, o));
    if (!model.loops.empty()) {
        out.push_back(constraints_kernel(model));
        out.push_back(constraint_jacobian_kernel(model));
        out.push_back(constraint_bias_kernel(model));
    }
    return out;
}

}  // namespace kingen::derive
