// The text, LaTeX and C++ print contexts: the lecture's notation, exact numbers, valid C++.
#include "kingen/emit/print_contexts.hpp"

#include <catch2/catch.hpp>

using namespace GiNaC;
using namespace kingen::emit;

TEST_CASE("text in the lecture's notation", "[print]") {
    const symbol l1("l1"), phi1("phi1"), phi2("phi2");
    CHECK(to_text(l1 * cos(phi1) - l1 * sin(phi1 + phi2)) == "l1*cos(phi1) - l1*sin(phi1 + phi2)");
    CHECK(to_text(numeric(1, 2) * l1) == "l1/2");
    CHECK(to_text(-l1 / phi1) == "-l1/phi1");
    CHECK(to_text(pow(l1 + phi1, 2)) == "(l1 + phi1)^2");
    CHECK(to_text(Pi / 2) == "pi/2");
    CHECK(to_text(ex(0.425)) == "0.425");
}

TEST_CASE("LaTeX uses TeX names and fractions", "[print]") {
    const symbol phi1("phi1", "\\varphi_{1}"), l("l");
    CHECK(to_tex(l * cos(phi1)) == "l \\cos(\\varphi_{1})");
    CHECK(to_tex(l / 2) == "\\frac{l}{2}");
    CHECK(to_tex(sqrt(l)) == "\\sqrt{l}");
}

TEST_CASE("C++: constants as S(literal), symbols renamed, no pow(x, 2.0), no Pi", "[print]") {
    const symbol q0("q0"), h("h"), t("t3");
    const print_cpp::Names names{{q0, "q[0]"}, {h, "S(p.h)"}};
    CHECK(to_cpp(ex(0.425) * cos(q0), names) == "S(0.425)*cos(q[0])");
    CHECK(to_cpp(h - t, names) == "S(p.h) - t3");
    CHECK(to_cpp(pow(h, 2) + t, names) == "t3 + (S(p.h)*S(p.h))");
    CHECK(to_cpp(Pi / 2 * t, names) == "S(1.5707963267948966)*t3");
    CHECK(to_cpp(sqrt(ex(2)) / 2, names) == "S(0.7071067811865476)");
    CHECK(to_cpp(ex(-1), names) == "S(-1)");
}

TEST_CASE("shortest decimals read back to the same double", "[print]") {
    CHECK(shortest(0.089159) == "0.089159");
    CHECK(shortest(2.0) == "2");
    CHECK(std::stod(shortest(0.1 + 0.2)) == 0.1 + 0.2);
}
