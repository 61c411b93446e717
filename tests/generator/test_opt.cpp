// The opt passes change how kernels compute, never what: every optimised kernel of every spec equals its
// unoptimised self at seeded random configurations, and the passes never add work.
#include "kingen/derive/evaluate.hpp"
#include "kingen/derive/kernels.hpp"
#include "kingen/symbolic/select.hpp"
#include "kingen/model/build.hpp"
#include "kingen/opt/cse.hpp"
#include "kingen/opt/dead_code.hpp"
#include "kingen/opt/fold_constants.hpp"
#include "kingen/opt/hoist_trig.hpp"
#include "kingen/opt/op_count.hpp"
#include "kingen/opt/passes.hpp"
#include "kingen/opt/share_factors.hpp"
#include "symbolic_support.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <random>

namespace {

GiNaC::exmap random_inputs(const kingen::model::Model& m, std::mt19937& rng) {
    std::uniform_real_distribution<double> angle(-3.0, 3.0), rate(-2.0, 2.0);
    GiNaC::exmap in;
    for (const auto& p : m.parameters) in[p.symbol] = p.value;
    for (const auto& j : m.joints) {
        in[j.symbol] = angle(rng);
        in[j.velocity] = rate(rng);
    }
    return in;
}

}  // namespace

TEST_CASE("optimised kernels equal the unoptimised ones at random configurations, every spec", "[opt]") {
    std::mt19937 rng(20261213);
    for (const std::string& spec : kingen::test::spec_files()) {
        const kingen::model::Model m = kingen::model::load(spec);
        for (const kingen::ir::Kernel& k : kingen::derive::all_kernels(m)) {
            const kingen::ir::Kernel o = kingen::opt::optimise(k);
            INFO(spec << ": " << k.name());
            for (int n = 0; n < 3; ++n) {
                const GiNaC::exmap in = random_inputs(m, rng);
                const std::vector<double> a = kingen::derive::evaluate(k, in), b = kingen::derive::evaluate(o, in);
                REQUIRE(a.size() == b.size());
                for (std::size_t i = 0; i < a.size(); ++i) {
                    INFO("entry " << i << ": " << a[i] << " vs " << b[i]);
                    if (std::isnan(a[i])) CHECK(std::isnan(b[i]));
                    else CHECK(std::abs(a[i] - b[i]) <= 1e-13 * std::max(1.0, std::abs(a[i])));
                }
            }
            // No pass adds arithmetic or calls; outputs stay operands.
            const kingen::opt::OpCount before = kingen::opt::count_ops(kingen::opt::remove_dead_code(k)),
                                       after = kingen::opt::count_ops(o);
            CHECK(after.calls() <= before.calls());
            CHECK(after.add + after.div <= before.add + before.div);
            for (const auto& out : o.outputs)
                for (const auto& e : out.entries) CHECK(kingen::ir::is_operand(e));
        }
    }
}

TEST_CASE("CSE gives a repeated radicand one sqrt and a repeated reciprocal one division", "[opt]") {
    using namespace kingen;
    const GiNaC::symbol x("x"), y("y"), t0("t0"), t1("t1"), t2("t2");
    ir::Kernel k;
    k.target = "shared";
    k.steps = {{t0, GiNaC::sqrt(x) + x}, {t1, 2 * GiNaC::sqrt(x) / y}, {t2, x / y}};
    k.outputs = {{"y", 3, 1, {t0, t1, t2}}};
    const auto before = opt::count_ops(opt::remove_dead_code(k));
    const auto after = opt::count_ops(opt::optimise(k));
    CHECK(before.sqrt == 2);
    CHECK(before.div == 2);
    CHECK(after.sqrt == 1);
    CHECK(after.div == 1);
}

TEST_CASE("Shepperd's quaternion takes one sqrt and one division: only the chosen case's", "[opt]") {
    const auto m = kingen::test::spec_model("ur5.yaml");
    const auto k = kingen::derive::orientation_kernel(m, m.orientations[0]);  // quaternion
    REQUIRE(k.name() == "orientation_tool0_quaternion");
    const auto after = kingen::opt::count_ops(kingen::opt::optimise(k));
    CHECK(after.sqrt == 1);
    CHECK(after.div == 1);
}

TEST_CASE("the passes are deterministic and idempotent", "[opt]") {
    const auto m = kingen::test::spec_model("panda.yaml");
    for (const auto& k : kingen::derive::all_kernels(m)) {
        const auto once = kingen::opt::optimise(k);
        const auto twice = kingen::opt::optimise(once);
        INFO(k.name());
        CHECK(kingen::opt::ops_summary(kingen::opt::count_ops(once)) == kingen::opt::ops_summary(kingen::opt::count_ops(twice)));
    }
}

TEST_CASE("constant folding resolves selects decided by numbers and drops operand steps", "[opt]") {
    using namespace kingen;
    const GiNaC::symbol x("x"), t0("t0"), t1("t1"), t2("t2");
    ir::Kernel k;
    k.target = "folded";
    k.steps = {{t0, -x}, {t1, symbolic::select(GiNaC::ex(2) > GiNaC::ex(1), t0 * x, x)}, {t2, symbolic::select(x > 0, t1, t1) + x}};
    k.outputs = {{"y", 2, 1, {t0, t2}}};
    const ir::Kernel f = opt::fold_constants(k);
    REQUIRE(f.steps.size() == 2);
    CHECK(f.steps[0].rhs.is_equal(-x * x));
    CHECK(f.steps[1].rhs.is_equal(f.steps[0].lhs + x));
    CHECK(f.outputs[0].entries[0].is_equal(-x));
}

TEST_CASE("trig hoisting: independent sin/cos first, after what their angles need; dependent ones stay", "[opt]") {
    using namespace kingen;
    const GiNaC::symbol x("x"), y("y"), t0("t0"), c1("c1"), t2("t2"), s3("s3"), c4("c4"), t5("t5");
    ir::Kernel k;
    k.target = "hoisted";
    // t0 is what the second angle needs; c4 takes the cosine of a value computed from a sine.
    k.steps = {{t0, 2 * y}, {c1, GiNaC::cos(x)}, {t2, c1 * x}, {s3, GiNaC::sin(t0)}, {c4, GiNaC::cos(s3 * x)},
               {t5, t2 + c4}};
    k.outputs = {{"y", 1, 1, {t5}}};
    const ir::Kernel h = opt::hoist_trig(k);
    std::vector<std::string> order;
    for (const ir::Step& s : h.steps) order.push_back(s.lhs.get_name());
    CHECK(order == std::vector<std::string>{"t0", "c1", "s3", "t2", "c4", "t5"});
}

TEST_CASE("factor sharing: k (x y) and k (x z) become u = k x, u y and u z, only where the products have one use", "[opt]") {
    using namespace kingen;
    const GiNaC::symbol x("x"), y("y"), z("z"), t0("t0"), t1("t1"), t2("t2"), t3("t3"), t4("t4"), t5("t5");
    ir::Kernel k;
    k.target = "shared";
    // t1 and t3 scale single-use products sharing x by 3; t5 scales t4, which is also an output.
    k.steps = {{t0, x * y}, {t1, 3 * t0}, {t2, x * z}, {t3, 3 * t2}, {t4, x * y * z}, {t5, 2 * t4}};
    k.outputs = {{"y", 4, 1, {t1, t3, t5, t4}}};
    const ir::Kernel s = opt::remove_dead_code(opt::share_factors(k));
    REQUIRE(s.steps.size() == 5);
    CHECK(s.steps[0].rhs.is_equal(3 * x));
    CHECK(s.steps[1].lhs.is_equal(t1));
    CHECK(s.steps[1].rhs.is_equal(s.steps[0].lhs * y));
    CHECK(s.steps[2].lhs.is_equal(t3));
    CHECK(s.steps[2].rhs.is_equal(s.steps[0].lhs * z));
    CHECK(s.steps[3].rhs.is_equal(x * y * z));
    CHECK(s.steps[4].rhs.is_equal(2 * t4));
}
