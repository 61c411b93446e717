// A configuration's scene: the runtime's poses, and each joint's motion placed where it acts.
#include "kingen/draw/scene.hpp"

#include <kingen/rt/data.hpp>
#include <kingen/rt/forward_kinematics.hpp>

namespace kingen::draw {
namespace {

Eigen::Vector3d end_position(const rt::Loop::Endpoint& end, const Scene& s) {
    if (end.kind == rt::Loop::End::point) return s.points[end.index];
    return s.poses[end.index].block<3, 1>(0, 3);
}

}  // namespace

std::vector<Eigen::Vector3d> Scene::positions() const {
    std::vector<Eigen::Vector3d> out;
    for (const Eigen::Matrix4d& H : poses) out.push_back(H.block<3, 1>(0, 3));
    out.insert(out.end(), points.begin(), points.end());
    return out;
}

Scene scene(const rt::Model& model, const Eigen::VectorXd& q) {
    rt::Data data(model);
    rt::forward_kinematics_checked(model, data, q);
    Scene s{data.poses, data.positions, {}, {}};
    for (std::size_t f = 1; f < model.frames.size(); ++f) {
        // The frame's motions from its parent's pose on, left to right, as forward kinematics multiplies them.
        Eigen::Matrix4d H = data.poses[model.frames[f].parent];
        for (const rt::Motion& motion : model.frames[f].motions) {
            if (!motion.amount.terms.empty())
                s.joints.push_back({motion.kind, H.block<3, 1>(0, 3), H.block<3, 3>(0, 0) * motion.axis});
            H = H * rt::elementary_transform(motion, motion.amount(q));
        }
    }
    for (const rt::Loop& loop : model.loops) s.closures.emplace_back(end_position(loop.a, s), end_position(loop.b, s));
    return s;
}

}  // namespace kingen::draw
