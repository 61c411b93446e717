#include "kingen/derive/kernel.hpp"

#include "kingen/derive/chain_walker.hpp"
#include "kingen/derive/closure.hpp"
#include "kingen/derive/differentiate.hpp"
#include "kingen/derive/jacobian.hpp"
#include "kingen/derive/orientation.hpp"
#include "kingen/derive/select.hpp"
#include "kingen/derive/stable_order.hpp"
#include "kingen/model/transform.hpp"

namespace kingen::derive {
namespace {

// Parameter folding: fixed parameters become their exact values before anything is derived, so that
// cos(alpha) with alpha = pi/2 folds to 0 like any literal.
GiNaC::exmap fixed_values(const model::Model& model) {
    GiNaC::exmap values;
    for (const model::Parameter& p : model.parameters)
        if (p.fixed) values[p.symbol] = p.value;
    return values;
}

std::vector<model::Motion> fold_fixed(const model::Model& model, std::vector<model::Motion> motions) {
    const GiNaC::exmap values = fixed_values(model);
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

    Walk(const model::Model& model, const std::vector<model::Motion>& motions)
        : program(joint_symbols(model)), walker(program, joint_symbols(model)) {
        walker.apply_all(fold_fixed(model, motions));
    }
};

Output pose_output(const Pose& pose) {
    Output out{"H", 4, 4, {}};
    for (int i = 0; i < 3; ++i) {
        for (int j = 0; j < 3; ++j) out.entries.push_back(pose.R[i][j]);
        out.entries.push_back(pose.p[i]);
    }
    for (int j = 0; j < 4; ++j) out.entries.push_back(j == 3 ? 1 : 0);
    return out;
}

Output jacobian_output(const Jacobian& j, int dof) {
    Output out{"J", 6, dof, {}, true};
    for (int row = 0; row < 6; ++row)
        for (int col = 0; col < dof; ++col) out.entries.push_back(row < 3 ? j.linear[col][row] : j.angular[col][row - 3]);
    return out;
}

std::string describe(const model::Model& model, const model::Target& t) {
    return t.kind == model::Target::Kind::frame ? "the origin of frame '" + model.frames[t.index].name + "'"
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

std::vector<model::Motion> motions_to_point(const model::Model& model, int point) {
    const model::Point& p = model.points[point];
    std::vector<model::Motion> motions = motions_to_frame(model, p.frame);
    for (int k = 0; k < 3; ++k) motions.push_back(model::translation(k, p.at[k], model.frames[p.frame].where));
    return motions;
}

std::vector<model::Motion> motions_to(const model::Model& model, const model::Target& t) {
    return t.kind == model::Target::Kind::frame ? motions_to_frame(model, t.index) : motions_to_point(model, t.index);
}

Kernel pose_kernel(const model::Model& model, int frame) {
    Walk w(model, motions_to_frame(model, frame));
    const Output H = pose_output(w.walker.pose());
    return {"pose_" + model.frames[frame].name, "H_world^" + model.frames[frame].name + ": the pose of frame '" +
            model.frames[frame].name + "' in world coordinates", false, w.program.steps(), {H}, {}};
}

Kernel position_kernel(const model::Model& model, int point) {
    Walk w(model, motions_to_point(model, point));
    const Vec3& p = w.walker.position();
    const std::string& name = model.points[point].name;
    return {"position_" + name, "the world position of point '" + name + "'", false, w.program.steps(),
            {{"x", 3, 1, {p[0], p[1], p[2]}}}, {}};
}

Kernel jacobian_kernel(const model::Model& model, const model::Target& t) {
    Walk w(model, motions_to(model, t));
    const Jacobian j = geometric_jacobian(w.program, w.walker.events(), model.dof());
    return {"jacobian_" + model.name_of(t), "the geometric Jacobian [J_v; J_w] of " + describe(model, t) +
            ", world coordinates", false, w.program.steps(), {jacobian_output(j, model.dof())}, {}};
}

Kernel body_jacobian_kernel(const model::Model& model, int frame) {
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
    return {"body_jacobian_" + name, "the geometric Jacobian of frame '" + name + "' in its own coordinates", false,
            w.program.steps(), {jacobian_output(body, model.dof())}, {}};
}

Kernel jacobian_dot_qdot_kernel(const model::Model& model, const model::Target& t) {
    Walk w(model, motions_to(model, t));
    const auto a = jacobian_dot_qdot(w.program, w.walker.events(), velocity_symbols(model));
    return {"jacobian_dot_qdot_" + model.name_of(t), "J̇(q, q̇)·q̇ of " + describe(model, t) + ", world coordinates",
            true, w.program.steps(), {{"a", 6, 1, {a.begin(), a.end()}}}, {}};
}

Kernel pose_and_jacobian_kernel(const model::Model& model, const model::Target& t) {
    Walk w(model, motions_to(model, t));
    const Jacobian j = geometric_jacobian(w.program, w.walker.events(), model.dof());
    const bool frame = t.kind == model::Target::Kind::frame;
    Output first;
    if (frame) {
        Pose pose = w.walker.pose();
        pose.p = j.position;  // the Jacobian's suffix sums already add up to the position
        first = pose_output(pose);
    } else {
        first = {"x", 3, 1, {j.position[0], j.position[1], j.position[2]}};
    }
    return {(frame ? "pose_and_jacobian_" : "position_and_jacobian_") + model.name_of(t),
            (frame ? "the pose H and the Jacobian J of " : "the position x and the Jacobian J of ") + describe(model, t) +
                ", sharing all work",
            false, w.program.steps(), {first, jacobian_output(j, model.dof())}, {}};
}

// Binds the branches and condition operands of every select before the select itself, so that nested
// selects (Shepperd's case analysis) share their candidates instead of repeating them.
struct BindBranches : GiNaC::map_function {
    Program& program;
    explicit BindBranches(Program& p) : program(p) {}
    GiNaC::ex operator()(const GiNaC::ex& e) override {
        if (GiNaC::is_a<GiNaC::relational>(e)) return e.map(*this);
        if (is_ex_the_function(e, select)) return program.bind(select(e.op(0).map(*this), (*this)(e.op(1)), (*this)(e.op(2))));
        if (!e.has(select(GiNaC::wild(0), GiNaC::wild(1), GiNaC::wild(2)))) return program.bind(e);
        if (!GiNaC::is_a<GiNaC::add>(e) && !GiNaC::is_a<GiNaC::mul>(e)) return program.bind(e.map(*this));
        // Temporaries are numbered in creation order: visit operands in stable order, not GiNaC's.
        GiNaC::ex combined = GiNaC::is_a<GiNaC::add>(e) ? 0 : 1;
        for (const GiNaC::ex& operand : sorted_operands(e))
            combined = GiNaC::is_a<GiNaC::add>(e) ? combined + (*this)(operand) : combined * (*this)(operand);
        return program.bind(combined);
    }
};

const GiNaC::symbol& precision() {
    static const GiNaC::symbol eps("eps");
    return eps;
}

Kernel orientation_kernel(const model::Model& model, const model::OrientationOutput& o) {
    Walk w(model, motions_to_frame(model, o.frame));
    const Pose pose = w.walker.pose();
    GiNaC::matrix R(3, 3);
    for (unsigned i = 0; i < 3; ++i)
        for (unsigned j = 0; j < 3; ++j) R(i, j) = pose.R[i][j];
    const Inverse inv = inverse(o.as, R);
    // Where there is a singular set, select its convention when the distance to it is below precision.
    const GiNaC::ex distance = w.program.bind(inv.distance);
    const GiNaC::ex singular = inv.singular.empty() ? GiNaC::ex() : GiNaC::ex(distance < precision());
    Output angles{"angles", static_cast<int>(inv.robust.size()), 1, {}};
    for (std::size_t n = 0; n < inv.robust.size(); ++n) {
        const GiNaC::ex regular = inv.robust[n].subs(inv.distance == distance);
        const bool same = singular.is_zero() || inv.singular[n].is_equal(inv.robust[n]);
        BindBranches bind(w.program);
        angles.entries.push_back(bind(same ? regular : select(singular, inv.singular[n].subs(inv.distance == distance), regular)));
    }
    const std::string& name = model.frames[o.frame].name;
    std::string list;
    for (const std::string& c : components(o.as)) list += (list.empty() ? "" : ", ") + c;
    Kernel k{"orientation_" + name + "_" + o.as, "the orientation of frame '" + name + "' as " + o.as + " (" + list + ")",
             false, w.program.steps(), {angles}, {}};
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
            for (GiNaC::ex& x : p.at) x = x.subs(fixed_values(model));
        phi = closures(program, folded);
    }

    void differentiate(const model::Model& model) {
        for (const model::Joint& j : model.joints) columns.push_back(directional_derivative(program, phi, {{j.symbol, 1}}));
    }

    Output jacobian(int dof) const {
        Output out{"Phi_q", static_cast<int>(phi.size()), dof, {}, true};
        for (std::size_t i = 0; i < phi.size(); ++i)
            for (int j = 0; j < dof; ++j) out.entries.push_back(columns[j][i]);
        return out;
    }
};

}  // namespace

Kernel constraints_kernel(const model::Model& model) {
    Constraints c(model);
    return {"constraints", "Phi(q): the closure constraints of every loop, zero when the loops are closed", false,
            c.program.steps(), {{"Phi", static_cast<int>(c.phi.size()), 1, c.phi}}, {}};
}

Kernel constraint_jacobian_kernel(const model::Model& model) {
    Constraints c(model);
    c.differentiate(model);
    return {"constraint_jacobian", "Phi_q(q) = dPhi/dq", false, c.program.steps(), {c.jacobian(model.dof())}, {}};
}

Kernel constraint_bias_kernel(const model::Model& model) {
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
    return {"constraint_bias", "Phi_q_dot(q, q̇)·q̇, the velocity-product term of the constraint accelerations", true,
            c.program.steps(), {{"bias", static_cast<int>(bias.size()), 1, bias}}, {}};
}

std::vector<Kernel> all_kernels(const model::Model& model) {
    std::vector<Kernel> out;
    for (int f = 1; f < static_cast<int>(model.frames.size()); ++f) out.push_back(pose_kernel(model, f));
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
