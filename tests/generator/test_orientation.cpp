// Orientation parametrisations: the product builds R from the angles, the atan2 formulas take them back out,
// also on and near the singular set.
#include "kingen/derive/orientation.hpp"
#include "kingen/model/orientations.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <random>
#include <regex>

using namespace GiNaC;
using kingen::derive::inverse;
using kingen::derive::orientation_product;
using kingen::model::Parametrisation;
using kingen::model::parametrisations;
using kingen::model::to_string;

namespace {

double value(const ex& e) { return ex_to<numeric>(e.evalf()).to_double(); }

matrix numeric_matrix(const matrix& m) {
    matrix out(m.rows(), m.cols());
    for (unsigned i = 0; i < m.rows(); ++i)
        for (unsigned j = 0; j < m.cols(); ++j) out(i, j) = value(m(i, j));
    return out;
}

double distance(const matrix& a, const matrix& b) {
    double d = 0;
    for (unsigned i = 0; i < 3; ++i)
        for (unsigned j = 0; j < 3; ++j) d = std::max(d, std::abs(value(a(i, j) - b(i, j))));
    return d;
}

std::vector<ex> numbers(const std::vector<ex>& es) {
    std::vector<ex> out;
    for (const ex& e : es) out.push_back(value(e));
    return out;
}

Parametrisation named(const char* name) { return kingen::model::parse_parametrisation(name).value(); }

}  // namespace

TEST_CASE("R -> angles -> R for every Euler sequence and RPY at random rotations", "[orientation]") {
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> angle(-3.1, 3.1);
    for (const Parametrisation& as : parametrisations()) {
        if (!as.angles()) continue;
        DYNAMIC_SECTION(to_string(as)) {
            for (int trial = 0; trial < 50; ++trial) {
                const std::vector<ex> angles{angle(rng), angle(rng), angle(rng)};
                const matrix R = numeric_matrix(orientation_product(as, angles));
                const matrix back = numeric_matrix(orientation_product(as, numbers(inverse(as, R).regular)));
                CHECK(distance(R, back) < 1e-12);
            }
        }
    }
}

TEST_CASE("on the singular set the convention (last angle 0) still reproduces R", "[orientation]") {
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> angle(-3.1, 3.1);
    for (const Parametrisation& as : parametrisations()) {
        if (!as.angles()) continue;
        const bool proper = as.proper();
        DYNAMIC_SECTION(to_string(as)) {
            for (const double middle : proper ? std::vector<double>{0.0, M_PI, 1e-9} : std::vector<double>{M_PI / 2, -M_PI / 2, M_PI / 2 - 1e-9}) {
                const std::vector<ex> angles{angle(rng), middle, angle(rng)};
                const matrix R = numeric_matrix(orientation_product(as, angles));
                const auto inv = inverse(as, R);
                const matrix singular = numeric_matrix(orientation_product(as, numbers(inv.singular)));
                CAPTURE(middle);
                const bool exact = middle == 0.0 || middle == M_PI || std::abs(middle) == M_PI / 2;
                CHECK(distance(R, singular) < (exact ? 1e-12 : 1e-8));
                CHECK(value(inv.distance) < 1e-8);
            }
        }
    }
}

TEST_CASE("Loesung 2.2 and 2.3: the lecture's atan2 formulas", "[orientation][lecture]") {
    matrix R(3, 3);
    for (unsigned i = 0; i < 3; ++i)
        for (unsigned j = 0; j < 3; ++j) R(i, j) = symbol("R" + std::to_string(i + 1) + std::to_string(j + 1));
    const auto zyz = inverse(named("zyz"), R);
    CHECK(zyz.regular[0].is_equal(atan2(R(1, 2), R(0, 2))));   // tan phi = R23 / R13
    CHECK(zyz.regular[2].is_equal(atan2(R(2, 1), -R(2, 0))));  // tan psi = -R32 / R31
    const auto rpy = inverse(named("rpy"), R);                  // components (about x, about y, about z)
    CHECK(rpy.regular[2].is_equal(atan2(R(1, 0), R(0, 0))));    // the lecture's phi (about z0): R21 / R11
    CHECK(rpy.regular[0].is_equal(atan2(R(2, 1), R(2, 2))));    // the lecture's psi (about x0): R32 / R33
    CHECK(rpy.regular[1].is_equal(atan2(-R(2, 0), sqrt(R(2, 1) * R(2, 1) + R(2, 2) * R(2, 2)))));
}

TEST_CASE("the slides' example: A from (0 deg, 90 deg, 90 deg) RPY gives back (0, 90, 90) with the free angle 0", "[orientation][lecture]") {
    const matrix A(3, 3, lst{0, -1, 0, 0, 0, 1, -1, 0, 0});
    const auto inv = inverse(named("rpy"), A);
    CHECK(value(inv.distance) == 0);
    const std::vector<ex> angles = numbers(inv.singular);
    CHECK(value(angles[0]) == 0);
    CHECK(value(angles[1]) == Approx(M_PI / 2).epsilon(1e-15));
    CHECK(value(angles[2]) == Approx(M_PI / 2).epsilon(1e-15));
}

TEST_CASE("quaternion (Shepperd, w >= 0) and axis-angle reproduce R", "[orientation]") {
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> angle(-3.1, 3.1);
    for (int trial = 0; trial < 100; ++trial) {
        // Include rotations by almost pi, where the trace is close to -1 and w is small.
        const std::vector<ex> angles{angle(rng), trial % 10 == 0 ? 3.14159 : angle(rng), angle(rng)};
        const matrix R = numeric_matrix(orientation_product(named("xyz"), angles));
        const std::vector<ex> q = numbers(inverse(named("quaternion"), R).regular);
        const double w = value(q[0]), x = value(q[1]), y = value(q[2]), z = value(q[3]);
        CHECK(w >= 0);
        CHECK(std::abs(w * w + x * x + y * y + z * z - 1) < 1e-12);
        // R(q) = I + 2w S(v) + 2 S(v)^2 with v = (x, y, z).
        const matrix Rq(3, 3, lst{1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y),
                                  2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x),
                                  2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)});
        CHECK(distance(R, Rq) < 1e-12);
        const std::vector<ex> aa = numbers(inverse(named("axis_angle"), R).regular);
        const double theta = value(aa[3]);
        CHECK(std::abs(value(aa[0] * aa[0] + aa[1] * aa[1] + aa[2] * aa[2]) - 1) < 1e-12);
        CHECK(std::abs(std::cos(theta / 2) - w) < 1e-12);
    }
}

TEST_CASE("quaternion and axis-angle of a rotation about one fixed axis: no division by an exact zero", "[orientation]") {
    // Rz(phi): the x and y candidates' radicands 1 + R00 - R11 - R22 and 1 - R00 + R11 - R22 are exactly 0.
    const symbol phi("phi");
    const matrix R = orientation_product(named("zyz"), {phi, 0, 0});
    const Parametrisation quaternion = named("quaternion"), axis_angle = named("axis_angle");
    const kingen::derive::Inverse q = inverse(quaternion, R), aa = inverse(axis_angle, R);  // threw before
    for (double a : {-3.0, -1.2, 0.4, 2.9}) {
        const exmap at{{phi, a}};
        CHECK(std::abs(value(q.regular[0].subs(at)) - std::cos(a / 2) * (std::cos(a / 2) < 0 ? -1 : 1)) < 1e-12);
        CHECK(std::abs(value(q.regular[1].subs(at))) < 1e-12);
        CHECK(std::abs(value(q.regular[2].subs(at))) < 1e-12);
        CHECK(std::abs(std::abs(value(q.regular[3].subs(at))) - std::abs(std::sin(a / 2))) < 1e-12);
        CHECK(std::abs(std::abs(value(aa.regular[2].subs(at))) - 1) < 1e-12);  // the axis is z
        CHECK(std::abs(value(aa.regular[3].subs(at)) - std::abs(a)) < 1e-12);  // the angle, in [0, pi]
    }
}

TEST_CASE("the robust last angle equals the textbook one, and stays exact 1e-9 from the singular set", "[orientation]") {
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> angle(-3.1, 3.1);
    for (const Parametrisation& as : parametrisations()) {
        if (!as.angles()) continue;
        const bool proper = as.proper();
        DYNAMIC_SECTION(to_string(as)) {
            for (int trial = 0; trial < 20; ++trial) {
                const double middle = trial % 2 ? angle(rng) : (proper ? 1e-9 : M_PI / 2 - 1e-9);
                const matrix R = numeric_matrix(orientation_product(as, {angle(rng), middle, angle(rng)}));
                const auto inv = inverse(as, R);
                const matrix robust = numeric_matrix(orientation_product(as, numbers(inv.robust)));
                CHECK(distance(R, robust) < 1e-14);
                if (trial % 2) CHECK(distance(R, numeric_matrix(orientation_product(as, numbers(inv.regular)))) < 1e-12);
            }
        }
    }
}

TEST_CASE("the singular set's text names the combination of the outer angles that R still determines", "[orientation]") {
    // e.g. "cos(theta) = 0: only phi + psi (theta = pi/2) or phi - psi (theta = -pi/2) is determined; psi = 0 is chosen"
    const std::regex text(R"(^(sin|cos)\((\w+)\) = 0: only (\w+) ([+-]) (\w+) \((\w+) = ([^)]+)\) or (\w+) ([+-]) (\w+) \((\w+) = ([^)]+)\) is determined; (\w+) = 0 is chosen$)");
    symtab constants;
    constants["pi"] = Pi;
    std::mt19937 rng(13);
    std::uniform_real_distribution<double> angle(-3.1, 3.1), turn(0.5, 2.5);
    for (const Parametrisation& as : parametrisations()) {
        if (!as.angles()) continue;
        DYNAMIC_SECTION(to_string(as)) {
            const std::vector<std::string> names = kingen::derive::components(as);
            const auto index = [&](const std::string& name) {
                const auto at = std::find(names.begin(), names.end(), name);
                REQUIRE(at != names.end());
                return static_cast<int>(at - names.begin());
            };
            const auto inv = inverse(as, ex_to<matrix>(unit_matrix(3)));
            CAPTURE(inv.singular_set);
            std::smatch match;
            REQUIRE(std::regex_search(inv.singular_set, match, text));
            REQUIRE(index(match[2]) == 1);
            CHECK(inv.singular[index(match[13])].is_zero());
            for (const int at : {3, 8}) {
                // The named combination x ± y stays fixed when x turns by d and y by ∓d; the other one does not.
                const int x = index(match[at]), y = index(match[at + 2]);
                const int sign = match[at + 1] == "+" ? 1 : -1;
                REQUIRE(index(match[at + 3]) == 1);
                REQUIRE((x != 1 && y != 1 && x != y));
                parser reader(constants);
                reader.strict = true;
                const ex middle = reader(match[at + 4].str());
                CHECK(std::abs(value(match[1] == "sin" ? sin(middle) : cos(middle))) < 1e-15);
                for (int trial = 0; trial < 5; ++trial) {
                    std::vector<ex> angles{angle(rng), middle, angle(rng)};
                    const double d = turn(rng);
                    std::vector<ex> kept = angles, changed = angles;
                    kept[x] += d;
                    kept[y] -= sign * d;
                    changed[x] += d;
                    changed[y] += sign * d;
                    const matrix R = numeric_matrix(orientation_product(as, angles));
                    CHECK(distance(R, numeric_matrix(orientation_product(as, kept))) < 1e-12);
                    CHECK(distance(R, numeric_matrix(orientation_product(as, changed))) > 0.1);
                }
            }
        }
    }
}
