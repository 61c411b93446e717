// The controller's loop (resolved_rate_controller.hpp) under the allocation counter: every control step,
// and an IK solve on the generated kernel, must allocate nothing. Exits 1 otherwise.
#include "allocation_counter.hpp"
#include "resolved_rate_controller.hpp"

#include <kingen/rt/ik.hpp>

#include <Eigen/Core>

#include <cstdio>

int main(int argc, char**) {
    using example::allocations;
    namespace rt = kingen::rt;

    // The counter counts: an Eigen heap vector (std::malloc) and a new, kept from being optimised away.
    std::size_t before = allocations();
    {
        Eigen::VectorXd heap(100 + argc);
        int* p = new int(argc);
        double* data = heap.data();
        asm volatile("" : : "g"(data), "g"(p) : "memory");
        delete p;
    }
    const std::size_t probe = allocations() - before;
    if (probe < 2) {
        std::printf("FAILED: the counter saw %zu of 2 allocations\n", probe);
        return 1;
    }

    const Eigen::Matrix4d H_start = example::start_pose();
    const example::Joints q_home = example::home();
    const auto kernel = [](const auto& q, auto& H, auto& J) { ur5::pose_and_jacobian_tool0(q, H, J); };
    const auto limits = rt::joint_limits(ur5::lower_limits, ur5::upper_limits);

    before = allocations();
    const rt::IkResult<ur5::dof> start = rt::solve_pose_ik(kernel, H_start, q_home, limits);
    const std::size_t ik_allocations = allocations() - before;

    constexpr double dt = 0.002;
    const example::CircleTrajectory circle(H_start, Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY(), 0.10, 4.0);
    example::ResolvedRateController controller(start.q, dt);
    Eigen::Matrix4d H_d;
    example::Twist twist_d;
    const int steps = static_cast<int>(circle.period() / dt);
    before = allocations();
    for (int k = 0; k <= steps; ++k) {
        circle.at(k * dt, H_d, twist_d);
        controller.step(H_d, twist_d);
    }
    const std::size_t loop_allocations = allocations() - before;

    std::printf("allocations: IK solve %zu (%d steps), control loop %zu (%d steps); counter probe %zu\n",
                ik_allocations, start.iterations, loop_allocations, steps + 1, probe);
    const bool ok = ik_allocations == 0 && loop_allocations == 0 && start.status == rt::IkStatus::converged;
    std::printf("%s\n", ok ? "OK" : "FAILED");
    return ok ? 0 : 1;
}
