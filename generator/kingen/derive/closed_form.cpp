#include "kingen/derive/closed_form.hpp"

#include "kingen/derive/chain_walker.hpp"
#include "kingen/derive/contract_trig.hpp"
#include "kingen/derive/kernel.hpp"
#include "kingen/derive/trig.hpp"

namespace kingen::derive {
namespace {

// The sink that keeps whole expressions instead of temporaries.
class ClosedForm : public Sink {
public:
    explicit ClosedForm(std::vector<GiNaC::symbol> joints) : joints_(std::move(joints)) {}
    GiNaC::ex bind(const GiNaC::ex& value) override { return contract_trig(value, joints_); }
    std::pair<GiNaC::ex, GiNaC::ex> cos_sin(const GiNaC::ex& angle) override { return derive::cos_sin(angle, joints_); }

private:
    std::vector<GiNaC::symbol> joints_;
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

GiNaC::matrix walk(const model::Model& model, const std::vector<model::Motion>& motions) {
    ClosedForm sink(joint_symbols(model));
    ChainWalker walker(sink);
    walker.apply_all(motions);
    return homogeneous(walker.pose());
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

GiNaC::matrix closed_form_pose(const model::Model& model, int frame) {
    return walk(model, motions_to_frame(model, frame));
}

GiNaC::matrix closed_form_position(const model::Model& model, int point) {
    const GiNaC::matrix H = walk(model, motions_to_point(model, point));
    return GiNaC::matrix(3, 1, GiNaC::lst{H(0, 3), H(1, 3), H(2, 3)});
}

GiNaC::matrix inverse_pose(const GiNaC::matrix& H, const std::vector<GiNaC::symbol>& joints) {
    GiNaC::matrix inv(4, 4);
    for (unsigned i = 0; i < 3; ++i) {
        GiNaC::ex d = 0;
        for (unsigned j = 0; j < 3; ++j) {
            inv(i, j) = H(j, i);
            d -= H(j, i) * H(j, 3);
        }
        inv(i, 3) = contract_trig(d, joints);
    }
    inv(3, 3) = 1;
    return inv;
}

GiNaC::matrix closed_form_pose(const model::Model& model, int from, int to) {
    // Through the nearest common ancestor, so that the shared part of the chain never enters.
    const int root = common_ancestor(model, from, to);
    const std::vector<GiNaC::symbol> joints = joint_symbols(model);
    const GiNaC::matrix product = inverse_pose(walk(model, motions_between(model, root, from)), joints)
                                      .mul(walk(model, motions_between(model, root, to)));
    GiNaC::matrix H(4, 4);
    for (unsigned i = 0; i < 4; ++i)
        for (unsigned j = 0; j < 4; ++j) H(i, j) = contract_trig(product(i, j), joints);
    return H;
}

}  // namespace kingen::derive
