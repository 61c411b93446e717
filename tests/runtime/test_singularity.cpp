// Tests of singularity.hpp: the two-link arm's det = l1 l2 sin(phi2), the tower crane's singular
// pose, and the SVD measures against their definitions on random matrices.
#include "kingen/rt/singularity.hpp"

#include "kingen/rt/jacobian.hpp"
#include "test_models.hpp"
#include "test_support.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/LU>

#include <algorithm>
#include <cmath>

using namespace kingen::rt;
using namespace kingen::rt::test;

namespace {

Eigen::MatrixXd random_matrix(Random& random, int rows, int cols) {
    Eigen::MatrixXd M(rows, cols);
    for (Eigen::Index i = 0; i < M.size(); ++i) M(i) = random.uniform(-1, 1);
    return M;
}

}  // namespace

TEST_CASE("Aufgabe 2.4: the position Jacobian's manipulability is |l1 l2 sin(phi2)|, singular at phi2 = 0, pi",
          "[singularity]") {
    const TwoLinkArm arm;
    const Model model = arm.model();
    const int ee = model.frame_index("ee");
    Random random;
    for (int trial = 0; trial < 100; ++trial) {
        const Eigen::Vector2d q(random.angle(), random.angle());
        const Eigen::Matrix2d J_yz = jacobian(model, q, ee).block<2, 2>(1, 0);
        CHECK(manipulability(J_yz) == Approx(std::abs(arm.l1 * arm.l2 * std::sin(q[1]))).epsilon(0).margin(1e-14));
        if (std::abs(std::sin(q[1])) > 1e-3) {
            CHECK(rank(J_yz) == 2);
            CHECK_FALSE(is_singular(J_yz));
        }
        for (const double stretched : {0.0, pi}) {
            const Eigen::Matrix2d J_singular = jacobian(model, Eigen::Vector2d(q[0], stretched), ee).block<2, 2>(1, 0);
            INFO("phi1 = " << q[0] << ", phi2 = " << stretched
                           << ", sigma = " << singular_values(J_singular).transpose());
            CHECK(rank(J_singular) == 1);
            CHECK(is_singular(J_singular));
            CHECK(smallest_singular_value(J_singular) <= rank_tolerance(J_singular));
        }
    }
}

TEST_CASE("Aufgabe 2.6: the crane is singular when the rope lies along the jib, not in general", "[singularity]") {
    const Model model = TowerCrane{}.model();
    const int load = model.frame_index("load");
    Random random;
    for (int trial = 0; trial < 100; ++trial) {
        Eigen::VectorXd q(5);
        q << random.angle(), random.uniform(1, 20), random.angle(), random.angle(), random.uniform(1, 10);
        if (std::abs(std::cos(q[2]) * std::cos(q[3])) > 1e-2) {
            CHECK(rank(jacobian(model, q, load)) == 5);
            CHECK_FALSE(is_singular(jacobian(model, q, load)));
        }
        // phi2 = pi/2, phi3 = 0: the rope's translation is the trolley's, two equal columns.
        q[2] = pi / 2;
        q[3] = 0;
        const Jacobian J = jacobian(model, q, load);
        CHECK(rank(J) == 4);
        CHECK(is_singular(J));
    }
}

TEST_CASE("the singular value measures match their definitions on random m x n matrices", "[singularity]") {
    Random random;
    for (int trial = 0; trial < 100; ++trial) {
        const int rows = 1 + trial % 6, cols = 1 + (trial / 6) % 7;
        const Eigen::MatrixXd J = random_matrix(random, rows, cols);
        const Eigen::VectorXd sigma = singular_values(J);
        REQUIRE(sigma.size() == std::min(rows, cols));
        // The eigenvalues of the smaller Gram matrix are sigma^2.
        const Eigen::MatrixXd gram =
            rows <= cols ? Eigen::MatrixXd(J * J.transpose()) : Eigen::MatrixXd(J.transpose() * J);
        Eigen::VectorXd expected =
            Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(gram).eigenvalues().cwiseMax(0).cwiseSqrt();
        std::reverse(expected.data(), expected.data() + expected.size());
        CHECK_THAT(sigma, IsNear(expected, 1e-13));
        // det of the Gram matrix loses digits with its condition number, the square of J's: measured
        // within 3e-13 relative.
        CHECK(manipulability(J) == Approx(std::sqrt(gram.determinant())).epsilon(1e-12));
        CHECK(smallest_singular_value(J) == sigma[sigma.size() - 1]);
        CHECK(rank_tolerance(J) == std::max(rows, cols) * std::numeric_limits<double>::epsilon() * sigma[0]);
        CHECK(rank(J) == std::min(rows, cols));
        CHECK_FALSE(is_singular(J));
        // The explicit tolerance counts the singular values strictly above it.
        const double middle = sigma[sigma.size() / 2];
        CHECK(rank(J, middle) == sigma.size() / 2);
        CHECK(is_singular(J, middle));
    }
}

TEST_CASE("products through a narrower inner dimension have that rank and are singular", "[singularity]") {
    Random random;
    for (int trial = 0; trial < 100; ++trial) {
        const int rows = 2 + trial % 5, cols = 2 + (trial / 5) % 6, inner = 1 + trial % (std::min(rows, cols) - 1);
        const Eigen::MatrixXd J = random_matrix(random, rows, inner) * random_matrix(random, inner, cols);
        INFO(rows << " x " << cols << " through " << inner << ", sigma = " << singular_values(J).transpose());
        CHECK(rank(J) == inner);
        CHECK(is_singular(J));
        CHECK(smallest_singular_value(J) <= rank_tolerance(J));
        CHECK(manipulability(J) <= 1e-14);
    }
}
