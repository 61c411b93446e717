#include "kingen/derive/closed_form.hpp"

#include "kingen/derive/chain_walker.hpp"
#include "kingen/derive/closure.hpp"
#include "kingen/derive/contract_trig.hpp"
#include "kingen/derive/jacobian.hpp"
#include "kingen/derive/kernels.hpp"
#include "kingen/derive/trig.hpp"

#include <limits>

namespace kingen::derive {
namespace {

constexpr std::size_t unbounded = std::numeric_limits<std::size_t>::max();

// Contracting a sum costs about the square of its expanded size, which can be many times the size of the result
// (delta's H_lower2^F contracts 2859 nodes to 77 in 0.7 s; `print panda.urdf --from G` 15648 to 241 in 19 s), so
// a bounded sink refuses a sum that expands to more than this many times its bound before contracting it.
// 6 × 500 is above 2859, the largest among specs/.
constexpr std::size_t expanded_factor = 6;

// Thrown by a bounded sink when an expression outgrows its bound; the bounded functions turn it into nullopt.
struct TooLarge {};

// Whether `e` has more nodes than `budget`, which it uses up: it visits no more than budget + 1 of them.
bool exceeds(const GiNaC::ex& e, std::size_t& budget) {
    if (budget == 0) return true;
    --budget;
    for (std::size_t i = 0; i < e.nops(); ++i)
        if (exceeds(e.op(i), budget)) return true;
    return false;
}

// Whether `e` has more than `bound` nodes.
bool larger_than(const GiNaC::ex& e, std::size_t bound) { return exceeds(e, bound); }

// The sink that keeps whole expressions instead of temporaries, none larger than `max_size` nodes.
class ClosedForm : public Sink {
public:
    explicit ClosedForm(std::vector<GiNaC::symbol> joints, std::size_t max_size = unbounded)
        : joints_(std::move(joints)), max_size_(max_size) {}
    GiNaC::ex bind(const GiNaC::ex& value) override {
        if (max_size_ == unbounded) return simplify_trig(value, joints_);
        const GiNaC::ex expanded = value.expand();  // simplify_trig expands first anyway
        if (larger_than(expanded, expanded_factor * max_size_)) throw TooLarge{};
        GiNaC::ex e = simplify_trig(expanded, joints_);
        if (larger_than(e, max_size_)) throw TooLarge{};
        return e;
    }
    std::pair<GiNaC::ex, GiNaC::ex> cos_sin(const GiNaC::ex& angle) override { return derive::cos_sin(angle, joints_); }

private:
    std::vector<GiNaC::symbol> joints_;
    std::size_t max_size_;
};

GiNaC::matrix homogeneous(const Pose& pose) {
    GiNaC::matrix H(4, 4);
    for (unsigned i = 0; i < 3; ++i) {
        for (unsigned j = 0; j < 3; ++j) H(i, j) = pose.R[i][j];
        H(i, 3) = pose.p[i];
    }
    H(3, 3) = 1;
    return H;
}

GiNaC::matrix column(const Vec3& v) { return GiNaC::matrix(3, 1, GiNaC::lst{v[0], v[1], v[2]}); }

GiNaC::matrix walk(Sink& sink, const model::Model& model, const std::vector<model::Motion>& motions) {
    ChainWalker walker(sink, joint_symbols(model));
    walker.apply_all(motions);
    return homogeneous(walker.pose());
}

GiNaC::matrix inverse_pose(const GiNaC::matrix& H, Sink& sink) {
    GiNaC::matrix inv(4, 4);
    for (unsigned i = 0; i < 3; ++i) {
        GiNaC::ex d = 0;
        for (unsigned j = 0; j < 3; ++j) {
            inv(i, j) = H(j, i);
            d -= H(j, i) * H(j, 3);
        }
        inv(i, 3) = sink.bind(d);
    }
    inv(3, 3) = 1;
    return inv;
}

// The result of `f`, or nullopt when its sink gave up.
template <class F>
std::optional<GiNaC::matrix> unless_too_large(F f) {
    try {
        return f();
    } catch (const TooLarge&) {
        return std::nullopt;
    }
}

// Motions from ancestor `from` down to `to`.
std::vector<model::Motion> motions_between(const model::Model& model, int from, int to) {
    std::vector<int> path;
    for (int f = to; f != from; f = model.frames[f].parent) path.insert(path.begin(), f);
    std::vector<model::Motion> out;
    for (int f : path) out.insert(out.end(), model.frames[f].motions.begin(), model.frames[f].motions.end());
    return out;
}

int common_ancestor(const model::Model& model, int a, int b) {
    std::vector<int> up;
    for (int f = a; f >= 0; f = model.frames[f].parent) up.push_back(f);
    for (int f = b; f >= 0; f = model.frames[f].parent)
        for (int u : up)
            if (u == f) return f;
    return 0;
}

}  // namespace

GiNaC::matrix closed_form_jacobian(const model::Model& model, const model::Target& target, bool in_own_frame) {
    const std::vector<GiNaC::symbol> joints = joint_symbols(model);
    ClosedForm sink(joints);
    ChainWalker walker(sink, joints);
    walker.apply_all(motions_to(model, target));
    const Jacobian j = geometric_jacobian(sink, walker.events(), model.dof());
    const Mat3 R = walker.pose().R;
    GiNaC::matrix J(6, model.dof());
    for (int c = 0; c < model.dof(); ++c)
        for (int i = 0; i < 3; ++i) {
            if (!in_own_frame) {
                J(i, c) = j.linear[c][i];
                J(i + 3, c) = j.angular[c][i];
                continue;
            }
            GiNaC::ex v = 0, w = 0;
            for (int k = 0; k < 3; ++k) {
                v += R[k][i] * j.linear[c][k];
                w += R[k][i] * j.angular[c][k];
            }
            J(i, c) = sink.bind(v);
            J(i + 3, c) = sink.bind(w);
        }
    return J;
}

GiNaC::ex closed_form_determinant(const GiNaC::matrix& J, const std::vector<GiNaC::symbol>& joints) {
    const unsigned n = J.cols();
    const auto nonzero_rows = [&](unsigned first, unsigned last) {
        std::vector<unsigned> rows;
        for (unsigned i = first; i < last; ++i)
            for (unsigned c = 0; c < n; ++c)
                if (!J(i, c).is_zero()) {
                    rows.push_back(i);
                    break;
                }
        return rows;
    };
    std::vector<unsigned> rows;
    if (J.rows() == n) {
        for (unsigned i = 0; i < n; ++i) rows.push_back(i);
    } else if (rows = nonzero_rows(0, 3); rows.size() != n) {
        rows = nonzero_rows(0, J.rows());
    }
    if (rows.size() != n)
        throw Error("the Jacobian has no square part to take a determinant of (" + std::to_string(rows.size()) +
                    " rows not identically zero, " + std::to_string(n) + " joints); use the rank criterion instead");
    GiNaC::matrix square(n, n);
    for (unsigned i = 0; i < n; ++i)
        for (unsigned c = 0; c < n; ++c) square(i, c) = J(rows[i], c);
    return simplify_trig(square.determinant(GiNaC::determinant_algo::laplace), joints);
}

GiNaC::matrix closed_form_constraints(const model::Model& model) {
    ClosedForm sink(joint_symbols(model));
    const std::vector<GiNaC::ex> rows = closures(sink, model);
    GiNaC::matrix phi(static_cast<unsigned>(rows.size()), 1);
    for (unsigned i = 0; i < rows.size(); ++i) phi(i, 0) = rows[i];
    return phi;
}

GiNaC::matrix closed_form_constraint_jacobian(const model::Model& model, const GiNaC::matrix& phi) {
    // Closed forms are flat sums of trigonometric products, on which GiNaC's diff is cheap.
    const std::vector<GiNaC::symbol> joints = joint_symbols(model);
    GiNaC::matrix J(phi.rows(), model.dof());
    for (unsigned i = 0; i < phi.rows(); ++i)
        for (int j = 0; j < model.dof(); ++j) J(i, j) = simplify_trig(phi(i, 0).diff(joints[j]), joints);
    return J;
}

// Per frame, the walk up to and including its motions with its pose, or nullopt once it outgrew the bound.
struct BoundedClosedForms::Tree {
    struct Walked {
        ChainWalker walker;
        GiNaC::matrix pose;
    };

    Tree(const model::Model& m, std::size_t max_size)
        : model(m), joints(joint_symbols(m)), sink(joints, max_size), walked(m.frames.size()), done(m.frames.size()) {}

    // Frames are walked on demand, parents first; `walked` never grows, so references into it stay valid.
    const std::optional<Walked>& walk(int frame) {
        if (done[frame]) return walked[frame];
        done[frame] = true;
        std::optional<ChainWalker> walker;
        if (frame == 0) {
            walker.emplace(sink, joints);
        } else if (const std::optional<Walked>& parent = walk(model.frames[frame].parent)) {
            walker.emplace(parent->walker);
        } else {
            return walked[frame];
        }
        try {
            walker->apply_all(model.frames[frame].motions);
            GiNaC::matrix H = homogeneous(walker->pose());
            walked[frame].emplace(Walked{std::move(*walker), std::move(H)});
        } catch (const TooLarge&) {
        }
        return walked[frame];
    }

    const model::Model& model;
    std::vector<GiNaC::symbol> joints;
    ClosedForm sink;
    std::vector<std::optional<Walked>> walked;
    std::vector<bool> done;
};

BoundedClosedForms::BoundedClosedForms(const model::Model& model, std::size_t max_size)
    : tree_(std::make_unique<Tree>(model, max_size)) {}

BoundedClosedForms::~BoundedClosedForms() = default;

std::optional<GiNaC::matrix> BoundedClosedForms::pose(int frame) {
    const std::optional<Tree::Walked>& w = tree_->walk(frame);
    if (!w) return std::nullopt;
    return w->pose;
}

std::optional<GiNaC::matrix> BoundedClosedForms::position(int point) {
    const std::optional<Tree::Walked>& w = tree_->walk(tree_->model.points[point].frame);
    if (!w) return std::nullopt;
    ChainWalker walker = w->walker;
    return unless_too_large([&] {
        walker.apply_all(motions_from_frame(tree_->model, point));
        return column(walker.position());
    });
}

std::optional<GiNaC::matrix> bounded_closed_form_pose(const model::Model& model, int from, int to, std::size_t max_size) {
    return unless_too_large([&] {
        // Through the nearest common ancestor, so that the shared part of the chain never enters.
        const int root = common_ancestor(model, from, to);
        ClosedForm sink(joint_symbols(model), max_size);
        const GiNaC::matrix product = inverse_pose(walk(sink, model, motions_between(model, root, from)), sink)
                                          .mul(walk(sink, model, motions_between(model, root, to)));
        GiNaC::matrix H(4, 4);
        for (unsigned i = 0; i < 4; ++i)
            for (unsigned j = 0; j < 4; ++j) H(i, j) = sink.bind(product(i, j));
        return H;
    });
}

GiNaC::matrix closed_form_pose(const model::Model& model, int frame) {
    ClosedForm sink(joint_symbols(model));
    return walk(sink, model, motions_to_frame(model, frame));
}

GiNaC::matrix closed_form_pose(const model::Model& model, int from, int to) {
    return *bounded_closed_form_pose(model, from, to, unbounded);
}

GiNaC::matrix closed_form_position(const model::Model& model, int point) {
    ClosedForm sink(joint_symbols(model));
    ChainWalker walker(sink, joint_symbols(model));
    walker.apply_all(motions_to_point(model, point));
    return column(walker.position());
}

GiNaC::matrix inverse_pose(const GiNaC::matrix& H, const std::vector<GiNaC::symbol>& joints) {
    ClosedForm sink(joints);
    return inverse_pose(H, sink);
}

}  // namespace kingen::derive
