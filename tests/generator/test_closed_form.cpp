// The symbolic poses of the lecture's worked examples equal the matrices printed in the lecture.
#include "kingen/derive/closed_form.hpp"
#include "kingen/derive/kernels.hpp"
#include "symbolic_support.hpp"

#include <catch2/catch.hpp>

using namespace GiNaC;
using kingen::test::spec_model;
using kingen::test::var;
using kingen::test::trig_equal;

namespace {

matrix rotation_of(const matrix& H) {
    return matrix(3, 3, lst{H(0, 0), H(0, 1), H(0, 2), H(1, 0), H(1, 1), H(1, 2), H(2, 0), H(2, 1), H(2, 2)});
}

matrix position_of(const matrix& H) { return matrix(3, 1, lst{H(0, 3), H(1, 3), H(2, 3)}); }

matrix pose(const kingen::model::Model& m, const std::string& frame) {
    return kingen::derive::closed_form_pose(m, m.frame_index(frame));
}

matrix point(const kingen::model::Model& m, const std::string& name) {
    return kingen::derive::closed_form_position(m, m.point_index(name));
}

}  // namespace

TEST_CASE("Euler angles z-y'-z'' give (2.17)", "[closed_form][lecture]") {
    const auto m = spec_model("euler_zyz.yaml");
    const ex cf = cos(var(m, "phi")), sf = sin(var(m, "phi"));
    const ex ct = cos(var(m, "theta")), st = sin(var(m, "theta"));
    const ex cp = cos(var(m, "psi")), sp = sin(var(m, "psi"));
    const matrix lecture(3, 3, lst{ct * cf * cp - sf * sp, -cp * sf - ct * cf * sp, cf * st,
                                   ct * cp * sf + cf * sp, cf * cp - ct * sf * sp, st * sf,
                                   -cp * st, st * sp, ct});
    CHECK(trig_equal(rotation_of(pose(m, "body")), lecture));
    CHECK(trig_equal(position_of(pose(m, "body")), matrix(3, 1, lst{0, 0, 0})));
}

TEST_CASE("Roll-pitch-yaw angles give (2.19)", "[closed_form][lecture]") {
    const auto m = spec_model("rpy.yaml");
    const ex cf = cos(var(m, "phi")), sf = sin(var(m, "phi"));
    const ex ct = cos(var(m, "theta")), st = sin(var(m, "theta"));
    const ex cp = cos(var(m, "psi")), sp = sin(var(m, "psi"));
    const matrix lecture(3, 3, lst{ct * cf, cf * st * sp - cp * sf, cf * cp * st + sf * sp,
                                   ct * sf, cf * cp + st * sf * sp, cp * st * sf - cf * sp,
                                   -st, ct * sp, ct * cp});
    CHECK(trig_equal(rotation_of(pose(m, "body")), lecture));
}

TEST_CASE("Rotations do not commute: Beispiel 2.2 gives (2.11) and (2.12)", "[closed_form][lecture]") {
    const auto m = spec_model("rotation_order.yaml");
    const ex ca = cos(var(m, "alpha")), sa = sin(var(m, "alpha"));
    const ex cb = cos(var(m, "beta")), sb = sin(var(m, "beta"));
    const matrix r211(3, 3, lst{cb, 0, sb, sa * sb, ca, -sa * cb, -ca * sb, sa, ca * cb});
    const matrix r212(3, 3, lst{cb, sa * sb, ca * sb, 0, ca, -sa, -sb, cb * sa, ca * cb});
    CHECK(trig_equal(rotation_of(pose(m, "x_then_y")), r211));
    CHECK(trig_equal(rotation_of(pose(m, "y_then_x")), r212));
    CHECK_FALSE(trig_equal(r211, r212));
}

TEST_CASE("Planar two-link arm: centres of mass and tip (2.32), (2.33) in the lecture's compact form",
          "[closed_form][lecture]") {
    const auto m = spec_model("two_link_arm.yaml");
    const ex phi1 = var(m, "phi1"), phi2 = var(m, "phi2");
    const ex l1 = var(m, "l1"), l2 = var(m, "l2"), lc1 = var(m, "lc1"), lc2 = var(m, "lc2");
    const matrix pc1(3, 1, lst{0, lc1 * cos(phi1), lc1 * sin(phi1)});
    const matrix pe1(3, 1, lst{0, l1 * cos(phi1), l1 * sin(phi1)});
    const matrix pc2(3, 1, lst{0, l1 * cos(phi1) + lc2 * cos(phi1 + phi2), l1 * sin(phi1) + lc2 * sin(phi1 + phi2)});
    const matrix pe2(3, 1, lst{0, l1 * cos(phi1) + l2 * cos(phi1 + phi2), l1 * sin(phi1) + l2 * sin(phi1 + phi2)});
    CHECK(trig_equal(point(m, "com1"), pc1));
    CHECK(trig_equal(position_of(pose(m, "link2")), pe1));
    CHECK(trig_equal(point(m, "com2"), pc2));
    CHECK(trig_equal(position_of(pose(m, "tip")), pe2));
    // Not only equal: literally the lecture's form l1 c1 + l2 c12, never c1 c2 − s1 s2.
    const matrix tip = position_of(pose(m, "tip"));
    for (int i = 0; i < 3; ++i) CHECK((tip(i, 0) - pe2(i, 0)).expand().is_zero());
}

TEST_CASE("Tower crane: trolley and load positions and R_1^2 of Loesung 2.6", "[closed_form][lecture]") {
    const auto m = spec_model("tower_crane.yaml");
    const ex c1 = cos(var(m, "phi1")), s1 = sin(var(m, "phi1"));
    const ex c2 = cos(var(m, "phi2")), s2 = sin(var(m, "phi2"));
    const ex c3 = cos(var(m, "phi3")), s3 = sin(var(m, "phi3"));
    const ex h = var(m, "h"), l1 = var(m, "l1"), l2 = var(m, "l2");
    CHECK(trig_equal(position_of(pose(m, "trolley")), matrix(3, 1, lst{-l1 * s1, c1 * l1, h})));
    const matrix load(3, 1, lst{-s1 * (l1 + c3 * l2 * s2) - c1 * l2 * s3, c1 * (l1 + c3 * l2 * s2) - l2 * s1 * s3,
                                h - c2 * c3 * l2});
    CHECK(trig_equal(position_of(pose(m, "load")), load));
    const matrix r12(3, 3, lst{c3, -s3, 0, s2 * s3, c3 * s2, c2, -c2 * s3, -c2 * c3, s2});
    const matrix trolley_to_rope = kingen::derive::closed_form_pose(m, m.frame_index("trolley"), m.frame_index("rope"));
    CHECK(trig_equal(rotation_of(trolley_to_rope), r12));
    CHECK(trig_equal(position_of(trolley_to_rope), matrix(3, 1, lst{0, 0, 0})));
}

TEST_CASE("Raumkinematik slides: RPY description vector (-7, 0, 8, 0, 90, 90 deg) gives A", "[closed_form][lecture]") {
    const auto m = spec_model("rpy_pose.yaml");
    const matrix A(4, 4, lst{0, -1, 0, -7, 0, 0, 1, 0, -1, 0, 0, 8, 0, 0, 0, 1});
    // Exact: cos(90 deg) folds to 0, not to 6e-17.
    CHECK((pose(m, "object").sub(A)).evalm() == matrix(4, 4));
}

TEST_CASE("Raumkinematik slides: chained poses BKS_1H, 1_2H give BKS_2H", "[closed_form][lecture]") {
    const auto m = spec_model("chained_pose.yaml");
    const matrix H1(4, 4, lst{0, -1, 0, 3, 1, 0, 0, 3, 0, 0, 1, 0, 0, 0, 0, 1});
    const matrix H12(4, 4, lst{-1, 0, 0, -5, 0, -1, 0, -5, 0, 0, 1, 0, 0, 0, 0, 1});
    const matrix H2(4, 4, lst{0, 1, 0, 8, -1, 0, 0, -2, 0, 0, 1, 0, 0, 0, 0, 1});
    CHECK(pose(m, "H1").sub(H1).evalm() == matrix(4, 4));
    CHECK(pose(m, "H2").sub(H2).evalm() == matrix(4, 4));
    CHECK(kingen::derive::closed_form_pose(m, m.frame_index("H1"), m.frame_index("H2")).sub(H12).evalm() == matrix(4, 4));
}

TEST_CASE("The inverse (2.30) undoes a pose: H_F^world H_world^F = E", "[closed_form]") {
    const auto m = spec_model("tower_crane.yaml");
    const int load = m.frame_index("load");
    const matrix product = kingen::derive::closed_form_pose(m, load, 0).mul(pose(m, "load"));
    CHECK(trig_equal(product, unit_matrix(4)));
}

TEST_CASE("H_G^F between two branches goes through their common ancestor", "[closed_form]") {
    const auto m = spec_model("rotation_order.yaml");
    const matrix relative = kingen::derive::closed_form_pose(m, m.frame_index("x_then_y"), m.frame_index("y_then_x"));
    const matrix expected = kingen::derive::inverse_pose(pose(m, "x_then_y"), {}).mul(pose(m, "y_then_x"));
    CHECK(trig_equal(relative, expected));
}

TEST_CASE("UR5: parallel joints 2, 3, 4 merge into sums of angles", "[closed_form]") {
    const auto m = spec_model("ur5.yaml");
    const matrix H = pose(m, "tool0");
    std::ostringstream text;
    text << H;
    // The z axis of joints 2..4 is shared, so their angles appear summed, and no product of their cosines remains.
    CHECK(H.has(cos(var(m, "q2") + var(m, "q3") + var(m, "q4"))));
    CHECK_FALSE(H.has(cos(var(m, "q2")) * cos(var(m, "q3"))));
}

namespace {

kingen::model::Target target(const kingen::model::Model& m, const std::string& name) { return *m.find_target(name); }

}  // namespace

TEST_CASE("Two-link arm: Jacobian and determinant det J_v = l1 l2 sin(phi2) in closed form", "[closed_form][jacobian][lecture]") {
    const auto m = spec_model("two_link_arm.yaml");
    const ex phi1 = var(m, "phi1"), phi2 = var(m, "phi2"), l1 = var(m, "l1"), l2 = var(m, "l2");
    const matrix J = kingen::derive::closed_form_jacobian(m, target(m, "tip"), false);
    const matrix lecture(6, 2, lst{0, 0,
                                   -l1 * sin(phi1) - l2 * sin(phi1 + phi2), -l2 * sin(phi1 + phi2),
                                   l1 * cos(phi1) + l2 * cos(phi1 + phi2), l2 * cos(phi1 + phi2),
                                   1, 1,
                                   0, 0,
                                   0, 0});
    CHECK(J.sub(lecture).evalm() == matrix(6, 2));  // literally the compact form
    const ex det = kingen::derive::closed_form_determinant(J, {ex_to<symbol>(phi1), ex_to<symbol>(phi2)});
    CHECK((det - l1 * l2 * sin(phi2)).expand().is_zero());
}

TEST_CASE("J_v is the derivative of the position (GiNaC's diff, on chains small enough for it)", "[closed_form][jacobian]") {
    for (const auto& [spec, name] : {std::pair<const char*, const char*>{"two_link_arm.yaml", "com2"},
                                     {"tower_crane.yaml", "hook"}, {"scara.yaml", "tcp"}, {"belt_arm.yaml", "hand"}}) {
        DYNAMIC_SECTION(spec) {
            const auto m = spec_model(spec);
            const auto t = target(m, name);
            const matrix J = kingen::derive::closed_form_jacobian(m, t, false);
            const matrix p = t.kind == kingen::model::Target::Kind::point
                                 ? kingen::derive::closed_form_position(m, t.index)
                                 : position_of(kingen::derive::closed_form_pose(m, t.index));
            for (int j = 0; j < m.dof(); ++j)
                for (unsigned i = 0; i < 3; ++i) CHECK(trig_equal(J(i, j), p(i, 0).diff(m.joints[j].symbol)));
        }
    }
}

TEST_CASE("Body Jacobian = diag(R^T, R^T) J", "[closed_form][jacobian]") {
    const auto m = spec_model("tower_crane.yaml");
    const auto t = target(m, "load");
    const matrix J = kingen::derive::closed_form_jacobian(m, t, false);
    const matrix R = rotation_of(pose(m, "load"));
    const matrix body = kingen::derive::closed_form_jacobian(m, t, true);
    for (int c = 0; c < m.dof(); ++c)
        for (unsigned i = 0; i < 3; ++i) {
            ex v = 0, w = 0;
            for (unsigned k = 0; k < 3; ++k) {
                v += R(k, i) * J(k, c);
                w += R(k, i) * J(k + 3, c);
            }
            CHECK(trig_equal(body(i, c), v));
            CHECK(trig_equal(body(i + 3, c), w));
        }
}

TEST_CASE("UR5: det J factors through sin(q3) sin(q5), the elbow and wrist singularities", "[closed_form][jacobian]") {
    const auto m = spec_model("ur5.yaml");
    const ex det = kingen::derive::closed_form_determinant(kingen::derive::closed_form_jacobian(m, target(m, "tool0"), false),
                                                           kingen::derive::joint_symbols(m));
    CHECK_FALSE(det.has(var(m, "q1")));  // the base rotation cannot matter
    CHECK_FALSE(det.has(var(m, "q6")));
    CHECK(det.subs(var(m, "q3") == 0).is_zero());
    CHECK(det.subs(var(m, "q5") == 0).is_zero());
    CHECK_FALSE(det.subs(lst{var(m, "q2") == Pi / 3, var(m, "q3") == Pi / 4, var(m, "q4") == Pi / 5, var(m, "q5") == Pi / 6})
                    .evalf()
                    .is_zero());
}

TEST_CASE("Parallelogram arm (Aufgabe 2.5): the closure constraints are the lecture's two equations", "[closed_form][loops][lecture]") {
    const auto m = spec_model("parallelogram.yaml");
    const ex p1 = var(m, "phi1"), p2 = var(m, "phi2"), p3 = var(m, "phi3"), p4 = var(m, "phi4");
    const ex l1 = var(m, "l1"), l2 = var(m, "l2");
    const matrix lecture(2, 1, lst{l1 * (cos(p1) + cos(p1 + p2 + p3)) + l2 * (cos(p1 + p2) + cos(p1 + p2 + p3 + p4)),
                                   l1 * (sin(p1) + sin(p1 + p2 + p3)) + l2 * (sin(p1 + p2) + sin(p1 + p2 + p3 + p4))});
    const matrix phi = kingen::derive::closed_form_constraints(m);
    for (unsigned i = 0; i < 2; ++i) CHECK((phi(i, 0) - lecture(i, 0)).expand().is_zero());  // literally the lecture's form
    // Closed on the family phi2 = phi4 = pi - phi3, for any phi1 and phi3.
    const matrix on_family = ex_to<matrix>(ex(phi).subs(lst{p2 == Pi - p3, p4 == Pi - p3}));
    CHECK(trig_equal(on_family, matrix(2, 1)));
    const matrix J = kingen::derive::closed_form_constraint_jacobian(m, phi);
    for (int j = 0; j < 4; ++j)
        for (unsigned i = 0; i < 2; ++i) CHECK(trig_equal(J(i, j), phi(i, 0).diff(m.joints[j].symbol)));
}
