// Floating-point traps for real: c_checker.hpp tests the exception flags, which is what a trap fires on; here the
// flags are shown to see a raise, and the kernels that once raised at ordinary poses run with traps enabled,
// where a raise is SIGFPE (Catch reports the signal as a failure).
#include "panda.hpp"
#include "ur5.hpp"

#include "c_checker.hpp"

#include <array>
#include <cfenv>
#include <cmath>

extern "C" bool panda_c_evaluate(const char* name, const double* q, const double* qd, double* a, double* b, bool* singular);

namespace {

using kingen::c_tests::raised_by;
using kingen::c_tests::trapped;

// Traps on for its lifetime (glibc's feenableexcept), the flags cleared first so that no earlier raise fires.
struct Traps {
    Traps() {
        std::feclearexcept(FE_ALL_EXCEPT);
        feenableexcept(trapped);
    }
    ~Traps() { fedisableexcept(trapped); }
};

}  // namespace

TEST_CASE("the exception flags see a division by zero, a square root of -1 and an overflow", "[c][fenv]") {
    volatile double zero = 0, huge = 1e300, result = 0;
    CHECK(raised_by([&] { result = 1 / zero; }) == FE_DIVBYZERO);
    CHECK(raised_by([&] { result = std::sqrt(zero - 1); }) == FE_INVALID);
    CHECK((raised_by([&] { result = huge * huge; }) & FE_OVERFLOW) != 0);
    CHECK(raised_by([&] { result = std::sqrt(zero + 2); }) == 0);
}

TEST_CASE("with traps enabled, the UR5 quaternion (C++) and the Panda axis-angle (C) run at q = 0 and random poses",
          "[c][fenv]") {
    std::mt19937_64 rng(20261217);
    std::uniform_real_distribution<double> angle(-3.14159, 3.14159);
    const std::string axis_angle(panda::axis_angle_kernels<double>[0].name);
    Eigen::Matrix<double, 6, 1> q6 = Eigen::Matrix<double, 6, 1>::Zero();
    Eigen::Matrix<double, 7, 1> q7 = Eigen::Matrix<double, 7, 1>::Zero(), qd7 = q7;
    Eigen::Vector4d quaternion, aa;
    bool singular = false, found = true;
    for (int n = 0; n < 100; ++n) {
        {
            const Traps traps;
            quaternion = ur5::orientation_tool0_quaternion(q6);
            found = found && panda_c_evaluate(axis_angle.c_str(), q7.data(), qd7.data(), aa.data(), nullptr, &singular);
        }
        CHECK(std::abs(quaternion.norm() - 1) < 1e-12);
        CHECK(std::abs(aa.head<3>().norm() - 1) < 1e-12);
        for (int j = 0; j < 6; ++j) q6[j] = angle(rng);
        for (int j = 0; j < 7; ++j) q7[j] = angle(rng);
    }
    CHECK(found);
}

TEST_CASE("with traps enabled, the UR5's closed-form IK runs at random poses, at its wrist singularity and out of reach",
          "[c][fenv]") {
    std::mt19937_64 rng(20261218);
    std::uniform_real_distribution<double> angle(-3.14159, 3.14159);
    std::array<Eigen::Matrix<double, 6, 1>, ur5::ik_tool0_branches> q;
    std::array<ur5::IkFlags, ur5::ik_tool0_branches> flags;
    int reachable = 0, wrist = 0, far = 0;
    for (int n = 0; n < 300; ++n) {
        Eigen::Matrix<double, 6, 1> q6;
        for (int j = 0; j < 6; ++j) q6[j] = angle(rng);
        if (n % 3 == 1) q6[4] = 0;  // q5 = 0: the wrist's axes 4 and 6 in line
        Eigen::Matrix4d H = ur5::pose_tool0(q6);
        if (n % 3 == 2) H.topRightCorner<3, 1>() *= 100 / H.topRightCorner<3, 1>().norm();  // 100 m out
        const Traps traps;
        const int found = ur5::ik_tool0(H, q, flags);
        (n % 3 == 0 ? reachable : n % 3 == 1 ? wrist : far) += found > 0;
    }
    CHECK(reachable == 100);
    CHECK(wrist > 80);  // some wrist-singular poses get none: the convention q6 = 0 can put the wrist out of reach
    CHECK(far == 0);
}
