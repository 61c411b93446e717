// The generated constraint kernels of the loop specs (constraints, constraint_jacobian, constraint_bias,
// joint_map, independent_jacobian_T) against the numeric runtime, which computes them independently from
// forward kinematics, Jacobians and J̇q̇ (loop_constraints.hpp) and by an SVD of Φ_dep (assembly.hpp).
#include "delta.hpp"
#include "five_bar.hpp"
#include "four_bar.hpp"
#include "parallelogram.hpp"

#include "kingen/model/build.hpp"
#include "kingen/model/to_runtime.hpp"
#include "kingen/rt/assembly.hpp"
#include "kingen/rt/forward_kinematics.hpp"
#include "kingen/rt/loop_constraints.hpp"

#include "test_loop_models.hpp"
#include "test_support.hpp"

#include <algorithm>
#include <cmath>
#include <string>

using namespace kingen;
using namespace kingen::rt;
using namespace kingen::rt::test;

namespace {

rt::Model load_spec(const std::string& name) {
    const model::Model m = model::load(std::string(KINGEN_SPECS_DIR) + "/" + name + ".yaml");
    return model::to_runtime(m, model::parameter_values(m));
}

// The smallest cos(θ/2) of the orientation loops' relative rotations (1 if none): where it nears 0, the
// w >= 0 convention may pick either sign after rounding.
double smallest_w(const rt::Model& model, const Eigen::VectorXd& q) {
    Data data(model);
    forward_kinematics(model, data, q);
    double smallest = 1.0;
    for (const Loop& loop : model.loops) {
        if (std::none_of(loop.components.begin(), loop.components.end(), [](int c) { return c >= 3; })) continue;
        const Eigen::Matrix3d R = data.poses[loop.b.index].topLeftCorner<3, 3>().transpose() *
                                  data.poses[loop.a.index].topLeftCorner<3, 3>();
        smallest = std::min(smallest, 0.5 * std::sqrt(std::max(0.0, 1.0 + R.trace())));
    }
    return smallest;
}

struct Target {
    std::string name;
    bool point;
};

// Φ and Φ_q to 1e-12 and Φ̇_q q̇ to 1e-10 (|Φ̇_q q̇| up to ~100 for the four-bar's 4 m links at rates ±2)
// at random configurations; the joint map and the target's independent Jacobian to 1e-10 at assembled ones.
template <int dof, int m, int n, class Phi, class PhiQ, class Bias, class Map, class IndependentJacobian>
void check_kernels(const std::string& spec, const Eigen::VectorXd& start, const Target& target, Phi phi, PhiQ phi_q,
                   Bias bias, Map joint_map, IndependentJacobian independent_jacobian) {
    using Vector = Eigen::Matrix<double, dof, 1>;
    const rt::Model model = load_spec(spec);
    REQUIRE(model.dof() == dof);
    REQUIRE(constraint_count(model) == m);
    REQUIRE(static_cast<int>(model.independent.size()) == n);
    Random random;
    int compared = 0;
    for (int trial = 0; trial < 300 && compared < 200; ++trial) {
        Vector q, qd;
        for (int i = 0; i < dof; ++i) {
            q[i] = random.angle();
            qd[i] = random.uniform(-2, 2);
        }
        if (smallest_w(model, q) < 0.1) continue;
        ++compared;
        INFO(spec << ", q = " << q.transpose() << ", qd = " << qd.transpose());
        CHECK_THAT(Eigen::MatrixXd(phi(q)), IsNear(constraints(model, q), 1e-12));
        CHECK_THAT(Eigen::MatrixXd(phi_q(q)), IsNear(constraint_jacobian(model, q), 1e-12));
        CHECK_THAT(Eigen::MatrixXd(bias(q, qd)), IsNear(constraint_jacobian_dot_qdot(model, q, qd), 1e-10));
    }
    CHECK(compared == 200);

    AssemblyWorkspace work(model);
    const AssemblyResult& first = assemble(model, work, start);
    REQUIRE(first.converged());
    Eigen::VectorXd assembled = first.q;
    for (int trial = 0; trial < 20; ++trial) {
        Eigen::VectorXd moved = assembled;
        for (const int j : work.independent) moved[j] += random.uniform(-0.2, 0.2);
        const AssemblyResult& result = assemble(model, work, moved);
        REQUIRE(result.converged());
        assembled = result.q;
        const Vector q = assembled;
        INFO(spec << ", assembled q = " << q.transpose());
        Eigen::MatrixXd G(dof, n), J(6, n);
        REQUIRE(velocity_map(model, work, q, G) == ProjectionStatus::ok);
        CHECK_THAT(Eigen::MatrixXd(joint_map(q)), IsNear(G, 1e-10));
        const ProjectionStatus status =
            target.point ? independent_point_jacobian(model, work, q, model.point_index(target.name), J)
                         : independent_frame_jacobian(model, work, q, model.frame_index(target.name), J);
        REQUIRE(status == ProjectionStatus::ok);
        CHECK_THAT(Eigen::MatrixXd(independent_jacobian(q)), IsNear(J, 1e-10));
    }
}

}  // namespace

// The kernels of one generated namespace, for check_kernels.
#define KINGEN_LOOP_KERNELS(ns, target)                                                   \
    [](const auto& q) { return ns::constraints(q); },                                     \
        [](const auto& q) { return ns::constraint_jacobian(q); },                         \
        [](const auto& q, const auto& qd) { return ns::constraint_bias(q, qd); },         \
        [](const auto& q) { return ns::joint_map(q); },                                   \
        [](const auto& q) { return ns::independent_jacobian_##target(q); }

TEST_CASE("Generated four_bar constraint kernels equal the runtime", "[loops][kernels]") {
    check_kernels<four_bar::dof, four_bar::constraint_count, four_bar::independent_count>(
        "four_bar", Eigen::Vector3d(0.7, 2.0, 2.0), {"B_end", true}, KINGEN_LOOP_KERNELS(four_bar, B_end));
}

TEST_CASE("Generated five_bar constraint kernels equal the runtime", "[loops][kernels]") {
    check_kernels<five_bar::dof, five_bar::constraint_count, five_bar::independent_count>(
        "five_bar", Eigen::Vector4d(2.0, 1.1, -1.4, 1.3), {"tip_left", true}, KINGEN_LOOP_KERNELS(five_bar, tip_left));
}

TEST_CASE("Generated delta constraint kernels equal the runtime", "[loops][kernels]") {
    const Eigen::VectorXd start = Delta{}.symmetric_pose(0.5);
    check_kernels<delta::dof, delta::constraint_count, delta::independent_count>(
        "delta", start, {"tcp", true}, KINGEN_LOOP_KERNELS(delta, tcp));
    check_kernels<delta::dof, delta::constraint_count, delta::independent_count>(
        "delta", start, {"platform", false}, KINGEN_LOOP_KERNELS(delta, platform));
}

TEST_CASE("Generated parallelogram constraint kernels equal the runtime", "[loops][kernels]") {
    check_kernels<parallelogram::dof, parallelogram::constraint_count, parallelogram::independent_count>(
        "parallelogram", Eigen::Vector4d(0.3, 1.9, 1.2, 2.0), {"G4", false}, KINGEN_LOOP_KERNELS(parallelogram, G4));
}
