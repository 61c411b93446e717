// Jacobian kernels of two lecture-sized chains against their closed forms, written out by hand here: the planar
// two-link arm and the belt-driven arm, whose coupled joint q1 turns the forearm back by what it turns the shoulder.
#include "belt_arm.hpp"
#include "two_link_arm.hpp"

#include "test_support.hpp"

#include "kingen/model/build.hpp"

#include <cmath>
#include <string>

namespace kt = kingen::kernel_tests;

namespace {

// jacobian(q) against closed_form(q) at seeded configurations: the v rows to 1e-15 (the kernel groups the sums
// differently), the omega rows exactly, because the joint axes are exact constants in both chains.
template <class Kernel, class ClosedForm>
void check_closed_form(const std::string& spec, const std::string& kernel_name, Kernel jacobian,
                       ClosedForm closed_form) {
    kt::ConfigurationSampler sample(kingen::model::load(KINGEN_SPECS_DIR "/" + spec));
    kt::Worst v, omega;
    for (int n = 0; n < kt::configurations; ++n) {
        const Eigen::VectorXd q = sample();
        const auto J = jacobian(q, {});
        const auto expected = closed_form(q);
        v.update(kt::deviation(J.template topRows<3>(), expected.template topRows<3>()), kernel_name, q);
        omega.update(kt::deviation(J.template bottomRows<3>(), expected.template bottomRows<3>()), kernel_name, q);
    }
    kt::report("v rows vs closed form", v, 1e-15);
    WARN("omega rows vs closed form, exact: " << omega);
    CHECK(omega.deviation == 0.0);
}

}  // namespace

TEST_CASE("two_link_arm: the jacobian_tip kernel is the lecture's closed form", "[kernels][jacobian][closed_form]") {
    const double l1 = 1.0, l2 = 0.8;  // the spec's defaults
    check_closed_form("two_link_arm.yaml", "jacobian_tip", two_link_arm::jacobian_tip<double>,
                      [&](const Eigen::VectorXd& q) {
                          const double s1 = std::sin(q[0]), c1 = std::cos(q[0]);
                          const double s12 = std::sin(q[0] + q[1]), c12 = std::cos(q[0] + q[1]);
                          Eigen::Matrix<double, 6, 2> J;
                          J << 0, 0,                                  //
                              -l1 * s1 - l2 * s12, -l2 * s12,         //
                              l1 * c1 + l2 * c12, l2 * c12,           //
                              1, 1,                                   // both joints turn about world x
                              0, 0,                                   //
                              0, 0;
                          return J;
                      });
}

TEST_CASE("belt_arm: in the jacobian_hand kernel the coupled joint q1 leaves the orientation alone",
          "[kernels][jacobian][closed_form]") {
    const double l1 = 0.5, l2 = 0.4;  // the spec's defaults
    // The forearm's absolute angle is q2, so the hand sits at l1 (c1, s1) + l2 (c2, s2) and turns with q2 alone:
    // q1's rotations about z, +1 at the shoulder and -1 at the elbow, cancel in column 0's omega rows.
    check_closed_form("belt_arm.yaml", "jacobian_hand", belt_arm::jacobian_hand<double>, [&](const Eigen::VectorXd& q) {
        Eigen::Matrix<double, 6, 2> J;
        J << -l1 * std::sin(q[0]), -l2 * std::sin(q[1]),  //
            l1 * std::cos(q[0]), l2 * std::cos(q[1]),     //
            0, 0,                                         //
            0, 0,                                         //
            0, 0,                                         //
            0, 1;
        return J;
    });
}
