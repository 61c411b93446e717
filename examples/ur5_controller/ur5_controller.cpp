// Resolved-rate control of a UR5 tool along a circle, on kernels generated from specs/ur5.yaml, built
// against the installed kingen package (see CMakeLists.txt): inverse kinematics (kingen/rt/ik.hpp) finds
// the start configuration, then a 500 Hz loop tracks a 10 cm circle in a horizontal plane with the tool
// pointing down, and reports the tracking error. Exits 1 if the error exceeds 0.1 mm / 0.1 mrad.
#include "resolved_rate_controller.hpp"

#include <kingen/rt/ik.hpp>

#include <Eigen/Core>

#include <algorithm>
#include <chrono>
#include <cstdio>

int main() {
    using example::Joints;
    using example::Twist;
    namespace rt = kingen::rt;

    // The start: IK from "home" to the tool pose the circle starts at (no restarts: stay on home's branch).
    const Eigen::Matrix4d H_start = example::start_pose();
    const auto kernel = [](const auto& q, auto& H, auto& J) { ur5::pose_and_jacobian_tool0(q, H, J); };
    const rt::IkResult<ur5::dof> start =
        rt::solve_pose_ik(kernel, H_start, example::home(), rt::joint_limits(ur5::lower_limits, ur5::upper_limits));
    std::printf("IK to the start pose: %s after %d steps, |e| = %.1e\n", rt::to_string(start.status),
                start.iterations, start.error);
    if (start.status != rt::IkStatus::converged) return 1;
    std::printf("  q0 =");
    for (int i = 0; i < ur5::dof; ++i)
        std::printf(" %.*s %.4f", static_cast<int>(ur5::joint_names[i].size()), ur5::joint_names[i].data(), start.q[i]);
    std::printf(" rad\n");

    // Track the circle, then hold the end for half a second.
    constexpr double dt = 0.002;  // 500 Hz
    const example::CircleTrajectory circle(H_start, Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY(), 0.10, 4.0);
    example::ResolvedRateController controller(start.q, dt);
    const int steps = static_cast<int>((circle.period() + 0.5) / dt);
    double max_position_error = 0.0, max_orientation_error = 0.0, max_joint_rate = 0.0;
    double total_ns = 0.0;
    Eigen::Matrix4d H_d;
    Twist twist_d;
    for (int k = 0; k <= steps; ++k) {
        circle.at(k * dt, H_d, twist_d);
        const auto begin = std::chrono::steady_clock::now();
        controller.step(H_d, twist_d);
        const double ns = std::chrono::duration<double, std::nano>(std::chrono::steady_clock::now() - begin).count();
        total_ns += ns;
        max_position_error = std::max(max_position_error, controller.error().head<3>().norm());
        max_orientation_error = std::max(max_orientation_error, controller.error().tail<3>().norm());
        max_joint_rate = std::max(max_joint_rate, controller.qdot().cwiseAbs().maxCoeff());
    }
    const double final_error = rt::pose_error(H_start, ur5::pose_tool0(controller.q())).norm();

    std::printf("circle r = 0.10 m, T = %.1f s, %d steps at %.0f Hz\n", circle.period(), steps + 1, 1.0 / dt);
    std::printf("  max tracking error: position %.3f mm, orientation %.3f mrad\n", 1e3 * max_position_error,
                1e3 * max_orientation_error);
    std::printf("  max joint rate %.3f rad/s; back at the start: |e| = %.1e\n", max_joint_rate, final_error);
    std::printf("  control step (kernel call, error, 6x6 solve): %.2f us on average\n", 1e-3 * total_ns / (steps + 1));
    // What the test (ctest) holds the example to.
    const bool ok = max_position_error < 1e-4 && max_orientation_error < 1e-4 && final_error < 1e-6;
    std::printf("%s\n", ok ? "OK" : "FAILED: tracking error above 0.1 mm / 0.1 mrad");
    return ok ? 0 : 1;
}
