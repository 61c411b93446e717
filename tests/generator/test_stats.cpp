// Operation counts as the header comments and `kingen stats` report them.
#include "kingen/derive/kernels.hpp"
#include "kingen/symbolic/select.hpp"
#include "kingen/opt/op_count.hpp"
#include "kingen/opt/passes.hpp"
#include "cli_runner.hpp"
#include "symbolic_support.hpp"

#include <catch2/catch.hpp>

using kingen::opt::count_ops;

TEST_CASE("sums, products, negations, powers and divisions", "[stats]") {
    const GiNaC::symbol a("a"), b("b"), c("c"), t0("t0"), t1("t1"), t2("t2"), t3("t3");
    kingen::ir::Kernel k;
    k.steps = {{t0, a + b - c + 1},                     // 3 add
               {t1, -a * b * GiNaC::numeric(1, 2)},      // 2 mul, negation free
               {t2, GiNaC::pow(a, 3) / (b * c)},         // 2 mul (a^3) + 2 div
               {t3, GiNaC::sqrt(a) + GiNaC::pow(b, GiNaC::numeric(-1, 2))}};  // 1 add, 2 sqrt, 1 div
    k.outputs = {{"y", 1, 1, {t3}}};
    const auto n = count_ops(k);
    CHECK(n.add == 4);
    CHECK(n.mul == 4);
    CHECK(n.div == 3);
    CHECK(n.sqrt == 2);
    CHECK(n.temporaries == 4);
}

TEST_CASE("a cos and a sin of one angle are one sincos, their argument counted once", "[stats]") {
    const GiNaC::symbol q0("q0"), q1("q1"), c("c0"), s("s0"), s1("s1");
    kingen::ir::Kernel k;
    k.steps = {{c, GiNaC::cos(q0 + q1)}, {s, GiNaC::sin(q0 + q1)}, {s1, GiNaC::sin(q1)}};
    const auto n = count_ops(k);
    CHECK(n.sincos == 1);
    CHECK(n.sin == 1);
    CHECK(n.cos == 0);
    CHECK(n.add == 1);
    CHECK(kingen::opt::ops_summary(n) == "ops: 0 mul, 1 add, 0 div, 1 sincos, 1 sin, 3 temporaries");
}

TEST_CASE("the UR5 tool pose: six sincos, and the header comment says so", "[stats]") {
    const auto m = kingen::test::spec_model("ur5.yaml");
    const auto k = kingen::opt::optimise(kingen::derive::pose_kernel(m, m.frame_index("tool0")));
    const auto n = count_ops(k);
    CHECK(n.sincos == 6);
    CHECK(n.sin + n.cos + n.div + n.sqrt == 0);
    CHECK(n.temporaries == static_cast<int>(k.steps.size()));
}

TEST_CASE("kingen stats prints one row per generated kernel", "[stats][cli]") {
    const auto run = kingen::test::run_kingen({"stats", std::string(KINGEN_SPECS_DIR) + "/two_link_arm.yaml"});
    REQUIRE(run.exit_code == 0);
    CHECK(run.out.find("two_link_arm: 15 kernels") == 0);
    CHECK(run.out.find("pose_tip ") != std::string::npos);
    CHECK(run.out.find("sincos") != std::string::npos);
}
