#include "kingen/derive/jacobian.hpp"

namespace kingen::derive {
namespace {

Vec3 cross(const Vec3& a, const Vec3& b) {
    return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}

Vec3 bound(Sink& sink, const Vec3& v) { return {sink.bind(v[0]), sink.bind(v[1]), sink.bind(v[2])}; }

Vec3 plus(const Vec3& a, const Vec3& b, const GiNaC::ex& k = 1) { return {a[0] + k * b[0], a[1] + k * b[1], a[2] + k * b[2]}; }

// Exactly, as GiNaC's canonical products show it: the same direction (a DH offset d along the joint axis, a flange
// on the last axis) gives z × z = 0 term by term. Testing the direction suffices because the chain walker makes
// every increment amount · direction.
bool parallel(const Vec3& axis, const Vec3& direction) {
    const Vec3 c = cross(axis, direction);
    return c[0].is_zero() && c[1].is_zero() && c[2].is_zero();
}

}  // namespace

Jacobian geometric_jacobian(Sink& sink, const std::vector<Event>& events, int dof) {
    const Vec3 zero{0, 0, 0};
    std::vector<Vec3> linear(dof, zero), angular(dof, zero);
    Vec3 arm = zero;                         // p − o: from the current motion to the end point
    Vec3 arm_at_rotation = zero;             // p − o at the rotation last passed
    std::vector<const Event*> translations;  // since then
    for (auto e = events.rbegin(); e != events.rend(); ++e) {
        if (e->kind == model::Motion::Kind::rotation) {
            // The increments along this axis drop out of z × (p − o): leaving them out of the lever arm keeps a
            // moment that is zero exactly (a tip on the axis) from being computed as a rounded difference.
            Vec3 lever = arm_at_rotation;
            bool dropped = false;
            for (const Event* t : translations) {
                if (parallel(e->axis, t->axis)) dropped = true;
                else lever = plus(lever, t->increment);
            }
            const Vec3 moment = bound(sink, cross(e->axis, dropped ? bound(sink, lever) : arm));
            arm_at_rotation = arm;
            translations.clear();
            for (const auto& [joint, k] : e->rates) {
                linear[joint] = plus(linear[joint], moment, k);
                angular[joint] = plus(angular[joint], e->axis, k);
            }
        } else {
            for (const auto& [joint, k] : e->rates) linear[joint] = plus(linear[joint], e->axis, k);
            arm = bound(sink, plus(arm, e->increment));
            translations.push_back(&*e);
        }
    }
    Jacobian j{arm, {}, {}};
    for (int i = 0; i < dof; ++i) {
        j.linear.push_back(bound(sink, linear[i]));
        j.angular.push_back(bound(sink, angular[i]));
    }
    return j;
}

std::array<GiNaC::ex, 6> jacobian_dot_qdot(Sink& sink, const std::vector<Event>& events,
                                           const std::vector<GiNaC::symbol>& qd) {
    Vec3 omega{0, 0, 0}, alpha{0, 0, 0}, a{0, 0, 0};
    for (const Event& e : events) {
        GiNaC::ex rate = 0;
        for (const auto& [joint, k] : e.rates) rate += k * qd[joint];
        if (e.kind == model::Motion::Kind::rotation) {
            // The axis is fixed in the frame before the motion, so it turns with omega: ż = ω × z.
            alpha = bound(sink, plus(alpha, cross(omega, e.axis), rate));
            omega = bound(sink, plus(omega, e.axis, rate));
        } else {
            // d²/dt² of (axis·d) without q̈: α × (e d) + ω × (ω × (e d)) + 2 ω × (e ḋ).
            const Vec3 spin = bound(sink, cross(omega, e.increment));
            Vec3 sum = plus(plus(a, cross(alpha, e.increment)), cross(omega, spin));
            if (!rate.is_zero()) sum = plus(sum, cross(omega, e.axis), 2 * rate);
            a = bound(sink, sum);
        }
    }
    return {a[0], a[1], a[2], alpha[0], alpha[1], alpha[2]};
}

}  // namespace kingen::derive
