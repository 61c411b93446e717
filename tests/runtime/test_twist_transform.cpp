// Tests of twist_transform.hpp: the two maps are inverse, compose like the poses, and carry body
// twists and body Jacobians of a frame over to a tool rigidly attached to it.
#include "kingen/rt/twist_transform.hpp"

#include "finite_differences.hpp"
#include "kingen/rt/jacobian.hpp"
#include "kingen/rt/rotation.hpp"
#include "test_models.hpp"
#include "test_support.hpp"

using namespace kingen::rt;
using namespace kingen::rt::test;

namespace {

using Matrix6d = Eigen::Matrix<double, 6, 6>;

Eigen::Matrix4d random_pose(Random& random) {
    return homogeneous(rotation_about(random.unit_vector(), random.angle()), random.vector());
}

}  // namespace

TEST_CASE("twist_transform and inverse_twist_transform are inverse and compose like poses", "[twist_transform]") {
    Random random;
    for (int trial = 0; trial < 100; ++trial) {
        const Eigen::Matrix4d H = random_pose(random), G = random_pose(random);
        // Entries of S(o) R reach 10 for offsets up to 10 long: a few ulps of 100 in the products.
        CHECK_THAT(twist_transform(H) * inverse_twist_transform(H), IsNear(Matrix6d::Identity(), 1e-13));
        CHECK_THAT(inverse_twist_transform(H) * twist_transform(H), IsNear(Matrix6d::Identity(), 1e-13));
        CHECK_THAT(inverse_twist_transform(H), IsNear(twist_transform(homogeneous_inverse(H)), 1e-13));
        CHECK_THAT(twist_transform(Eigen::Matrix4d(H * G)), IsNear(twist_transform(H) * twist_transform(G), 1e-12));
    }
}

TEST_CASE("a tool's body twist maps to its frame's, by central differences of the poses", "[twist_transform]") {
    // Both twists from central differences with step 1e-5 (offsets up to 10 long): measured within 2e-8.
    constexpr double difference_tolerance = 1e-7;
    for (const auto& [name, model] : test_models()) {
        Random random;
        for (int trial = 0; trial < 20; ++trial) {
            const Eigen::VectorXd q = random_q(random, model.dof()), qdot = random_qdot(random, model.dof());
            const Eigen::Matrix4d H_n_tool = random_pose(random);
            const Target n{false, static_cast<int>(model.frames.size()) - 1};
            INFO(name << ", " << describe(model, n));
            const Eigen::Matrix4d H = placement(model, q, n), H_dot = placement_rate(model, q, qdot, n);
            const Vector6d twist_n = body_twist(H, H_dot), twist_tool = body_twist(H * H_n_tool, H_dot * H_n_tool);
            CHECK_THAT(twist_transform(H_n_tool) * twist_tool, IsNear(twist_n, difference_tolerance));
            CHECK_THAT(inverse_twist_transform(H_n_tool) * twist_n, IsNear(twist_tool, difference_tolerance));
        }
    }
}

TEST_CASE("the body Jacobians of a frame and of a tool frame on it are related by the twist transform",
          "[twist_transform]") {
    Model model = SkewChain{}.model();
    const int n = model.frame_index("c");
    const Eigen::Vector3d axis = Eigen::Vector3d(0.5, -1, 2).normalized();
    model.frames.push_back({"tool", n, {translation(Eigen::Vector3d::UnitX(), constant(0.3)),
                                        rotation(axis, constant(1.1)), translation(axis, constant(-0.8))}});
    const int tool = model.frame_index("tool");
    Random random;
    for (int trial = 0; trial < 50; ++trial) {
        const Eigen::VectorXd q = random_q(random, model.dof());
        const Eigen::Matrix4d H_n_tool = homogeneous_inverse(pose(model, q, n)) * pose(model, q, tool);
        CHECK_THAT(body_jacobian(model, q, n),
                   IsNear(twist_transform(H_n_tool) * body_jacobian(model, q, tool), 1e-13));
        CHECK_THAT(body_jacobian(model, q, tool),
                   IsNear(inverse_twist_transform(H_n_tool) * body_jacobian(model, q, n), 1e-13));
    }
}
