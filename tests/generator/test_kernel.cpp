// Kernels are straight-line programs: exact zeros and ones fold, sin/cos are shared, nothing is expanded.
#include "kingen/derive/kernels.hpp"
#include "kingen/opt/dead_code.hpp"
#include "kingen/spec/load.hpp"
#include "symbolic_support.hpp"

#include <catch2/catch.hpp>

namespace {

int trig_calls(const kingen::ir::Kernel& k) {
    int n = 0;
    for (const auto& s : k.steps) n += GiNaC::is_a<GiNaC::function>(s.rhs);
    return n;
}

}  // namespace

TEST_CASE("constant frames fold to numbers: no step at all", "[kernel]") {
    const auto m = kingen::test::spec_model("rpy_pose.yaml");
    const auto k = kingen::derive::pose_kernel(m, m.frame_index("object"));
    CHECK(k.steps.empty());
    CHECK(k.outputs[0].entries[1].is_equal(-1));
    CHECK(k.outputs[0].entries[3].is_equal(-7));
}

TEST_CASE("UR5 tool pose: one sin/cos pair per joint and a handful of steps per joint", "[kernel]") {
    const auto m = kingen::test::spec_model("ur5.yaml");
    const auto k = kingen::opt::remove_dead_code(kingen::derive::pose_kernel(m, m.frame_index("tool0")));
    // Joints 2..4 share their axis: their angle sum needs one extra pair, q2 + q3 and q2 + q3 + q4 two more.
    CHECK(trig_calls(k) <= 2 * 8);
    CHECK(k.steps.size() < 80);
}

TEST_CASE("the tower crane's lecture shortcut: cos(phi2 - pi/2) is sin(phi2), one shared pair", "[kernel]") {
    const auto m = kingen::test::spec_model("tower_crane.yaml");
    const auto k = kingen::derive::pose_kernel(m, m.frame_index("load"));
    CHECK(trig_calls(k) == 6);
}

TEST_CASE("dead code removal keeps exactly what the outputs need", "[kernel]") {
    const auto m = kingen::test::spec_model("two_link_arm.yaml");
    const auto full = kingen::derive::position_kernel(m, m.point_index("com2"));
    const auto pruned = kingen::opt::remove_dead_code(full);
    CHECK(pruned.steps.size() <= full.steps.size());
    for (const auto& out : pruned.outputs[0].entries)
        for (const auto& s : full.steps)
            if (out.has(s.lhs)) {
                bool kept = false;
                for (const auto& p : pruned.steps) kept = kept || p.lhs.is_equal(s.lhs);
                CHECK(kept);
            }
}

TEST_CASE("fixed parameters fold into the code; the others stay run-time symbols", "[kernel][parameters]") {
    const auto m = kingen::model::build(kingen::spec::parse(R"yaml(
kingen: 1
name: folded
parameters:
  twist: { value: pi/2, fixed: true }
  length: 0.3
joints:
  - { name: q, type: revolute }
frames:
  - { name: link, parent: world, transform: "Rz(q) Rx(twist) Tx(length)" }
)yaml", "folded.yaml"));
    CHECK(m.parameters[0].fixed);
    CHECK_FALSE(m.parameters[1].fixed);
    const auto k = kingen::derive::pose_kernel(m, m.frame_index("link"));
    // Rx(pi/2) is a permutation once folded: only the sin/cos of q and the two products with `length` remain.
    CHECK(trig_calls(k) == 2);
    bool uses_length = false;
    for (const auto& s : k.steps) {
        CHECK_FALSE(s.rhs.has(m.parameters[0].symbol));
        uses_length = uses_length || s.rhs.has(m.parameters[1].symbol);
    }
    CHECK(uses_length);
}
