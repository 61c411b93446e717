// parse_transform: each elementary factor becomes the motions the spec format defines.
#include "kingen/model/transform.hpp"

#include <catch2/catch.hpp>

using namespace GiNaC;
using kingen::model::Motion;

namespace {

std::vector<Motion> parse(const std::string& text, const symtab& symbols) {
    return kingen::model::parse_transform({text, {"test.yaml", 1, 1}}, kingen::model::ExpressionParser(symbols));
}

bool is(const Motion& m, Motion::Kind kind, int axis, const ex& amount) {
    return m.kind == kind && m.axis[axis].is_equal(1) && m.amount.is_equal(amount);
}

}  // namespace

TEST_CASE("RPY, DH and MDH expand in their defined order", "[transform]") {
    const symbol r("r"), p("p"), y("y");
    const symtab s{{"r", r}, {"p", p}, {"y", y}};
    const auto rpy = parse("RPY(r, p, y)", s);
    REQUIRE(rpy.size() == 3);
    CHECK(is(rpy[0], Motion::Kind::rotation, 2, y));
    CHECK(is(rpy[1], Motion::Kind::rotation, 1, p));
    CHECK(is(rpy[2], Motion::Kind::rotation, 0, r));
    const auto dh = parse("DH(r, p, y, pi/2)", s);
    REQUIRE(dh.size() == 4);
    CHECK(is(dh[0], Motion::Kind::rotation, 2, r));
    CHECK(is(dh[1], Motion::Kind::translation, 2, p));
    CHECK(is(dh[2], Motion::Kind::translation, 0, y));
    CHECK(is(dh[3], Motion::Kind::rotation, 0, Pi / 2));
    const auto mdh = parse("MDH(r, p, y, 1)", s);
    CHECK(is(mdh[0], Motion::Kind::rotation, 0, r));
    CHECK(is(mdh[1], Motion::Kind::translation, 0, p));
    CHECK(is(mdh[2], Motion::Kind::rotation, 2, y));
    CHECK(is(mdh[3], Motion::Kind::translation, 2, 1));
}

TEST_CASE("T splits into three translations; Rot normalises its axis exactly; '*' may separate factors", "[transform]") {
    const symbol a("a");
    const auto m = parse("T(1, 2, 3) * Rot(1, 1, 0, a)", {{"a", a}});
    REQUIRE(m.size() == 4);
    CHECK(is(m[2], Motion::Kind::translation, 2, 3));
    CHECK(m[3].axis[0].is_equal(1 / sqrt(ex(2))));
    CHECK(m[3].axis[1].is_equal(1 / sqrt(ex(2))));
    CHECK(m[3].axis[2].is_zero());
    CHECK(parse("", {}).empty());
}

TEST_CASE("deg() is exact", "[transform]") {
    const auto m = parse("Rz(deg(90)) Tx(deg(-180))", {});
    CHECK(m[0].amount.is_equal(Pi / 2));
    CHECK(m[1].amount.is_equal(-Pi));
}
