// Lowering an IK derivation to a straight-line kernel (see lower.hpp).
#include "kingen/ik/lower.hpp"

#include "kingen/derive/program.hpp"
#include "kingen/ik/circle_reduction.hpp"
#include "kingen/ik/equations.hpp"
#include "kingen/symbolic/is_a.hpp"
#include "kingen/symbolic/select.hpp"
#include "kingen/symbolic/stable_order.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <optional>
#include <tuple>
#include <utility>

namespace kingen::ik {
namespace {

using GiNaC::ex;
using GiNaC::sqrt;
using symbolic::select;

// Tolerances, relative to the scalar type's working precision ε (Eigen's dummy_precision, 1e-12 for double):
// a right-hand side within 1e4 ε of the reachable range is a double root, not out of reach; a branch whose
// forward kinematics misses H by more than 1e6 ε (in units of the chain's reach for positions) is not a
// solution: a root of one equation that the others refute.
ex eps() { return ir::precision(); }
ex reach_tolerance() { return 10000 * eps(); }
ex check_tolerance() { return 1000000 * eps(); }
// A step's two roots closer than this (in angle, or in units of the chain's reach) may make the second branch repeat
// an earlier one: only a branch below such a meeting is compared with the earlier ones (the others differ from each
// of them, in the joint of the step where they part, by more than the comparison's tolerance).
ex meeting_tolerance() { return check_tolerance(); }

class Lowering {
public:
    Lowering(const model::Model& model, const Derivation& d)
        : model_(model), d_(d), program_({}), variables_(chain_variables(d.chain)),
          circles_(circle_variables(d.chain.circle_pairs(), variables_)) {
        // The chain's reach at the parameters' defaults: the scale of its lengths, for tolerances on them.
        double reach = 1;
        const GiNaC::exmap values = model.parameter_values();
        const auto length = [&](const GiNaC::matrix& C) {
            ex t2 = 0;
            for (int r = 0; r < 3; ++r) t2 += C(r, 3) * C(r, 3);
            const ex v = GiNaC::evalf(GiNaC::sqrt(t2.subs(values)));
            if (GiNaC::is_a<GiNaC::numeric>(v) && GiNaC::ex_to<GiNaC::numeric>(v).is_real()) reach += GiNaC::ex_to<GiNaC::numeric>(v).to_double();
        };
        length(d.chain.base);
        for (const GiNaC::matrix& C : d.chain.links) length(C);
        reach_ = GiNaC::numeric(static_cast<long>(std::ceil(reach)));
        target_ = rigid_inverse(d.chain.base).mul(d.chain.target_matrix());
        for (int r = 0; r < 3; ++r)
            for (int c = 0; c < 4; ++c) target_(r, c) = bind(target_(r, c));
        split_ = choose_split();
        for (const CirclePair& p : d.chain.constants) {
            constants_[p.c] = program_.bind(GiNaC::cos(p.angle));
            constants_[p.s] = program_.bind(GiNaC::sin(p.angle));
        }
    }

    Lowered run() {
        Branch root;
        root.known = constants_;
        walk(0, root);
        const int dof = model_.dof(), n = static_cast<int>(leaves_.size());
        std::vector<ex> q, valid, singular;
        std::vector<Interval> ranges;
        for (const Branch& b : leaves_) {
            std::vector<ex> row(dof, 0);
            std::vector<Interval> range(dof, Interval{0, 0});
            for (const Unknown& u : d_.chain.unknowns) {
                row[u.joint] = b.q.at(u.joint);
                range[u.joint] = b.range.at(u.joint);
            }
            for (int j : d_.chain.free) {
                row[j] = model_.joints[j].symbol;
                range[j] = Interval{};
            }
            q.insert(q.end(), row.begin(), row.end());
            ranges.insert(ranges.end(), range.begin(), range.end());
            valid.push_back(bind(b.valid * check(b) * (1 + b.repeats)));
            singular.push_back(program_.bind(b.singular));
        }
        ir::Kernel k;
        k.kind = ir::KernelKind::inverse_kinematics;
        k.target = model_.frames[d_.chain.frame].name;
        k.summary = fmt::format("Closed-form inverse kinematics of frame {}: every q with pose_{}(q) = H, {} branches",
                                k.target, k.target, n);
        k.steps = program_.steps();
        k.outputs = {{"branches", n, dof, q}, {"valid", n, 1, valid}, {"singular", n, 1, singular}};
        return {k, ranges};
    }

private:
    // A free angle (step `step`'s, free where `free` > 0) set provisionally to 0 or π (root `sign`), chosen at step
    // `at`, which its d involves, once the steps between are solved (see centring).
    struct Deferred {
        std::size_t step, at;
        ex free;
        int sign;
    };
    struct Branch {
        GiNaC::exmap known;      // the solved joints' c, s (or x), the constants' cos and sin: bound values
        std::map<int, ex> q;     // joint -> its value
        std::map<int, Interval> range;  // joint -> where its value lies
        std::map<int, std::pair<ex, Interval>> phi;  // revolute joint -> its motion's angle and where that lies
        ex valid = 1, singular = 0, repeats = 0;  // products of 0/1, a count, and 0/1
        std::vector<Deferred> deferred;  // free angles whose convention a later step chooses
    };

    ex bind(const ex& e) { return program_.bind(e); }
    // e modulo c² + s² = 1 (ik/circle_reduction), as GiNaC's expansion writes it.
    ex reduce_circles(const ex& e) { return reduce(Polynomial::from(e, variables_), circles_).to_ex(); }
    // A sum inside a product or power gets its own temporary first: Program::bind expands, and a sum of squares
    // expanded is a difference of large products, which loses the small values it exists for.
    ex structured(const ex& e) {
        // A sum's sign inside a product follows GiNaC's hash order: the temporary holds whichever of y and −y
        // comes first in stable order.
        const auto part = [&](const ex& x) {
            const ex y = structured(x);
            if (!symbolic::is_a<GiNaC::add>(y)) return y;
            const ex negated = (-y).expand();
            return symbolic::stable_compare(negated, y.expand()) < 0 ? ex(-bind(negated)) : bind(y);
        };
        // Operands in stable order: the temporaries are made in the order met, and GiNaC's follows hashes.
        if (symbolic::is_a<GiNaC::add>(e)) {
            ex out = 0;
            for (const ex& x : symbolic::sorted_operands(e)) out += structured(x);
            return out;
        }
        if (symbolic::is_a<GiNaC::mul>(e)) {
            ex out = 1;
            for (const ex& x : symbolic::sorted_operands(e)) out *= part(x);
            return out;
        }
        if (symbolic::is_a<GiNaC::power>(e)) return GiNaC::pow(part(e.op(0)), e.op(1));
        return e;
    }
    ex value(const ex& e, const Branch& b) { return bind(structured(e.subs(b.known))); }
    ex scale(int dimension) const { return GiNaC::pow(reach_, dimension); }
    static ex flag(const GiNaC::relational& r) { return select(r, 1, 0); }
    // A product with a negative number in it: the negation of the product without it (bind writes it so).
    static bool negated(const ex& e) {
        if (GiNaC::is_a<GiNaC::numeric>(e)) return GiNaC::ex_to<GiNaC::numeric>(e).is_negative();
        if (!GiNaC::is_a<GiNaC::mul>(e)) return false;
        for (std::size_t i = 0; i < e.nops(); ++i)
            if (GiNaC::is_a<GiNaC::numeric>(e.op(i))) return GiNaC::ex_to<GiNaC::numeric>(e.op(i)).is_negative();
        return false;
    }
    // atan2(s, c) modulo 2π with the signs of s and c taken out, so that branches whose pairs differ only in sign
    // (a wrist flipped, an elbow mirrored) share one call: atan2(−s, c) = −atan2(s, c),
    // atan2(s, −c) = π − atan2(s, c), atan2(−s, −c) = atan2(s, c) − π. No select brings these into (−π, π]: the
    // kernel wraps every angle anyway, and a select on the sign of an angle is a branch the processor mispredicts.
    // `range` gets where the angle lies.
    ex angle(const ex& s, const ex& c, Interval& range) {
        const bool ns = negated(s), nc = negated(c);
        const ex a = bind(GiNaC::atan2(ns ? -s : s, nc ? -c : c));
        range = nc ? (ns ? Interval{-2 * M_PI, 0} : Interval{0, 2 * M_PI}) : Interval{-M_PI, M_PI};
        return nc ? (ns ? a - GiNaC::Pi : GiNaC::Pi - a) : (ns ? -a : a);
    }
    // Where q = (φ − offset) / scale lies for φ within `phi`; anywhere if offset or scale is not a number.
    static Interval solved_range(const Interval& phi, const Unknown& u) {
        const ex offset = GiNaC::evalf(u.offset), scale = GiNaC::evalf(u.scale);
        if (!GiNaC::is_a<GiNaC::numeric>(offset) || !GiNaC::is_a<GiNaC::numeric>(scale)) return {};
        const double o = GiNaC::ex_to<GiNaC::numeric>(offset).to_double();
        const double k = GiNaC::ex_to<GiNaC::numeric>(scale).to_double();
        const double a = (phi.low - o) / k, b = (phi.high - o) / k;
        return {std::min(a, b), std::max(a, b)};
    }
    // The normal equations of rows a_i c + b_i s = d_i in the branch's values: n2 = A + C, det = AC − B², and
    // (cx, sy) = det (cos, sin) of their solution (with B = 0 and A = C, A (cos, sin): the angle is the direction).
    struct Normal {
        ex n2, det, cx, sy;
    };
    Normal normal_equations(const std::vector<Coefficients>& rows, const Branch& b) {
        ex A = 0, B = 0, C = 0, P = 0, Q = 0, exact_A = 0, exact_B = 0, exact_C = 0;
        for (const Coefficients& row : rows) {
            const ex a = value(row.a, b), bb = value(row.b, b), dd = value(row.d, b);
            A += a * a;
            B += a * bb;
            C += bb * bb;
            P += a * dd;
            Q += bb * dd;
            exact_A += row.a * row.a;
            exact_B += row.a * row.b;
            exact_C += row.b * row.b;
        }
        // A, B and C that are numbers on every angle (the rows of a rotation: A = C = 1, B = 0) as those numbers.
        const auto sum = [&](const ex& computed, const ex& exact) {
            const ex reduced = reduce_circles(exact);
            return GiNaC::is_a<GiNaC::numeric>(reduced) ? reduced : bind(computed);
        };
        A = sum(A, exact_A), B = sum(B, exact_B), C = sum(C, exact_C), P = bind(P), Q = bind(Q);
        const bool scaled = GiNaC::is_zero(B) && (A - C).is_zero();
        return {bind(A + C), bind(A * C - B * B), scaled ? P : bind(C * P - B * Q), scaled ? Q : bind(A * Q - B * P)};
    }

    // Whether e involves unknown u.
    static bool involves(const ex& e, const Unknown& u) { return u.prismatic ? e.has(u.d) : e.has(u.c) || e.has(u.s); }

    // The branch with x's cos and sin set to c and s: a probe of how later steps move with x's angle.
    static Branch with(const Branch& b, const Unknown& x, const ex& c, const ex& s) {
        Branch probe = b;
        probe.known[x.c] = c;
        probe.known[x.s] = s;
        return probe;
    }

    // The first step after `index` whose equations involve that step's unknown and otherwise only unknowns solved
    // before it: the step its free angle's convention keeps solvable (its values can be had at `index`).
    std::optional<std::size_t> later_step(std::size_t index) const {
        const std::vector<Unknown>& unknowns = d_.chain.unknowns;
        std::vector<bool> known(unknowns.size(), false);
        for (std::size_t s = 0; s < index; ++s) known[d_.steps[s].unknown] = true;
        const Unknown& free = unknowns[d_.steps[index].unknown];
        for (std::size_t k = index + 1; k < d_.steps.size(); ++k) {
            const Step& step = d_.steps[k];
            bool has_free = false, computable = true;
            for (const Coefficients& row : step.equations)
                for (const ex& e : {row.a, row.b, row.d, step.y}) {
                    has_free = has_free || involves(e, free);
                    for (std::size_t u = 0; u < unknowns.size(); ++u)
                        if (!known[u] && &unknowns[u] != &free && involves(e, unknowns[u])) computable = false;
                }
            if (has_free && computable) return k;
        }
        return std::nullopt;
    }

    // Whether the coefficients of step `index` all vanish where the cos or sin of one joint solved before does (a
    // wrist's q5 = 0): the angle is free on a set of poses, not only where rows happen to be parallel.
    bool vanish_with_a_joint(std::size_t index) const {
        for (std::size_t s = 0; s < index; ++s) {
            const Unknown& u = d_.chain.unknowns[d_.steps[s].unknown];
            if (u.prismatic) continue;
            for (const GiNaC::symbol& v : {u.c, u.s}) {
                bool all = true;
                for (const Coefficients& row : d_.steps[index].equations)
                    all = all && row.a.subs(v == 0).expand().is_zero() && row.b.subs(v == 0).expand().is_zero();
                if (all) return true;
            }
        }
        return false;
    }

    // The revolute unknown's angle φ = offset + scale q at the middle of its joint's limits (q = 0 without limits).
    ex middle(const Unknown& u) const {
        const auto& limits = model_.joints[u.joint].limits;
        if (!limits) return u.offset;
        const ex m = ((limits->first + limits->second) / 2).subs(model_.parameter_values());
        return m.is_zero() ? u.offset : u.offset + u.scale * m;
    }

    // Whether step k solves a c + b s = d (or a c = d, b s = d with a sum of squares) with a and b free of x's
    // angle and d involving it.
    bool centres(std::size_t k, const Unknown& x) const {
        const Step& later = d_.steps[k];
        const Coefficients& e = later.equations.front();
        const bool linear = later.pattern == Pattern::cos_sin || later.pattern == Pattern::cos_and_sin_squared ||
                            later.pattern == Pattern::sin_and_cos_squared;
        return linear && !involves(e.a, x) && !involves(e.b, x) && involves(e.d, x);
    }

    // The direction (x, y), any length, of x's angle φ where step k's d (centres(k, x)) is 0, the middle of its
    // range (the elbow at a right angle, the wrist's bend at ±π/2), taking d(φ) as m + p cos φ + q sin φ through its
    // values at φ = 0, π/2, π (exact where φ moves a point on a circle, or turns an axis about another): of the two
    // roots the one `sign` says, where none is 0 the nearest (for sign −1: φ = 0); (1, 0) and a third entry 1 where d
    // does not move with φ (else 0).
    std::tuple<ex, ex, ex> centring(std::size_t k, const Unknown& x, const Branch& b, int sign) {
        const ex& d = d_.steps[k].equations.front().d;
        const ex d0 = value(d, with(b, x, 1, 0)), d90 = value(d, with(b, x, 0, 1)), d180 = value(d, with(b, x, -1, 0));
        const ex m = bind((d0 + d180) / 2), p = bind((d0 - d180) / 2), q = bind(d90 - m);
        const ex D = bind(p * p + q * q - m * m), w = bind(sqrt(select(D > 0, D, 0)));
        // Where no φ gives 0 both roots are the nearest: the second then keeps the plain convention, 0 (of the two
        // a joint's limits may hold one only: the IRB 120's q1, |q1| <= 165 degrees, where q5 hardly moves with it).
        const ex unreached = sign < 0 ? bind(flag(D < 0)) : ex(0);
        const ex cx = bind(select(unreached > 0, 1, -p * m - sign * q * w));
        const ex sy = bind(select(unreached > 0, 0, -q * m + sign * p * w));
        // d's rounding moves it too: p and q within ε of the step's scale are 0.
        const ex none = bind(flag(p * p + q * q <= GiNaC::pow(eps() * scale(d_.steps[k].dimension), 2)));
        return {bind(select(none > 0, 1, cx)), bind(select(none > 0, 0, sy)), none};
    }

    // The first step after `index` that centres x's angle: where a step a c + b s = d leaves it free, its
    // convention is chosen there, the steps between solved with it provisionally 0 or π (a wrist centre on the base
    // axis: the arm's q2, q3 do not move with q1 there, q5 does).
    std::optional<std::size_t> centring_step(std::size_t index, const Unknown& x) const {
        for (std::size_t k = index + 1; k < d_.steps.size(); ++k)
            if (centres(k, x)) return k;
        return std::nullopt;
    }

    // The convention for the angle φ that pair step `index` leaves free where its coefficients vanish with a joint
    // (vanish_with_a_joint), as a direction (x, y) of any length, chosen so that the later step it enters
    // (later_step) keeps a solution within its joint's reach and limits:
    // - a step that centres φ (a planar arm's elbow from the distance to its wrist point, which φ moves: the UR5's q3
    //   from q6 at q5 = 0): centring's φ;
    // - a step of rows in φ' that turn with φ (axes in line: φ' = Ψ ∓ φ, the Stanford arm's q4, q6 at q5 = 0): φ and
    //   φ' each half the way from the middles of their limits, the turn's sense ∓ read from φ' at φ and φ + π/2.
    // None (φ = 0) otherwise.
    std::optional<std::pair<ex, ex>> convention(std::size_t index, const Branch& b) {
        const std::optional<std::size_t> k = later_step(index);
        if (!k || !vanish_with_a_joint(index)) return std::nullopt;
        const Unknown& x = d_.chain.unknowns[d_.steps[index].unknown];
        const Step& later = d_.steps[*k];
        if (centres(*k, x)) {
            const auto chosen = centring(*k, x, b, 1);
            return std::make_pair(std::get<0>(chosen), std::get<1>(chosen));
        }
        if (later.pattern != Pattern::cos_sin_pair) return std::nullopt;
        const Unknown& y = d_.chain.unknowns[later.unknown];
        if (y.prismatic) return std::nullopt;
        const ex middle_x = middle(x), middle_y = middle(y);
        const ex cm = GiNaC::cos(middle_x), sm = GiNaC::sin(middle_x);
        const Normal at_middle = normal_equations(later.equations, with(b, x, cm, sm));
        const Normal turned = normal_equations(later.equations, with(b, x, -sm, cm));  // at φ = middle + π/2
        // φ' at φ = middle_x, from middle_y: a turn Δ as (X, Y) of length ρ; half of it is (ρ + X, Y).
        const ex cy = GiNaC::cos(middle_y), sy = GiNaC::sin(middle_y);
        const ex X = bind(at_middle.cx * cy + at_middle.sy * sy), Y = bind(at_middle.sy * cy - at_middle.cx * sy);
        const ex rho = bind(sqrt(X * X + Y * Y));
        // φ' turns against φ where turning φ by π/2 turns φ' by −π/2; then φ goes the turn's way.
        const ex against = bind(flag(at_middle.cx * turned.sy - at_middle.sy * turned.cx < 0));
        const ex hx = bind(rho + X), hy = bind(select(against > 0, Y, -Y));
        const ex none = bind(flag(hx * hx + hy * hy <= 0));  // Δ = π (or no φ'): the middle itself
        const ex ux = bind(select(none > 0, 1, hx)), uy = bind(select(none > 0, 0, hy));
        return std::make_pair(bind(ux * cm - uy * sm), bind(uy * cm + ux * sm));
    }

    // The deferred free angles step `index` chooses (centring): each one's c, s, φ and q where it is free; where
    // d does not move with the angle, the next step that centres it may choose.
    Branch choose_deferred(std::size_t index, Branch b) {
        std::vector<Deferred> pending;
        pending.swap(b.deferred);
        for (const Deferred& f : pending) {
            if (f.at != index) {
                b.deferred.push_back(f);
                continue;
            }
            const Unknown& x = d_.chain.unknowns[d_.steps[f.step].unknown];
            const auto [cx, sy, still] = centring(index, x, b, f.sign);
            const ex r = bind(sqrt(cx * cx + sy * sy)), free = bind(f.free * (1 - still));
            Interval range;
            const ex phi = angle(sy, cx, range);
            auto& [old_phi, old_range] = b.phi.at(x.joint);
            old_phi = bind(select(free > 0, phi, old_phi));
            old_range = hull(old_range, range);
            b.known[x.c] = bind(select(free > 0, cx / r, b.known.at(x.c)));
            b.known[x.s] = bind(select(free > 0, sy / r, b.known.at(x.s)));
            b.q[x.joint] = bind((old_phi - x.offset) / x.scale);
            b.range[x.joint] = solved_range(old_range, x);
            if (const std::optional<std::size_t> k = centring_step(index, x))
                b.deferred.push_back({f.step, *k, bind(f.free * still), f.sign});
        }
        return b;
    }

    void walk(std::size_t index, const Branch& given) {
        if (index == d_.steps.size()) {
            leaves_.push_back(given);
            return;
        }
        const Branch b = choose_deferred(index, given);
        const Step& step = d_.steps[index];
        const Unknown& x = d_.chain.unknowns[step.unknown];
        const ex tiny = GiNaC::pow(eps() * scale(step.dimension), 2);  // a squared coefficient that is 0
        // The angle φ within `range`, its cos c and sin s.
        const auto next = [&](Branch nb, const ex& c, const ex& s, const ex& phi, const Interval& range) {
            nb.known[x.c] = c;
            nb.known[x.s] = s;
            nb.phi[x.joint] = {phi, range};
            nb.q[x.joint] = bind((phi - x.offset) / x.scale);
            nb.range[x.joint] = solved_range(range, x);
            walk(index + 1, nb);
        };
        // The atan2 of positive multiples of the angle's sin and cos (raw_s, raw_c), 0 (or π, `turned`) where `free`.
        const auto solved = [&](const ex& raw_s, const ex& raw_c, const ex& free, bool turned, Interval& range) {
            const ex a = angle(raw_s, raw_c, range);
            if (GiNaC::is_zero(free)) return a;
            const double convention = turned ? M_PI : 0;
            range = hull(range, Interval{convention, convention});
            return ex(select(free > 0, turned ? ex(GiNaC::Pi) : ex(0), a));
        };
        const Coefficients& e = step.equations.front();
        switch (step.pattern) {
        case Pattern::cos_sin_pair: {
            const Rotation& rotation = rotation_of(index);
            const Normal normal = normal_equations(rotation.rows, b);
            const ex n2 = normal.n2, cx = normal.cx, sy = normal.sy, r2 = bind(cx * cx + sy * sy);
            // No unique angle: the coefficients vanish (the angle is free: set by convention, flagged), the rows are
            // parallel, or the right-hand sides vanish with them (atan2 would get (0, 0)).
            // Coefficients that vanish with a joint's sin are 0 within that sin's rounding, 100 ε: a wrist's q5 = 0
            // computed as 2e-12 at a nearly folded elbow (Puma 560) still leaves the angle free.
            const ex vanishing = vanish_with_a_joint(index) ? ex(10000 * tiny) : tiny;
            const ex free = bind(flag(n2 <= vanishing) + flag(normal.det <= eps() * n2 * n2) + flag(r2 <= 0));
            Branch nb = b;
            nb.singular = bind(b.singular + flag(free > 0));
            const std::optional<std::pair<ex, ex>> chosen = convention(index, b);
            // The convention's direction where free, the rows' otherwise: one atan2 for both. A component the rows
            // give negated (a mirrored branch: q5 < 0) is negated with the convention's, so that the branches share
            // one atan2 still; there the free case repeats the other branch's, and the mirrored convention is
            // another solution if it reaches.
            const auto use = [&](const ex& convention, const ex& rows) {
                if (negated(rows)) return ex(-bind(select(free > 0, convention, -rows)));
                return bind(select(free > 0, convention, rows));
            };
            const ex use_x = chosen ? use(chosen->first, cx) : cx, use_y = chosen ? use(chosen->second, sy) : sy;
            const ex r = chosen ? bind(sqrt(use_x * use_x + use_y * use_y)) : bind(select(free > 0, 1, sqrt(r2)));
            Interval range;
            ex phi = angle(use_y, use_x, range), c = bind(use_x / r), s = bind(use_y / r);
            const Interval convention_range = chosen ? range : Interval{0, 0};
            if (!rotation.sum.empty()) {  // θ = (θ + ψ) − ψ
                const ex cos_psi = value(rotation.cos, b), sin_psi = value(rotation.sin, b);
                const ex rc = bind(c * cos_psi + s * sin_psi), rs = bind(s * cos_psi - c * sin_psi);
                ex psi = 0;
                for (const auto& [joint, sign] : rotation.sum) {
                    const auto& [angle_k, psi_range] = b.phi.at(joint);
                    psi += sign * angle_k;
                    range = sign > 0 ? Interval{range.low - psi_range.high, range.high - psi_range.low}
                                     : Interval{range.low + psi_range.low, range.high + psi_range.high};
                }
                phi = chosen ? phi - select(free > 0, 0, psi) : phi - psi;
                c = chosen ? bind(select(free > 0, c, rc)) : rc;
                s = chosen ? bind(select(free > 0, s, rs)) : rs;
            }
            range = hull(range, convention_range);
            if (!chosen) {
                phi = select(free > 0, 0, phi);
                c = bind(select(free > 0, 1, c));
                s = bind(select(free > 0, 0, s));
            }
            next(nb, c, s, phi, range);
            return;
        }
        case Pattern::cos_sin: {
            const ex a = value(e.a, b), bb = value(e.b, b), dd = value(e.d, b);
            const ex n2 = bind(a * a + bb * bb), D = bind(n2 - dd * dd);
            const ex free = bind(flag(n2 <= tiny));  // every angle solves it if d vanishes too, none otherwise
            const ex ok = flag(D >= -reach_tolerance() * n2) * (1 - free) + free * flag(dd * dd <= tiny);
            const ex w = bind(sqrt(select(D > 0, D, 0)));
            const ex safe = bind(select(free > 0, 1, n2));
            Branch nb = b;
            nb.valid = bind(b.valid * bind(ok));
            nb.singular = bind(b.singular + free);
            const ex met = bind(flag(free + flag(4 * w * w <= GiNaC::pow(meeting_tolerance(), 2) * n2) > 0));  // 2w/√n2
            // Where every angle solves the equation (a, b and d vanish: not where d or a² + b² is a number other
            // than 0) on a set of poses (a and b in H alone: the wrist centre on the base axis), a later step
            // chooses it (centring_step).
            const auto in_joints = [&](const ex& v) {
                return std::any_of(d_.chain.unknowns.begin(), d_.chain.unknowns.end(),
                                   [&](const Unknown& u) { return involves(v, u); });
            };
            const auto nonzero_number = [](const ex& v) { return GiNaC::is_a<GiNaC::numeric>(v) && !v.is_zero(); };
            const bool on_poses = !nonzero_number(e.d) && !nonzero_number((e.a * e.a + e.b * e.b).expand()) &&
                                  !in_joints(e.a) && !in_joints(e.b);
            const std::optional<std::size_t> deferred = on_poses ? centring_step(index, x) : std::nullopt;
            for (const int sign : {1, -1}) {
                const ex raw_c = bind(a * dd - sign * bb * w), raw_s = bind(bb * dd + sign * a * w);
                Interval range;
                // Free: 0 and π, the two roots' convention (an arm turned to the front or the back; provisional
                // where a later step chooses it).
                const ex phi = solved(raw_s, raw_c, free, sign < 0, range);
                if (sign < 0) nb.repeats = bind(flag(b.repeats + met > 0));
                Branch child = nb;
                if (deferred) child.deferred.push_back({index, *deferred, free, sign});
                next(child, bind(select(free > 0, sign, raw_c / safe)), bind(select(free > 0, 0, raw_s / safe)), phi,
                     range);
            }
            return;
        }
        case Pattern::cos_and_sin_squared:
        case Pattern::sin_and_cos_squared: {
            const bool cosine = step.pattern == Pattern::cos_and_sin_squared;
            const ex a = value(cosine ? e.a : e.b, b), dd = value(e.d, b), y = value(step.y, b);
            const ex degenerate = bind(flag(a * a <= tiny));
            const ex known = bind(select(degenerate > 0, 0, dd / select(degenerate > 0, 1, a)));
            const ex ok = (1 - degenerate) * flag(known * known <= 1 + reach_tolerance()) * flag(y >= -reach_tolerance());
            const ex root = bind(sqrt(select(y > 0, y, 0)));
            for (const int sign : {1, -1}) {
                const ex other = sign * root;
                const ex r = bind(sqrt(known * known + other * other));
                const ex safe = bind(select(r > 0, r, 1));
                Branch nb = b;
                nb.valid = bind(b.valid * bind(ok * flag(r > 0)));
                const ex met = flag(4 * root * root <= GiNaC::pow(meeting_tolerance(), 2) * r * r);  // 2 root / r apart
                if (sign < 0) nb.repeats = bind(flag(b.repeats + met > 0));
                const ex raw_c = cosine ? known : other, raw_s = cosine ? other : known;
                Interval range;
                const ex phi = solved(raw_s, raw_c, 0, false, range);
                next(nb, bind(raw_c / safe), bind(raw_s / safe), phi, range);
            }
            return;
        }
        case Pattern::linear: {
            const ex a = value(e.a, b), dd = value(e.d, b);
            const ex free = bind(flag(a * a <= tiny));
            Branch nb = b;
            nb.valid = bind(b.valid * bind((1 - free) + free * flag(dd * dd <= tiny)));
            nb.singular = bind(b.singular + free);
            solved_length(index, nb, bind(select(free > 0, 0, dd / select(free > 0, 1, a))));
            return;
        }
        case Pattern::linear_group: {
            // x = Σ a d / Σ a², with Σ a² as its number where it is one on every pose (the Stanford arm's 1).
            ex A = 0, exact_A = 0, P = 0, D = 0;
            for (const Coefficients& row : step.equations) {
                const ex a = value(row.a, b), dd = value(row.d, b);
                A += a * a;
                P += a * dd;
                D += dd * dd;
                exact_A += row.a * row.a;
            }
            const ex reduced = reduce_circles(exact_A);
            A = GiNaC::is_a<GiNaC::numeric>(reduced) ? reduced : bind(A);
            P = bind(P);
            // The group's vector vanishes (the length is free: 0 by convention, flagged): a solution where the
            // right-hand sides vanish too.
            const ex free = GiNaC::is_a<GiNaC::numeric>(A) ? ex(0) : bind(flag(A <= tiny));
            Branch nb = b;
            if (!GiNaC::is_zero(free)) {
                nb.valid = bind(b.valid * bind((1 - free) + free * flag(bind(D) <= tiny)));
                nb.singular = bind(b.singular + free);
            }
            solved_length(index, nb, GiNaC::is_zero(free) ? bind(P / A) : bind(select(free > 0, 0, P / select(free > 0, 1, A))));
            return;
        }
        case Pattern::quadratic: {
            // a x² + b x = d: x = (−b ± √(b² + 4ad)) / 2a.
            const ex a = value(e.a, b), bb = value(e.b, b), dd = value(e.d, b);
            const ex D = bind(bb * bb + 4 * a * dd);
            const ex degenerate = bind(flag(a * a <= tiny));
            const ex ok = (1 - degenerate) * flag(D >= -reach_tolerance() * bb * bb);
            const ex w = bind(sqrt(select(D > 0, D, 0)));
            Branch nb = b;
            nb.valid = bind(b.valid * bind(ok));
            const ex met = bind(flag(degenerate + flag(w * w <= GiNaC::pow(meeting_tolerance() * reach_, 2) * a * a) > 0));
            for (const int sign : {1, -1}) {
                if (sign < 0) nb.repeats = bind(flag(b.repeats + met > 0));
                // Bound first: a sum inside the select's quotient would take its sign from GiNaC's hash order.
                const ex numerator = bind(sign * w - bb);
                solved_length(index, nb, bind(select(degenerate > 0, 0, numerator / (2 * select(degenerate > 0, 1, a)))));
            }
            return;
        }
        }
    }

    void solved_length(std::size_t index, Branch nb, const ex& x) {
        const Unknown& u = d_.chain.unknowns[d_.steps[index].unknown];
        nb.known[u.d] = x;
        nb.q[u.joint] = bind((x - u.offset) / u.scale);
        nb.range[u.joint] = Interval{};
        walk(index + 1, nb);
    }

    // A cos_sin_pair step's rows as rows in θ + ψ, ψ = Σ sign_k φ_k a signed sum of angles solved before, where ψ
    // enters the rows only as a rotation: a_i = u_i cos ψ + v_i sin ψ, b_i = v_i cos ψ − u_i sin ψ, with u_i, v_i
    // and d_i free of ψ's joints. Then the branches that differ only in ψ's joints (UR5: q4 given q2 and q3 of
    // parallel axes) share θ + ψ, its atan2 and its normalisation. `sum` empty: the step's own rows.
    struct Rotation {
        std::vector<Coefficients> rows;  // (u_i, v_i, d_i)
        std::vector<std::pair<int, int>> sum;  // (joint, sign)
        ex cos = 1, sin = 0;                   // of ψ, in the joints' c and s
    };
    const Rotation& rotation_of(std::size_t index) {
        if (const auto found = rotations_.find(index); found != rotations_.end()) return found->second;
        const Step& step = d_.steps[index];
        const std::vector<Unknown>& unknowns = d_.chain.unknowns;
        std::vector<int> depth(unknowns.size(), -1);  // the step solving each unknown, -1 for those after this one
        for (std::size_t s = 0; s < index; ++s) depth[d_.steps[s].unknown] = static_cast<int>(s);
        const auto in_row = [&](const Coefficients& r, const Unknown& u) {
            return involves(r.a, u) || involves(r.b, u) || involves(r.d, u);
        };
        const auto deepest = [&](const std::vector<Coefficients>& rows) {
            int out = -1;
            for (std::size_t u = 0; u < unknowns.size(); ++u)
                for (const Coefficients& r : rows)
                    if (depth[u] > out && in_row(r, unknowns[u]))
                        out = depth[u];
            return out;
        };
        std::vector<int> candidates;  // solved revolute unknowns in the rows' a and b
        for (std::size_t u = 0; u < unknowns.size(); ++u)
            for (const Coefficients& r : step.equations)
                if (depth[u] >= 0 && !unknowns[u].prismatic && (involves(r.a, unknowns[u]) || involves(r.b, unknowns[u])) &&
                    (candidates.empty() || candidates.back() != static_cast<int>(u)))
                    candidates.push_back(static_cast<int>(u));
        Rotation best{step.equations, {}, 1, 0};
        int best_depth = deepest(step.equations), best_terms = 0;
        std::vector<int> sign(candidates.size(), -1);
        for (bool more = !candidates.empty() && candidates.size() <= 6; more;) {
            ex cos = 1, sin = 0;  // of ψ: the product of (c_k + i sign_k s_k)
            int terms = 0;
            for (std::size_t k = 0; k < candidates.size(); ++k) {
                if (sign[k] == 0) continue;
                const Unknown& u = unknowns[candidates[k]];
                std::tie(cos, sin) = std::make_pair((cos * u.c - sign[k] * sin * u.s).expand(),
                                                    (sin * u.c + sign[k] * cos * u.s).expand());
                ++terms;
            }
            Rotation r{{}, {}, cos, sin};
            bool free_of_psi = terms > 0;
            for (const Coefficients& row : step.equations) {
                const ex u = reduce_circles(row.a * cos - row.b * sin), v = reduce_circles(row.a * sin + row.b * cos);
                for (std::size_t k = 0; k < candidates.size(); ++k)
                    free_of_psi = free_of_psi && (sign[k] == 0 || (!involves(u, unknowns[candidates[k]]) &&
                                                                   !involves(v, unknowns[candidates[k]])));
                r.rows.push_back({u, v, row.d});
            }
            if (free_of_psi) {
                const int d = deepest(r.rows);
                if (d < best_depth || (d == best_depth && !best.sum.empty() && terms < best_terms)) {
                    for (std::size_t k = 0; k < candidates.size(); ++k)
                        if (sign[k] != 0) r.sum.emplace_back(unknowns[candidates[k]].joint, sign[k]);
                    best = r, best_depth = d, best_terms = terms;
                }
            }
            std::size_t k = 0;
            while (k < sign.size() && ++sign[k] == 2) sign[k++] = -1;
            more = k < sign.size();
        }
        return rotations_.emplace(index, best).first->second;
    }

    // 1 where the branch's forward kinematics reproduces the entries of H the derivation read, else 0: through
    // the split (i, j) the constructor chose, L⁻¹ H R⁻¹ = M with L = C_0 A_1 ⋯ A_i, M = A_(i+1) ⋯ A_j and
    // R = A_(j+1) ⋯ A_n. L and R are rigid, so the rotations' miss is the same as FK's; the positions' differs by at
    // most the rotations' miss times the chain's reach, and the tolerances leave orders of magnitude either side.
    ex check(const Branch& b) {
        const auto times = [&](const GiNaC::matrix& X, const GiNaC::matrix& Y) {
            GiNaC::matrix P = X.mul(Y);
            for (int r = 0; r < 3; ++r)
                for (int c = 0; c < 4; ++c) P(r, c) = value(P(r, c), b);
            return P;
        };
        const Chain& chain = d_.chain;
        const auto motion = [&](int k) { return chain.joints[k].mul(chain.links[k]); };
        const GiNaC::matrix unit = GiNaC::ex_to<GiNaC::matrix>(GiNaC::unit_matrix(4));
        GiNaC::matrix T = split_.i < 0 ? unit : target_;  // L⁻¹ H R⁻¹
        GiNaC::matrix M = split_.i < 0 ? chain.base : unit;
        for (int k = 0; k < split_.i; ++k) T = times(rigid_inverse(motion(k)), T);
        for (int k = chain.size() - 1; k >= split_.j; --k) T = times(T, rigid_inverse(motion(k)));
        for (int k = std::max(split_.i, 0); k < split_.j; ++k) M = times(M, motion(k));
        const GiNaC::matrix H = split_.i < 0 ? chain.target_matrix() : T;
        ex rotation = 0, position = 0;
        for (int e : read_entries(d_)) {
            const ex miss = bind(M(e / 4, e % 4) - H(e / 4, e % 4));  // a difference, not its square expanded
            (e % 4 == 3 ? position : rotation) += miss * miss;
        }
        const ex tolerance = check_tolerance() * check_tolerance();
        return bind(flag(bind(rotation) <= tolerance) * flag(bind(position) <= tolerance * reach_ * reach_));
    }

    // The split of the check: the fewest matrix products over all branches, counting each product once per
    // distinct value of the joints it involves (the branches of a prefix share it). i = -1: C_0 A_1 ⋯ A_n against H
    // itself, where the kernel reads only some of H's entries (the split's L⁻¹ H R⁻¹ would mix in the others).
    struct Split {
        int i = -1, j = 0;
    };
    Split choose_split() const {
        const Chain& chain = d_.chain;
        const int n = chain.size();
        std::vector<int> depth(n), after(d_.steps.size());  // the step solving each joint; branches after each step
        for (std::size_t s = 0; s < d_.steps.size(); ++s) {
            depth[d_.steps[s].unknown] = static_cast<int>(s);
            after[s] = (s ? after[s - 1] : 1) * d_.steps[s].solutions();
        }
        const auto distinct = [&](int from, int to, int from2, int to2) {  // joints [from, to) and [from2, to2)
            int deepest = -1;
            for (int k = from; k < to; ++k) deepest = std::max(deepest, depth[k]);
            for (int k = from2; k < to2; ++k) deepest = std::max(deepest, depth[k]);
            return deepest < 0 ? 1 : after[deepest];
        };
        Split best{-1, n};
        if (read_entries(d_).size() < 12) return best;
        long fewest = 0;
        for (int k = 1; k < n; ++k) fewest += distinct(0, k + 1, 0, 0);  // the first product is C_0 A_1 alone
        for (int i = 0; i <= n; ++i)
            for (int j = i; j <= n; ++j) {
                long cost = 0;
                for (int k = 0; k < i; ++k) cost += distinct(0, k + 1, 0, 0);
                for (int k = j; k < n; ++k) cost += distinct(0, i, k, n);
                for (int k = i + 1; k < j; ++k) cost += distinct(i, k + 1, 0, 0);  // M's first product: A_(i+1) alone
                if (cost < fewest) fewest = cost, best = Split{i, j};
            }
        return best;
    }

    const model::Model& model_;
    const Derivation& d_;
    derive::Program program_;
    GiNaC::exmap constants_;
    Variables variables_;
    CircleVariables circles_;
    GiNaC::numeric reach_;
    GiNaC::matrix target_;  // C_0⁻¹ H
    Split split_;
    std::map<std::size_t, Rotation> rotations_;  // rotation_of, per step
    std::vector<Branch> leaves_;
};

}  // namespace

std::vector<int> read_entries(const Derivation& d) {
    std::vector<int> out;
    for (int i = 0; i < 12; ++i) {
        const GiNaC::symbol& h = d.chain.target[i];
        // The position always: the branch check compares it, so that a chain of fewer than 6 joints, whose
        // equations may leave a coordinate out (a crane's x), returns no solution for a position it cannot reach.
        bool read = i % 4 == 3;
        for (const Step& s : d.steps) {
            read = read || s.y.has(h);
            for (const Coefficients& c : s.equations) read = read || c.a.has(h) || c.b.has(h) || c.d.has(h);
        }
        if (read) out.push_back(i);
    }
    return out;
}

Lowered lower(const model::Model& model, const Derivation& derivation) { return Lowering(model, derivation).run(); }

IkKernel ik_kernel(const model::Model& model, const model::IkOutput& output) {
    const Derivation d = derive_ik(model, output.frame, output.free, output.where);
    IkKernel out;
    Lowered lowered = lower(model, d);
    out.kernel = std::move(lowered.kernel);
    out.ranges = std::move(lowered.ranges);
    out.free = output.free;
    out.branches = d.branches();
    out.reads = read_entries(d);
    out.target = d.chain.target;
    out.period.assign(model.dof(), 0);
    out.max_solutions = out.branches;
    const GiNaC::exmap values = model.parameter_values();
    const auto number = [&](const ex& e) { return GiNaC::ex_to<GiNaC::numeric>(GiNaC::evalf(e.subs(values))).to_double(); };
    out.limits.assign(model.dof(), Interval{});
    for (int j = 0; j < model.dof(); ++j)
        if (const auto& limits = model.joints[j].limits) out.limits[j] = {number(limits->first), number(limits->second)};
    for (const Unknown& u : d.chain.unknowns) {
        if (u.prismatic) continue;
        const double period = 2 * M_PI / std::abs(GiNaC::ex_to<GiNaC::numeric>(u.scale).to_double());
        out.period[u.joint] = period;
        if (const auto& limits = model.joints[u.joint].limits) {
            const double span = number(limits->second - limits->first);
            out.max_solutions *= static_cast<long long>(std::floor(span / period)) + 1;
        }
    }
    for (const Step& s : d.steps) {
        const Unknown& u = d.chain.unknowns[s.unknown];
        std::string line = fmt::format("{}: {} ({} solution{}), from", model.joints[u.joint].name, describe(s.pattern),
                                       s.solutions(), s.solutions() > 1 ? "s" : "");
        for (std::size_t i = 0; i < s.origins.size(); ++i) line += (i ? "; " : " ") + s.origins[i];
        out.derivation.push_back(line);
    }
    return out;
}

}  // namespace kingen::ik
