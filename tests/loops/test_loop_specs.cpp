// The specs with loops (four_bar, five_bar, delta, parallelogram) through the front end: they load into the
// mechanisms the runtime tests build by hand, close where they should, have the stated mobility, and their
// actuated-joint Jacobians equal differences through the assembly solver.
#include "kingen/model/build.hpp"
#include "kingen/model/to_runtime.hpp"
#include "kingen/rt/assembly.hpp"
#include "kingen/rt/forward_kinematics.hpp"
#include "kingen/rt/loop_constraints.hpp"

#include "assembly_support.hpp"
#include "test_loop_models.hpp"
#include "test_support.hpp"

#include <cmath>
#include <map>
#include <string>
#include <tuple>
#include <vector>

using namespace kingen;
using namespace kingen::rt;
using namespace kingen::rt::test;

namespace {

rt::Model load_spec(const std::string& name, const std::map<std::string, double>& overrides = {}) {
    const model::Model m = model::load(std::string(KINGEN_SPECS_DIR) + "/" + name + ".yaml");
    return model::to_runtime(m, model::parameter_values(m, overrides));
}

Eigen::VectorXd random_angles(Random& random, int dof) {
    Eigen::VectorXd q(dof);
    for (int i = 0; i < dof; ++i) q[i] = random.angle();
    return q;
}

}  // namespace

TEST_CASE("The loop specs load into the hand-built mechanisms: same poses, points, loops and independent joints",
          "[loops][specs]") {
    Parallelogram parallelogram;  // specs/parallelogram.yaml's lengths
    parallelogram.l1 = 1.0;
    parallelogram.l2 = 0.6;
    const std::vector<std::pair<std::string, rt::Model>> cases = {{"four_bar", FourBar{}.model()},
                                                                  {"five_bar", FiveBar{}.model()},
                                                                  {"delta", Delta{}.model()},
                                                                  {"parallelogram", parallelogram.model()}};
    for (const auto& [name, hand] : cases) {
        INFO(name);
        const rt::Model spec = load_spec(name);
        REQUIRE(spec.joint_names == hand.joint_names);
        REQUIRE(spec.frames.size() == hand.frames.size());
        REQUIRE(spec.points.size() == hand.points.size());
        for (std::size_t f = 0; f < hand.frames.size(); ++f) CHECK(spec.frames[f].name == hand.frames[f].name);
        for (std::size_t p = 0; p < hand.points.size(); ++p) CHECK(spec.points[p].name == hand.points[p].name);
        REQUIRE(spec.loops.size() == hand.loops.size());
        for (std::size_t l = 0; l < hand.loops.size(); ++l) {
            const Loop &a = spec.loops[l], &b = hand.loops[l];
            CHECK(a.name == b.name);
            CHECK((a.a.kind == b.a.kind && a.a.index == b.a.index && a.b.kind == b.b.kind && a.b.index == b.b.index));
            CHECK(a.expressed_in == b.expressed_in);
            CHECK(a.components == b.components);
        }
        CHECK(spec.independent == hand.independent);
        Random random;
        Data spec_data(spec), hand_data(hand);
        for (int trial = 0; trial < 100; ++trial) {
            const Eigen::VectorXd q = random_angles(random, spec.dof());
            forward_kinematics(spec, spec_data, q);
            forward_kinematics(hand, hand_data, q);
            for (std::size_t f = 0; f < hand.frames.size(); ++f)
                CHECK_THAT(spec_data.poses[f], IsNear(hand_data.poses[f], 1e-14));
            for (std::size_t p = 0; p < hand.points.size(); ++p)
                CHECK_THAT(spec_data.positions[p], IsNear(hand_data.positions[p], 1e-14));
        }
    }
}

TEST_CASE("specs/four_bar.yaml closes at q_WA = atan2(sqrt 15, 1) with q_AB = q_WC = pi - q_WA; mobility 1",
          "[loops][specs]") {
    const rt::Model model = load_spec("four_bar");
    const double q_WA = std::atan2(std::sqrt(15.0), 1.0);
    const AssemblyResult result = assemble(model, Eigen::Vector3d(q_WA, 1.5, 1.5));
    INFO(to_string(result.status) << " after " << result.iterations << " steps, residual " << result.residual);
    REQUIRE(result.converged());
    CHECK(result.q[0] == q_WA);
    CHECK(result.q[1] == Approx(pi - q_WA).epsilon(0).margin(1e-12));
    CHECK(result.q[2] == Approx(pi - q_WA).epsilon(0).margin(1e-12));
    CHECK(mobility(model, result.q) == 1);
    // The closed form itself closes to rounding.
    CHECK_THAT(constraints(model, Eigen::Vector3d(q_WA, pi - q_WA, pi - q_WA)), IsNear(Eigen::Vector2d::Zero(), 1e-14));
}

TEST_CASE("specs/four_bar.yaml with a 1 m coupler (b = 1) cannot close at q_WA = 0 and says so", "[loops][specs]") {
    const rt::Model model = load_spec("four_bar", {{"b", 1.0}});
    const Eigen::Vector3d start(0.0, 0.3, 0.2);
    const AssemblyResult result = assemble(model, start);
    INFO(to_string(result.status) << " after " << result.iterations << " steps, residual " << result.residual);
    CHECK(result.status == AssemblyStatus::singular);
    CHECK(result.q.allFinite());
    CHECK(result.q[0] == 0.0);
    CHECK(result.residual == Approx(1.0).epsilon(1e-6));  // A's end is 6 from C's pivot, B + C reach 5
}

TEST_CASE("specs/five_bar.yaml out of reach (proximal links pointing outwards) is not assembled", "[loops][specs]") {
    const rt::Model model = load_spec("five_bar");
    const AssemblyResult result = assemble(model, Eigen::Vector4d(pi, 0.0, 0.3, -0.3));
    INFO(to_string(result.status) << " after " << result.iterations << " steps, residual " << result.residual);
    CHECK_FALSE(result.converged());
    CHECK(result.q.allFinite());
    CHECK(result.residual == Approx(0.1).epsilon(1e-6));
}

TEST_CASE("Every loop spec has its mobility at an assembled configuration", "[loops][specs]") {
    const Delta delta;
    const std::vector<std::tuple<std::string, Eigen::VectorXd, int>> cases = {
        {"four_bar", Eigen::Vector3d(0.7, 2.0, 2.0), 1},
        {"five_bar", Eigen::Vector4d(2.0, 1.1, -1.4, 1.3), 2},
        {"delta", delta.symmetric_pose(0.5), 3},
        {"parallelogram", Eigen::Vector4d(0.3, 1.9, 1.2, 2.0), 2}};
    for (const auto& [name, start, expected] : cases) {
        const rt::Model model = load_spec(name);
        const AssemblyResult result = assemble(model, start);
        INFO(name << ": " << to_string(result.status) << ", residual " << result.residual);
        REQUIRE(result.converged());
        CHECK(mobility(model, result.q) == expected);
        CHECK(model.dof() - constraint_count(model) == expected);  // every row independent
    }
}

TEST_CASE("Spec five-bar and delta: end-effector Jacobians w.r.t. the actuated joints equal differences "
          "through the assembly solver",
          "[loops][specs]") {
    // As in the runtime tests: re-assembled to 1e-14, h = 1e-5, errors ~1e-9 at worst.
    constexpr double h = 1e-5, difference_tolerance = 1e-7;
    const Delta delta;
    const std::vector<std::tuple<std::string, Eigen::VectorXd, std::string>> cases = {
        {"five_bar", Eigen::Vector4d(2.0, 1.1, -1.4, 1.3), "tip_left"}, {"delta", delta.symmetric_pose(0.5), "tcp"}};
    for (const auto& [name, start, point_name] : cases) {
        const rt::Model model = load_spec(name);
        AssemblyWorkspace work(model);
        const int point = model.point_index(point_name);
        Eigen::VectorXd q = reassemble(model, work, start, independent_values(work, start));
        Random random;
        for (int trial = 0; trial < 10; ++trial) {
            Eigen::VectorXd q_ind = independent_values(work, start);
            for (Eigen::Index i = 0; i < q_ind.size(); ++i) q_ind[i] += random.uniform(-0.25, 0.25);
            q = reassemble(model, work, q, q_ind);
            INFO(name << ", q = " << q.transpose());
            Eigen::MatrixXd J(6, q_ind.size()), D(3, q_ind.size());
            REQUIRE(independent_point_jacobian(model, work, q, point, J) == ProjectionStatus::ok);
            for (Eigen::Index i = 0; i < q_ind.size(); ++i) {
                const Eigen::VectorXd e = Eigen::VectorXd::Unit(q_ind.size(), i);
                D.col(i) = (position(model, reassemble(model, work, q, q_ind + h * e), point) -
                            position(model, reassemble(model, work, q, q_ind - h * e), point)) /
                           (2 * h);
            }
            CHECK_THAT(Eigen::MatrixXd(J.topRows<3>()), IsNear(D, difference_tolerance));
        }
    }
}
