// Temporaries get the lecture's names in generated code: c_q234 for cos(q2 + q3 + q4), t1, t2, ... for the rest.
#include "kingen/emit/temporary_names.hpp"

#include <catch2/catch.hpp>

using namespace kingen;

TEST_CASE("cos and sin of joint sums read as the lecture writes them; the rest is numbered densely", "[names]") {
    const GiNaC::symbol q2("q2"), q3("q3"), q4("q4"), c7("c7"), s7("s7"), t3("t3"), u0("u0"), t9("t9");
    ir::Kernel k;
    k.steps = {{c7, GiNaC::cos(q2 + q3 + q4)}, {s7, GiNaC::sin(q2 + q3 + q4)}, {t3, c7 * q2}, {u0, 2 * s7}, {t9, t3 + u0}};
    const emit::SymbolNames names = emit::temporary_names(k);
    CHECK(names.at(c7) == "c_q234");
    CHECK(names.at(s7) == "s_q234");
    CHECK(names.at(t3) == "t1");
    CHECK(names.at(u0) == "t2");
    CHECK(names.at(t9) == "t3");
}

TEST_CASE("an angle that does not abbreviate to an identifier gets a numbered pair, not read as a joint's", "[names]") {
    const GiNaC::symbol q1("q1"), q2("q2"), c0("c0"), s0("s0"), c1("c1"), s1("s1");
    ir::Kernel k;
    k.steps = {{c0, GiNaC::cos(q1 - q2)}, {s0, GiNaC::sin(q1 - q2)}, {c1, GiNaC::cos(2 * q1)}, {s1, GiNaC::sin(2 * q1)}};
    const emit::SymbolNames names = emit::temporary_names(k);
    CHECK(names.at(c0) == "c_angle1");
    CHECK(names.at(s0) == "s_angle1");
    CHECK(names.at(c1) == "c_angle2");
    CHECK(names.at(s1) == "s_angle2");
}
