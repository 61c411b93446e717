// contract_trig writes products of sines and cosines back as functions of summed angles.
#include "kingen/derive/contract_trig.hpp"

#include <catch2/catch.hpp>

using namespace GiNaC;
using kingen::derive::contract_trig;

TEST_CASE("addition theorems contract", "[contract_trig]") {
    const symbol a("a"), b("b"), l("l");
    const std::vector<symbol> joints{a, b};
    CHECK(contract_trig(cos(a) * cos(b) - sin(a) * sin(b), joints).is_equal(cos(a + b)));
    CHECK(contract_trig(cos(a) * cos(b) + sin(a) * sin(b), joints).is_equal(cos(a - b)));
    CHECK(contract_trig(sin(a) * cos(b) + cos(a) * sin(b), joints).is_equal(sin(a + b)));
    CHECK(contract_trig(sin(a) * cos(b) - cos(a) * sin(b), joints).is_equal(sin(a - b)));
    CHECK(contract_trig(l * pow(cos(a), 2) + l * pow(sin(a), 2), joints).is_equal(l));
    // sin(b − a) is written with the first joint's coefficient positive.
    CHECK(contract_trig(sin(b) * cos(a) - cos(b) * sin(a), joints).is_equal(-sin(a - b)));
}

TEST_CASE("contraction needs the same cofactor and leaves the rest alone", "[contract_trig]") {
    const symbol a("a"), b("b"), l("l"), m("m");
    const std::vector<symbol> joints{a, b};
    const ex mismatched = l * cos(a) * cos(b) - m * sin(a) * sin(b);
    CHECK(contract_trig(mismatched, joints).is_equal(mismatched.expand()));
    const ex nested = l * (cos(a) * cos(b) - sin(a) * sin(b)) * cos(b) - l * sin(a + b) * sin(b) + m;
    CHECK(contract_trig(nested, joints).is_equal(l * cos(a + 2 * b) + m));
}
