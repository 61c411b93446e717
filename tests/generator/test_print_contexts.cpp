// The text, LaTeX, C++ and C print contexts: the lecture's notation, exact numbers, valid C++, and C that
// computes exactly what the C++ computes.
#include "kingen/emit/print_contexts.hpp"

#include "kingen/derive/kernels.hpp"
#include "kingen/opt/passes.hpp"
#include "kingen/symbolic/select.hpp"
#include "symbolic_support.hpp"

#include <catch2/catch.hpp>

#include <regex>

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
    CHECK(to_text(pow(-2, l1)) == "(-2)^l1");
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
    CHECK(to_cpp(pow(h, 2) + t, names) == "t3 + S(p.h)*S(p.h)");
    CHECK(to_cpp(pow(h, 2) * t, names) == "t3*(S(p.h)*S(p.h))");  // in a product the square stays one factor
    CHECK(to_cpp(Pi / 2 * t, names) == "S(1.5707963267948966)*t3");
    CHECK(to_cpp(sqrt(ex(2)) / 2, names) == "S(0.7071067811865476)");
    CHECK(to_cpp(ex(-1), names) == "S(-1)");
}

TEST_CASE("shortest decimals read back to the same double", "[print]") {
    CHECK(shortest(0.089159) == "0.089159");
    CHECK(shortest(2.0) == "2");
    CHECK(std::stod(shortest(0.1 + 0.2)) == 0.1 + 0.2);
}

TEST_CASE("C: numbers as double literals, no S(...), powers and conditionals as in C++", "[print]") {
    const symbol q0("q0"), h("h"), t("t3");
    const print_cpp::Names names{{q0, "q[0]"}, {h, "p->h"}};
    CHECK(to_c(ex(0.425) * cos(q0), names) == "0.425*cos(q[0])");
    CHECK(to_c(2 * t, names) == "2.0*t3");
    CHECK(to_c(t / 2, names) == "0.5*t3");
    CHECK(to_c(1 / t, names) == "1.0/t3");
    CHECK(to_c(-3 / (t * h), names) == "-3.0/(p->h*t3)");
    CHECK(to_c(ex(1e-5) * t, names) == "1e-05*t3");
    CHECK(to_c(ex(-1), names) == "-1.0");
    CHECK(to_c(Pi / 2 * t, names) == "1.5707963267948966*t3");
    CHECK(to_c(pow(h, 2) + t, names) == "t3 + p->h*p->h");
    CHECK(to_c(pow(t, 5), names) == "pow(t3, 5.0)");
    CHECK(to_c(pow(t, numeric(3, 2)), names) == "pow(t3, 1.5)");
    CHECK(to_c(sqrt(t), names) == "sqrt(t3)");
    CHECK(to_c(sqrt(ex(2)) / 2, names) == "0.7071067811865476");
    CHECK(to_c(t <= 2, names) == "t3 <= 2.0");  // alone; inside an expression it is parenthesised
    CHECK(to_c(kingen::symbolic::select(t > h, t, 1), names) == "(t3 > p->h ? t3 : 1.0)");
}

namespace {

// The C++ code with each S(literal) written as a C double literal: a literal without a point or an exponent
// gets ".0". What to_c must print, if it differs from to_cpp in the spelling of numbers only.
std::string c_spelling(const std::string& cpp, int& literals) {
    static const std::regex wrapped(R"(S\(([^()]*)\))");
    std::string c;
    auto rest = cpp.cbegin();
    for (std::sregex_iterator m(cpp.begin(), cpp.end(), wrapped), end; m != end; ++m, ++literals) {
        c.append(rest, (*m)[0].first);
        const std::string literal = (*m)[1];
        c += literal + (literal.find_first_of(".e") == std::string::npos ? ".0" : "");
        rest = (*m)[0].second;
    }
    return c.append(rest, cpp.cend());
}

}  // namespace

TEST_CASE("C and C++ kernels differ in the spelling of numbers only", "[print]") {
    int literals = 0, integers = 0, selects = 0;
    for (const char* spec : {"euler_zyz.yaml", "ur5.yaml", "five_bar.yaml"}) {
        const kingen::model::Model m = kingen::test::spec_model(spec);
        for (kingen::ir::Kernel& derived : kingen::derive::all_kernels(m)) {
            const kingen::ir::Kernel k = kingen::opt::optimise(std::move(derived));
            std::vector<ex> all;
            if (!k.flag.is_zero()) all.push_back(k.flag);
            for (const auto& s : k.steps) all.push_back(s.rhs);
            for (const auto& o : k.outputs) all.insert(all.end(), o.entries.begin(), o.entries.end());
            for (const ex& e : all) {
                const std::string cpp = to_cpp(e, {}), c = to_c(e, {});
                INFO(spec << " " << k.name() << ": " << cpp);
                CHECK(c == c_spelling(cpp, literals));
                integers += std::regex_search(cpp, std::regex(R"(S\(-?[0-9]+\))"));
                selects += c.find(" ? ") != std::string::npos;
            }
        }
    }
    // The kernels have numbers to spell, integers among them, and conditionals.
    CHECK(literals > 100);
    CHECK(integers > 0);
    CHECK(selects > 0);
}
