#include "kingen/derive/kernel.hpp"

#include "kingen/derive/chain_walker.hpp"
#include "kingen/model/transform.hpp"

namespace kingen::derive {

std::vector<GiNaC::symbol> joint_symbols(const model::Model& model) {
    std::vector<GiNaC::symbol> out;
    for (const model::Joint& j : model.joints) out.push_back(j.symbol);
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

Kernel pose_kernel(const model::Model& model, int frame) {
    Program program(joint_symbols(model));
    ChainWalker walker(program);
    walker.apply_all(motions_to_frame(model, frame));
    const Pose pose = walker.pose();
    Kernel k{Kernel::Kind::pose, model.frames[frame].name, 4, 4, {}, {}};
    for (int i = 0; i < 3; ++i) {
        for (int j = 0; j < 3; ++j) k.outputs.push_back(pose.R[i][j]);
        k.outputs.push_back(pose.p[i]);
    }
    for (int j = 0; j < 4; ++j) k.outputs.push_back(j == 3 ? 1 : 0);
    k.steps = program.steps();
    return k;
}

Kernel position_kernel(const model::Model& model, int point) {
    Program program(joint_symbols(model));
    ChainWalker walker(program);
    walker.apply_all(motions_to_point(model, point));
    const Vec3& p = walker.position();
    return {Kernel::Kind::position, model.points[point].name, 3, 1, program.steps(), {p[0], p[1], p[2]}};
}

std::vector<Kernel> all_kernels(const model::Model& model) {
    std::vector<Kernel> out;
    for (int f = 1; f < static_cast<int>(model.frames.size()); ++f) out.push_back(pose_kernel(model, f));
    for (int p = 0; p < static_cast<int>(model.points.size()); ++p) out.push_back(position_kernel(model, p));
    return out;
}

}  // namespace kingen::derive
