// The stable order depends on structure and names only: built in any order, an expression prints the same; distinct
// symbols of one name (a parameter s0 and the temporary s0) still compare unequal, the same way in every run.
#include "kingen/symbolic/stable_order.hpp"
#include "kingen/symbolic/temporary.hpp"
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

TEST_CASE("distinct symbols of one name compare unequal, consistently", "[stable_order]") {
    using kingen::symbolic::make_temporary;
    using kingen::symbolic::stable_compare;
    const symbol t0 = make_temporary("s0");  // made before the user's symbol: the order must not follow creation
    const symbol user("s0"), user2("s0"), a("a"), z("z");
    const symbol t1 = make_temporary("s0");
    const std::vector<ex> all{t1, z, user2, t0, a, user};
    for (const ex& x : all)
        for (const ex& y : all) {
            INFO(x << " (serial " << kingen::symbolic::serial(ex_to<symbol>(x)) << ") against " << y << " (serial "
                   << kingen::symbolic::serial(ex_to<symbol>(y)) << ")");
            CHECK((stable_compare(x, y) == 0) == x.is_equal(y));
            CHECK((stable_compare(x, y) < 0) == (stable_compare(y, x) > 0));
        }
    // By name first; at one name the user's symbols first, in creation order, then the temporaries.
    std::vector<ex> sorted = all;
    std::sort(sorted.begin(), sorted.end(), kingen::symbolic::StableLess{});
    const std::vector<ex> expected{a, user, user2, t0, t1, z};
    for (std::size_t i = 0; i < expected.size(); ++i) CHECK(sorted[i].is_equal(expected[i]));
    // A product of the user's s0 and the temporary s0 has one operand order whichever way it is built.
    CHECK(kingen::symbolic::sorted_operands(user * sin(t0) * t0)[0].is_equal(user));
    CHECK(kingen::symbolic::sorted_operands(t0 * sin(t0) * user)[0].is_equal(user));
    CHECK(stable_compare(user * sin(t0), t0 * sin(user)) != 0);
}

TEST_CASE("only the symbols made by make_temporary are temporaries", "[stable_order]") {
    const symbol user("t0"), temporary = kingen::symbolic::make_temporary("t0");
    const symbol copy = temporary;
    CHECK_FALSE(kingen::symbolic::is_temporary(user));
    CHECK(kingen::symbolic::is_temporary(temporary));
    CHECK(kingen::symbolic::is_temporary(ex_to<symbol>(ex(copy))));
}
