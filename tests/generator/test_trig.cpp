// split_angle takes exact quarter turns and the sign out of an angle, so that cos/sin share evaluations.
#include "kingen/derive/trig.hpp"

#include <catch2/catch.hpp>

using namespace GiNaC;
using kingen::derive::cos_sin;
using kingen::derive::split_angle;

TEST_CASE("quarter turns fold exactly: cos(phi - pi/2) = sin(phi)", "[trig]") {
    const symbol phi("phi"), q("q");
    const std::vector<symbol> joints{phi, q};
    const auto [c, s] = cos_sin(phi - Pi / 2, joints);
    CHECK(c.is_equal(sin(phi)));
    CHECK(s.is_equal(-cos(phi)));
    const auto [c2, s2] = cos_sin(phi + 3 * Pi, joints);
    CHECK(c2.is_equal(-cos(phi)));
    CHECK(s2.is_equal(-sin(phi)));
    CHECK(split_angle(phi + Pi / 2, joints).quarter == 1);
    CHECK(split_angle(phi - Pi / 2, joints).quarter == 3);
}

TEST_CASE("the leading joint's coefficient is made positive", "[trig]") {
    const symbol a("a"), b("b");
    const auto split = split_angle(b - a, {a, b});
    CHECK(split.sign == -1);
    CHECK(split.base.is_equal((a - b).expand()));
    const auto [c, s] = cos_sin(-a, {a, b});
    CHECK(c.is_equal(cos(a)));
    CHECK(s.is_equal(-sin(a)));
}

TEST_CASE("other constants stay inside the argument; pure constants fold", "[trig]") {
    const symbol q("q");
    const auto split = split_angle(q + Pi / 6, {q});
    CHECK(split.quarter == 0);
    CHECK(split.base.is_equal(q + Pi / 6));
    const auto [c, s] = cos_sin(ex(Pi / 2), {q});
    CHECK(c.is_zero());
    CHECK(s.is_equal(1));
    const auto [c3, s3] = cos_sin(ex(Pi / 3), {q});
    CHECK(c3.is_equal(numeric(1, 2)));
}
