// A controller-style use of generated kernels: track the crane's hook, with kernels generated from
// specs/tower_crane.yaml at build time by kingen_add_kinematics (see examples/CMakeLists.txt).
#include "tower_crane.hpp"

#include <cmath>
#include <cstdio>

int main() {
    tower_crane::Params params;  // the spec's values: h = 12
    params.h = 14.5;             // ... or the real tower's

    Eigen::Matrix<double, tower_crane::dof, 1> q;
    for (int step = 0; step <= 4; ++step) {
        const double t = 0.25 * step;
        q << 0.3 * t, 10.0 + 5.0 * t, 0.05 * std::sin(t), 0.02 * t, 8.0;  // phi1, l1, phi2, phi3, l2
        const Eigen::Vector3d hook = tower_crane::position_hook(q, params);  // no allocation, noexcept
        const Eigen::Matrix4d H = tower_crane::pose_trolley(q, params);
        std::printf("t=%.2f  hook = (%7.3f, %7.3f, %7.3f)  trolley at (%7.3f, %7.3f)\n", t, hook.x(), hook.y(),
                    hook.z(), H(0, 3), H(1, 3));
    }
}
