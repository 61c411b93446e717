// The stable order depends on structure and names only: built in any order, an expression prints the same.
#include "kingen/symbolic/stable_order.hpp"
#include "kingen/emit/print_contexts.hpp"

#include <catch2/catch.hpp>

using namespace GiNaC;

TEST_CASE("sums and products print in name order whatever the construction order", "[stable_order]") {
    // Fresh symbols each time: GiNaC's own order would follow their serial numbers and hashes.
    const symbol z("z"), a("a"), m("m");
    const ex e1 = z * cos(a) + a * a - 3 * m + sin(z + a);
    const symbol a2("a"), m2("m"), z2("z");
    const ex e2 = sin(a2 + z2) - 3 * m2 + a2 * a2 + cos(a2) * z2;
    CHECK(kingen::emit::to_text(e1) == kingen::emit::to_text(e2));
    CHECK(kingen::emit::to_text(e1) == "a^2 + sin(a + z) - 3*m + z*cos(a)");
    CHECK(kingen::symbolic::stable_compare(e1, e2.subs(lst{a2 == a, m2 == m, z2 == z})) == 0);
}

TEST_CASE("stable_compare is a strict order", "[stable_order]") {
    const symbol x("x"), y("y");
    const kingen::symbolic::StableLess less;
    CHECK(less(x, y));
    CHECK_FALSE(less(y, x));
    CHECK_FALSE(less(x, x));
    CHECK(less(ex(x), ex(2 * x + y)) != less(ex(2 * x + y), ex(x)));
}
