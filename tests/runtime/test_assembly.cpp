// Tests of assembly.hpp: Drake's four-bar closure, failures that are reported as such (a four-bar beyond
// its Grashof range, a five-bar out of reach, a non-finite start, the iteration limit), convergence from
// nearby starts, projected velocities and independent-joint Jacobians against differences through the
// solver, and no allocation with a reused workspace.
#include "kingen/rt/assembly.hpp"

#include "allocation_counter.hpp"
#include "assembly_support.hpp"
#include "kingen/rt/forward_kinematics.hpp"
#include "kingen/rt/jacobian.hpp"
#include "test_loop_models.hpp"
#include "test_support.hpp"

#include <cmath>
#include <limits>
#include <string>
#include <vector>

using namespace kingen::rt;
using namespace kingen::rt::test;

namespace {

// d(point position)/d(q_ind) by central differences through the solver: move one independent joint by
// ±h, re-assemble, difference the point's position.
Eigen::MatrixXd difference_through_assembly(const Model& model, AssemblyWorkspace& work, const Eigen::VectorXd& q,
                                            int point, double h) {
    const Eigen::VectorXd q_ind = independent_values(work, q);
    Eigen::MatrixXd D(3, q_ind.size());
    for (Eigen::Index i = 0; i < q_ind.size(); ++i) {
        const Eigen::VectorXd e = Eigen::VectorXd::Unit(q_ind.size(), i);
        const Eigen::Vector3d plus = position(model, reassemble(model, work, q, q_ind + h * e), point);
        const Eigen::Vector3d minus = position(model, reassemble(model, work, q, q_ind - h * e), point);
        D.col(i) = (plus - minus) / (2 * h);
    }
    return D;
}

void check_failure_is_honest(const AssemblyResult& result, const Eigen::VectorXd& start,
                             const std::vector<int>& independent, const AssemblyOptions& options = {}) {
    INFO("status " << to_string(result.status) << " after " << result.iterations << " steps, residual "
                   << result.residual << ", q = " << result.q.transpose());
    CHECK(result.status != AssemblyStatus::converged);
    CHECK_FALSE(result.converged());
    CHECK(result.q.allFinite());
    CHECK(std::isfinite(result.residual));
    CHECK(result.residual > options.tolerance);
    for (const int j : independent) CHECK(result.q[j] == start[j]);
}

}  // namespace

TEST_CASE("Drake's four-bar closes at q_WA = atan2(sqrt 15, 1) with q_AB = q_WC = pi - q_WA", "[assembly]") {
    const Model model = FourBar{}.model();
    const double q_WA = std::atan2(std::sqrt(15.0), 1.0);
    CHECK(q_WA == Approx(1.318116071652818).epsilon(1e-15));  // docs/conventions.md, "Four-bar linkage"
    // From the straight configuration's neighbourhood and from rough guesses on the same branch.
    for (const auto& [q_AB, q_WC] : std::vector<std::pair<double, double>>{{1.5, 1.5}, {2.2, 1.4}, {1.0, 2.5}}) {
        const AssemblyResult result = assemble(model, Eigen::Vector3d(q_WA, q_AB, q_WC));
        INFO("start " << q_AB << ", " << q_WC << ": " << to_string(result.status) << " after " << result.iterations
                      << " steps, residual " << result.residual);
        REQUIRE(result.converged());
        CHECK(result.q[0] == q_WA);  // the independent joint is untouched, bit for bit
        CHECK(result.q[1] == Approx(pi - q_WA).epsilon(0).margin(1e-12));
        CHECK(result.q[2] == Approx(pi - q_WA).epsilon(0).margin(1e-12));
        CHECK(result.residual <= 1e-12);
        CHECK(result.iterations <= 20);
    }
}

TEST_CASE("A four-bar beyond its Grashof range reports that it cannot close, with finite numbers",
          "[assembly]") {
    // With a 1 m coupler, the distance between A's end and C's pivot, sqrt(20 + 16 cos q_WA), must lie
    // in [3, 5]; at q_WA = 0 it is 6. The best the solver can do is the stretched coupler and rocker.
    FourBar short_coupler;
    short_coupler.b = 1;
    const Model model = short_coupler.model();
    AssemblyWorkspace work(model);
    for (const Eigen::Vector3d& start : {Eigen::Vector3d(0, 0.3, 0.2), Eigen::Vector3d(0, -2.0, 2.5)}) {
        const AssemblyResult& result = assemble(model, work, start);
        check_failure_is_honest(result, start, work.independent);
        CHECK(result.status == AssemblyStatus::singular);
        CHECK(result.residual == Approx(1.0).epsilon(1e-6));  // 6 - (1 + 4), in x
    }
    // Inside the range it closes: cos q_WA = 0 gives distance sqrt(20) in [3, 5].
    const AssemblyResult& inside = assemble(model, work, Eigen::Vector3d(pi / 2, 1.0, 1.0));
    CHECK(inside.converged());
}

TEST_CASE("A five-bar target out of reach is reported, not returned as a solution", "[assembly]") {
    // Both proximal links pointing outwards: the elbows are 2 (d + l1) = 0.7 apart, the distal links
    // reach 2 l2 = 0.6.
    const Model model = FiveBar{}.model();
    AssemblyWorkspace work(model);
    const Eigen::Vector4d start(pi, 0.0, 0.3, -0.3);
    const AssemblyResult& result = assemble(model, work, start);
    check_failure_is_honest(result, start, work.independent);
    CHECK(result.status == AssemblyStatus::singular);
    CHECK(result.residual == Approx(0.1).epsilon(1e-6));  // 0.7 - 0.6
}

TEST_CASE("Non-finite starts diverge, the iteration limit is honoured, loopless models are assembled",
          "[assembly]") {
    const Model model = FiveBar{}.model();
    AssemblyWorkspace work(model);
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const AssemblyResult& not_finite = assemble(model, work, Eigen::Vector4d(0.3, nan, 1.0, 1.0));
    CHECK(not_finite.status == AssemblyStatus::diverged);
    CHECK_FALSE(not_finite.converged());
    CHECK(assemble(model, work, Eigen::Vector4d(0.3, 0.1, std::numeric_limits<double>::infinity(), 1.0)).status ==
          AssemblyStatus::diverged);

    AssemblyOptions one_step;
    one_step.max_iterations = 1;
    const Eigen::Vector4d far(2.0, 1.0, 0.5, -0.5);
    const AssemblyResult& limited = assemble(model, work, far, one_step);
    CHECK(limited.status == AssemblyStatus::iteration_limit);
    CHECK(limited.iterations == 1);
    check_failure_is_honest(limited, far, work.independent, one_step);

    const Model tree = TwoLinkArm{}.model();
    const AssemblyResult nothing_to_do = assemble(tree, Eigen::Vector2d(0.1, 0.2));
    CHECK(nothing_to_do.converged());
    CHECK(nothing_to_do.iterations == 0);
    CHECK(nothing_to_do.residual == 0);
}

TEST_CASE("Assembly converges from nearby starts to the same configuration", "[assembly]") {
    // Five-bar: pick the elbows-out branch at the actuated angles, perturb the passive joints by up to
    // ±0.3 rad. Delta: its closed-form symmetric pose, passive joints perturbed by up to ±0.2 rad.
    const Delta delta;
    struct Case {
        std::string name;
        Model model;
        Eigen::VectorXd start;  // roughly assembled
        double spread;
    };
    const std::vector<Case> cases = {{"five-bar", FiveBar{}.model(), Eigen::Vector4d(2.0, 1.1, -1.4, 1.3), 0.3},
                                     {"delta", delta.model(), delta.symmetric_pose(0.5), 0.2},
                                     {"four-bar", FourBar{}.model(), Eigen::Vector3d(0.7, 2.0, 2.0), 0.3}};
    for (const Case& c : cases) {
        AssemblyWorkspace work(c.model);
        const AssemblyResult reference = assemble(c.model, work, c.start);
        INFO(c.name << ": " << to_string(reference.status) << ", residual " << reference.residual);
        REQUIRE(reference.converged());
        CHECK(mobility(c.model, reference.q) == static_cast<int>(work.independent.size()));
        Random random;
        int worst_iterations = 0;
        for (int trial = 0; trial < 200; ++trial) {
            Eigen::VectorXd start = reference.q;
            for (const int d : work.dependent) start[d] += random.uniform(-c.spread, c.spread);
            const AssemblyResult& result = assemble(c.model, work, start);
            INFO("start " << start.transpose() << ": " << to_string(result.status));
            REQUIRE(result.converged());
            CHECK_THAT(result.q, IsNear(reference.q, 1e-10));
            worst_iterations = std::max(worst_iterations, result.iterations);
        }
        CHECK(worst_iterations <= 25);
    }
    // The delta's symmetric pose is a solution already (closed form), so the solver stays there.
    const AssemblyResult symmetric = assemble(delta.model(), delta.symmetric_pose(0.5));
    CHECK(symmetric.converged());
    CHECK(symmetric.iterations == 0);
}

TEST_CASE("Projected velocities satisfy Φ_q q̇ = 0 and match differences of assembled configurations",
          "[assembly]") {
    const Model model = FiveBar{}.model();
    AssemblyWorkspace work(model);
    const Eigen::VectorXd q = assemble(model, work, Eigen::Vector4d(2.0, 1.1, -1.4, 1.3)).q;
    Random random;
    for (int trial = 0; trial < 50; ++trial) {
        Eigen::VectorXd qdot = Eigen::VectorXd::Zero(4);
        qdot[0] = random.uniform(-2, 2);
        qdot[1] = random.uniform(-2, 2);
        const Eigen::VectorXd given = qdot;
        REQUIRE(dependent_velocities(model, work, q, qdot) == ProjectionStatus::ok);
        CHECK(qdot[0] == given[0]);
        CHECK(qdot[1] == given[1]);
        CHECK_THAT(constraint_jacobian(model, q) * qdot, IsNear(Eigen::Vector2d::Zero(), 1e-13));
        // d q / dt along q_ind + t q̇_ind by re-assembling at ±h (truncation ~h^2, rounding ~1e-14 / h).
        constexpr double h = 1e-5;
        const Eigen::VectorXd q_ind = independent_values(work, q), rate = independent_values(work, given);
        const Eigen::VectorXd difference =
            (reassemble(model, work, q, q_ind + h * rate) - reassemble(model, work, q, q_ind - h * rate)) / (2 * h);
        CHECK_THAT(qdot, IsNear(difference, 1e-7));
    }
    // velocity_map's columns are the projected unit rates.
    Eigen::MatrixXd G(4, 2);
    REQUIRE(velocity_map(model, work, q, G) == ProjectionStatus::ok);
    CHECK_THAT(G.topRows<2>(), IsNear(Eigen::Matrix2d::Identity(), 0));
    CHECK_THAT(constraint_jacobian(model, q) * G, IsNear(Eigen::Matrix2d::Zero(), 1e-13));
}

TEST_CASE("Five-bar and delta: the end effector's Jacobian w.r.t. the actuated joints is the difference "
          "through the assembly solver",
          "[assembly]") {
    // Differences of positions re-assembled to 1e-14 over h = 1e-5: truncation ~h^2 / 6 |x'''| ~ 1e-11,
    // rounding ~1e-14 / h = 1e-9.
    constexpr double h = 1e-5, difference_tolerance = 1e-7;
    const Delta delta;
    struct Case {
        std::string name;
        Model model;
        Eigen::VectorXd start;
        double spread;  // of the actuated joints around start
        std::string point;
    };
    const std::vector<Case> cases = {
        {"five-bar", FiveBar{}.model(), Eigen::Vector4d(2.0, 1.1, -1.4, 1.3), 0.25, "tip_left"},
        {"delta", delta.model(), delta.symmetric_pose(0.5), 0.3, "tcp"}};
    for (const Case& c : cases) {
        AssemblyWorkspace work(c.model);
        const int point = c.model.point_index(c.point);
        Eigen::VectorXd q = assemble(c.model, work, c.start).q;
        Random random;
        for (int trial = 0; trial < 20; ++trial) {
            Eigen::VectorXd q_ind = independent_values(work, c.start);
            for (Eigen::Index i = 0; i < q_ind.size(); ++i) q_ind[i] += random.uniform(-c.spread, c.spread);
            q = reassemble(c.model, work, q, q_ind);
            INFO(c.name << ", q = " << q.transpose());
            Eigen::MatrixXd J(6, q_ind.size());
            REQUIRE(independent_point_jacobian(c.model, work, q, point, J) == ProjectionStatus::ok);
            CHECK_THAT(Eigen::MatrixXd(J.topRows<3>()),
                       IsNear(difference_through_assembly(c.model, work, q, point, h), difference_tolerance));
            // It is J G, and for a frame the same construction holds.
            Eigen::MatrixXd G(c.model.dof(), q_ind.size());
            REQUIRE(velocity_map(c.model, work, q, G) == ProjectionStatus::ok);
            CHECK_THAT(J, IsNear(point_jacobian(c.model, q, point) * G, 1e-13));
            const int frame = c.model.points[point].frame;
            REQUIRE(independent_frame_jacobian(c.model, work, q, frame, J) == ProjectionStatus::ok);
            CHECK_THAT(J, IsNear(jacobian(c.model, q, frame) * G, 1e-13));
        }
    }
    // The delta's platform only translates: its angular rows vanish.
    const Model model = delta.model();
    AssemblyWorkspace work(model);
    Eigen::MatrixXd J(6, 3);
    REQUIRE(independent_frame_jacobian(model, work, delta.symmetric_pose(0.4), model.frame_index("platform"), J) ==
            ProjectionStatus::ok);
    CHECK_THAT(Eigen::MatrixXd(J.bottomRows<3>()), IsNear(Eigen::Matrix3d::Zero(), 1e-14));
}

TEST_CASE("Projections report non-square and singular partitions and fill NaN", "[assembly]") {
    // A stretched five-bar (l2 = d, closed at q = (pi/2, pi/2, -pi/2, pi/2)): both distal links lie on
    // one line, so Φ_dep = [∂/∂q3 ∂/∂q4] has parallel columns.
    FiveBar stretched;
    stretched.l2 = stretched.d;
    const Model model = stretched.model();
    const Eigen::Vector4d q(pi / 2, pi / 2, -pi / 2, pi / 2);
    AssemblyWorkspace work(model);
    Eigen::MatrixXd G(4, 2), J(6, 2);
    Eigen::Vector4d qdot(1, 1, 0, 0);
    CHECK(velocity_map(model, work, q, G) == ProjectionStatus::singular);
    CHECK(G.array().isNaN().all());
    CHECK(dependent_velocities(model, work, q, qdot) == ProjectionStatus::singular);
    CHECK(std::isnan(qdot[2]));
    CHECK(std::isnan(qdot[3]));
    CHECK(independent_point_jacobian(model, work, q, 0, J) == ProjectionStatus::singular);
    CHECK(J.array().isNaN().all());
    CHECK(std::string(to_string(ProjectionStatus::singular)) == "singular");

    // Three independent joints leave one dependent joint for two rows.
    AssemblyWorkspace three(FiveBar{}.model(), {0, 1, 2});
    Eigen::MatrixXd G3(4, 3);
    CHECK(velocity_map(model, three, q, G3) == ProjectionStatus::not_square);
    CHECK(G3.array().isNaN().all());
}

TEST_CASE("An explicit independent list replaces Model::independent; bad lists throw", "[assembly]") {
    // The four-bar driven by the rocker C instead: at q_WC = pi - atan2(sqrt 15, 1) it closes with
    // q_WA = atan2(sqrt 15, 1) on the same branch.
    const Model model = FourBar{}.model();
    const double q_WA = std::atan2(std::sqrt(15.0), 1.0);
    AssemblyWorkspace work(model, {2});
    CHECK(work.dependent == std::vector<int>{0, 1});
    const AssemblyResult& result = assemble(model, work, Eigen::Vector3d(1.2, 1.7, pi - q_WA));
    REQUIRE(result.converged());
    CHECK(result.q[0] == Approx(q_WA).epsilon(0).margin(1e-12));
    CHECK(result.q[1] == Approx(pi - q_WA).epsilon(0).margin(1e-12));

    CHECK_THROWS_WITH(AssemblyWorkspace(model, {3}), Catch::Contains("independent joint index 3 is outside [0, 3)"));
    CHECK_THROWS_WITH(AssemblyWorkspace(model, {0, 0}), Catch::Contains("joint 0 ('q_WA') is listed twice"));
    Model bad_loop = model;
    bad_loop.loops[0].a.index = 7;
    CHECK_THROWS_AS(AssemblyWorkspace(bad_loop), std::invalid_argument);
    CHECK_THROWS_WITH(assemble(model, Eigen::Vector2d(0, 0)),
                      "assemble: q_start has 2 entries, but the model has 3 joints");
}

TEST_CASE("Repeated assembly and projection with one workspace allocate nothing", "[assembly]") {
    const Delta delta;
    const Model model = delta.model();
    AssemblyWorkspace work(model);
    Eigen::VectorXd q = assemble(model, work, delta.symmetric_pose(0.5)).q;  // warm up
    Eigen::MatrixXd G(12, 3), J(6, 3);
    Eigen::VectorXd qdot = Eigen::VectorXd::Zero(12), start = q;
    Random random;
    bool all_converged = true;
    const std::size_t before = allocations();
    for (int trial = 0; trial < 20; ++trial) {
        for (int i = 0; i < 3; ++i) start[i] = q[i] + random.uniform(-0.1, 0.1);
        const AssemblyResult& result = assemble(model, work, start);
        all_converged = all_converged && result.converged();
        velocity_map(model, work, result.q, G);
        qdot.head<3>().setOnes();
        dependent_velocities(model, work, result.q, qdot);
        independent_point_jacobian(model, work, result.q, model.point_index("tcp"), J);
        independent_frame_jacobian(model, work, result.q, model.frame_index("platform"), J);
    }
    const std::size_t after = allocations();
    CHECK(after == before);
    CHECK(all_converged);
    CHECK((G.allFinite() && J.allFinite() && qdot.allFinite()));
}
