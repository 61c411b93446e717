// The IK derivation's search (see derivation.hpp): in each round, of every equation in one unsolved joint, the
// one that needs the fewest of H's entries and solutions, best conditioned, with the smallest coefficients.
#include "kingen/ik/derivation.hpp"

#include "kingen/diagnostics.hpp"
#include "kingen/ik/modular.hpp"
#include "kingen/ik/samples.hpp"
#include "kingen/ik/structure.hpp"
#include "kingen/symbolic/constant.hpp"
#include "kingen/symbolic/is_a.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <map>
#include <optional>
#include <tuple>

namespace kingen::ik {
namespace {

using GiNaC::ex;

// a c + b s = d (or a x = d): one equation's coefficients.
struct Linear {
    ex a, b, d;
    const Equation* equation = nullptr;
    int size = 0;
    Polynomial pa, pb;  // a and b, to evaluate
};

// s² = y (sine) or c² = y.
struct Squared {
    ex y;
    bool sine = true;
    const Equation* equation = nullptr;
    int size = 0;
};

struct Candidate {
    Step step;
    bool reads_rotation = false;
    // A length divided by one coefficient that vanishes at some poses: the joint waits until nothing else is left,
    // since the joints solved meanwhile may give it a group of rows or a constant coefficient.
    bool deferred = false;
    int rank = 0;  // among equal solutions: better conditioned first
    // Of groups whose determinant vanishes at some poses, the joint nearer the base first: there the joint is set
    // to 0 by convention, and the joints solved after it take up the pose (the tower crane's phi1, whose axis is the
    // tower's, rather than phi3, which would leave the rope's length free too where the rope is horizontal).
    int order = 0;
    int size = 0;

    // With `read`, H's rotation entries are read already, and another equation that reads them costs nothing more.
    auto key(bool read) const {
        return std::make_tuple(reads_rotation && !read, deferred, step.solutions(), rank, order, size);
    }
};

class Search {
public:
    Search(Chain chain, const GiNaC::exmap& parameters)
        : chain_(std::move(chain)), variables_(chain_variables(chain_)), equations_(chain_equations(chain_, variables_)),
          circles_(circle_variables(chain_.circle_pairs(), variables_)), samples_(chain_, parameters, variables_) {
        solved_.assign(chain_.size(), false);
    }

    Derivation run(const model::Model& model, const Location& where) {
        Derivation out;
        for (int round = 0; round < chain_.size(); ++round) {
            std::optional<Candidate> best;
            for (int u = 0; u < chain_.size(); ++u) {
                if (solved_[u]) continue;
                std::optional<Candidate> c = candidate(u);
                if (c && (!best || c->key(read_rotation_) < best->key(read_rotation_))) best = std::move(c);
            }
            if (!best) fail(model, where);
            solved_[best->step.unknown] = true;
            read_rotation_ = read_rotation_ || best->reads_rotation;
            out.reads_rotation = read_rotation_;
            out.steps.push_back(std::move(best->step));
        }
        out.chain = std::move(chain_);
        return out;
    }

private:
    [[noreturn]] void fail(const model::Model& model, const Location& where) const {
        std::string solved, left;
        for (int u = 0; u < chain_.size(); ++u)
            (solved_[u] ? solved : left) += fmt::format("{}{}", (solved_[u] ? solved : left).empty() ? "" : ", ",
                                                        model.joints[chain_.unknowns[u].joint].name);
        throw Error(where, Diagnostic::ik_unsolvable, model.frames[chain_.frame].name, describe_structure(model, chain_),
                    solved.empty() ? "none" : solved, left);
    }

    bool only(const Equation& e, int u) const {
        return std::all_of(e.joints.begin(), e.joints.end(), [&](int k) { return k == u || solved_[k]; }) &&
               std::find(e.joints.begin(), e.joints.end(), u) != e.joints.end();
    }

    CircleVariables circles_but(int u) {
        const int c = variables_.symbol(chain_.unknowns[u].c);
        CircleVariables out;
        for (const auto& pair : circles_)
            if (pair.first != c) out.push_back(pair);
        return out;
    }

    // What equation e says about unknown u alone: the same in every round, so read once.
    struct Parsed {
        std::optional<Linear> linear, quadratic;
        std::vector<Squared> squared;
    };

    const Parsed& parsed(std::size_t index, int u) {
        const auto key = std::make_pair(index, u);
        if (const auto known = parsed_.find(key); known != parsed_.end()) return known->second;
        Parsed& out = parsed_[key];
        const Equation& e = equations_[index];
        const Unknown& x = chain_.unknowns[u];
        // The joint's variables: x, or c and s.
        const int d = x.prismatic ? variables_.symbol(x.d) : -1, c = x.prismatic ? -1 : variables_.symbol(x.c),
                  s = x.prismatic ? -1 : variables_.symbol(x.s);
        // The joint is on one side, U; the other, K, is known: U(x) = K.
        const bool on_left = x.prismatic ? e.left.has(d) : (e.left.has(c) || e.left.has(s));
        const Polynomial& U = on_left ? e.left : e.right;
        const auto K = [&] { return on_left ? e.right_value() : e.left_value(); };
        const auto linear = [&](Polynomial pa, Polynomial pb, const Polynomial& rest) {
            Linear l{pa.to_ex(), pb.to_ex(), K() - rest.to_ex(), &e, 0, std::move(pa), std::move(pb)};
            l.size = expression_size(l.a) + expression_size(l.b) + expression_size(l.d);
            return l;
        };
        if (x.prismatic) {
            const Polynomial R = reduce(U, circles_);
            int degree = R.degree(d);
            while (degree > 0 && samples_.vanishes(R.coeff(d, degree))) --degree;
            if (degree < 1 || degree > 2) return out;
            (degree == 2 ? out.quadratic : out.linear) =
                linear(R.coeff(d, degree), degree == 2 ? R.coeff(d, 1) : Polynomial(), R.coeff(d, 0));
            return out;
        }
        // Reduced in every circle; for a sum of squares, unreduced in the joint's own too, where that one gives
        // s² or c² = y: then the full reduction has c² and neither c nor s.
        const Polynomial R = e.squares ? reduce(U, circles_) : U;
        if (e.squares && R.degree(c) == 2 && !R.has(s) && R.coeff(c, 1).is_zero()) {
            const Polynomial unreduced = reduce(U, circles_but(u));
            for (const bool sine : {true, false}) {
                const int v = sine ? s : c, w = sine ? c : s;
                if (unreduced.degree(v) == 2 && !unreduced.has(w) && unreduced.coeff(v, 1).is_zero()) {
                    const ex y = (K() - unreduced.coeff(v, 0).to_ex()) / unreduced.coeff(v, 2).to_ex();
                    out.squared.push_back({y, sine, &e, expression_size(y)});
                }
            }
        }
        if (R.degree(c) > 1 || R.degree(s) > 1 || R.coeff(c, 1).has(s)) return out;
        // A coefficient that vanishes on every reachable pose is 0: an equation whose two vanish is a relation
        // between H's entries, not one for the joint.
        Polynomial a = R.coeff(c, 1), b = R.coeff(s, 1);
        if (samples_.vanishes(a)) a = Polynomial();
        if (samples_.vanishes(b)) b = Polynomial();
        if (a.is_zero() && b.is_zero()) return out;
        out.linear = linear(std::move(a), std::move(b), R.coeff(c, 0).coeff(s, 0));
        return out;
    }

    // Whether the normal equations of `members` have a determinant that vanishes on no open set of poses, and
    // whether it takes the same value at both samples (a constant, for ranking); cached, since the same group
    // recurs in later rounds. Decided at the samples: expanding the determinant symbolically costs seconds. The
    // determinant is A C − B² for an angle's rows (a c + b s = d), A = Σ a² for a length's (a x = d, b = 0).
    std::pair<bool, bool> regular(const std::string& group, const std::vector<const Linear*>& members, bool length) {
        std::string key = (length ? "x|" : "cs|") + group;
        for (const Linear* l : members) key += "|" + l->equation->origin;
        if (const auto known = regular_.find(key); known != regular_.end()) return known->second;
        // Modulo a prime first: a determinant whose image is not 0 is not 0, and unequal images are unequal.
        std::vector<std::optional<std::uint64_t>> images;
        for (std::size_t point = 0; point < samples_.size(); ++point)
            images.push_back(determinant_image(point, members, length));
        const bool decided = std::all_of(images.begin(), images.end(), [](const auto& r) { return r && *r != 0; }) &&
                             *images.front() != *images.back();
        if (decided) return regular_[key] = {true, false};
        std::vector<ex> det;
        for (std::size_t point = 0; point < samples_.size(); ++point) {
            ex A = 0, B = 0, C = 0;
            for (const Linear* l : members) {
                const ex a = samples_.value(point, l->pa), b = samples_.value(point, l->pb);
                A += a * a;
                B += a * b;
                C += b * b;
            }
            det.push_back((length ? A : A * C - B * B).expand().normal());
        }
        const bool ok = std::none_of(det.begin(), det.end(), [](const ex& v) { return v.is_zero(); });
        return regular_[key] = {ok, ok && det.front().is_equal(det.back())};
    }

    std::optional<std::uint64_t> determinant_image(std::size_t point, const std::vector<const Linear*>& members,
                                                   bool length) const {
        using namespace modular;
        std::uint64_t A = 0, B = 0, C = 0;
        for (const Linear* l : members) {
            const std::optional<std::uint64_t> a = samples_.residue(point, l->pa), b = samples_.residue(point, l->pb);
            if (!a || !b) return std::nullopt;
            A = add(A, mul(*a, *a));
            B = add(B, mul(*a, *b));
            C = add(C, mul(*b, *b));
        }
        return length ? A : sub(mul(A, C), mul(B, B));
    }

    // Whether p takes one value at every sample: a constant coefficient, which vanishes nowhere.
    bool constant(const Polynomial& p) const {
        for (std::size_t point = 1; point < samples_.size(); ++point)
            if (!(samples_.value(point, p) - samples_.value(0, p)).expand().normal().is_zero()) return false;
        return true;
    }

    std::optional<Candidate> candidate(int u) {
        const Unknown& x = chain_.unknowns[u];
        std::vector<Linear> linear, quadratic;
        std::vector<Squared> squared;
        for (std::size_t i = 0; i < equations_.size(); ++i) {
            if (!only(equations_[i], u)) continue;
            const Parsed& p = parsed(i, u);
            if (p.linear) linear.push_back(*p.linear);
            if (p.quadratic) quadratic.push_back(*p.quadratic);
            squared.insert(squared.end(), p.squared.begin(), p.squared.end());
        }
        const auto by_need = [](const Linear& p, const Linear& q) {
            return std::make_tuple(p.equation->reads_rotation, p.size) < std::make_tuple(q.equation->reads_rotation, q.size);
        };
        std::stable_sort(linear.begin(), linear.end(), by_need);
        std::stable_sort(quadratic.begin(), quadratic.end(), by_need);
        std::optional<Candidate> best;
        const auto consider = [&](Candidate c) {
            if (!best || c.key(read_rotation_) < best->key(read_rotation_)) best = std::move(c);
        };
        const auto step = [&](Pattern p, const std::vector<const Linear*>& used, int rank) {
            Candidate c;
            c.step.unknown = u;
            c.step.pattern = p;
            c.step.dimension = used.front()->equation->dimension;
            for (const Linear* l : used) {
                c.step.equations.push_back({l->a, l->b, l->d});
                c.step.origins.push_back(l->equation->origin);
                c.reads_rotation = c.reads_rotation || l->equation->reads_rotation;
                c.size += l->size;
            }
            c.rank = rank;
            return c;
        };
        // A group's linear equations together, where their normal equations' determinant does not vanish.
        std::map<std::string, std::vector<const Linear*>> groups;
        for (const Linear& l : linear)
            for (const std::string& g : l.equation->groups) groups[g].push_back(&l);
        for (const auto& [name, members] : groups) {
            if (members.size() < 2) continue;
            const auto [ok, constant] = regular(name, members, x.prismatic);
            if (!ok) continue;
            Candidate c = step(x.prismatic ? Pattern::linear_group : Pattern::cos_sin_pair, members, constant ? 0 : 1);
            c.order = constant ? 0 : u;
            consider(std::move(c));
        }
        if (x.prismatic) {
            for (const Linear& l : linear) {
                Candidate c = step(Pattern::linear, {&l}, 0);
                c.deferred = !constant(l.pa);
                consider(std::move(c));
            }
            if (!quadratic.empty()) consider(step(Pattern::quadratic, {&quadratic.front()}, 1));
            return best;
        }
        for (const Linear& l : linear) {
            for (const Squared& sq : squared) {
                // cos θ from one equation and sin² θ from a sum of squares (or the other way round).
                if (!(sq.sine ? l.b.is_zero() : l.a.is_zero())) continue;
                Candidate c = step(sq.sine ? Pattern::cos_and_sin_squared : Pattern::sin_and_cos_squared, {&l}, 0);
                c.step.y = sq.y;
                c.step.origins.push_back(sq.equation->origin);
                c.reads_rotation = c.reads_rotation || sq.equation->reads_rotation;
                c.size += sq.size;
                consider(std::move(c));
            }
            consider(step(Pattern::cos_sin, {&l}, 1));
        }
        return best;
    }

    Chain chain_;
    Variables variables_;
    std::vector<Equation> equations_;
    CircleVariables circles_;
    Samples samples_;
    std::map<std::pair<std::size_t, int>, Parsed> parsed_;
    std::map<std::string, std::pair<bool, bool>> regular_;
    std::vector<bool> solved_;
    bool read_rotation_ = false;
};

}  // namespace

// The nodes of e as op() walks it, counted without building the operands op() makes of a sum's and a product's
// stored pairs: (rest, c) is rest in a sum, rest · c (a product with one factor more, or of two), in a product
// rest^c (a power); the constant term or number is one more operand.
int expression_size(const GiNaC::ex& e) {
    const bool sum = symbolic::is_a<GiNaC::add>(e);
    if (!sum && !symbolic::is_a<GiNaC::mul>(e)) {
        int n = 1;
        for (std::size_t i = 0; i < e.nops(); ++i) n += expression_size(e.op(i));
        return n;
    }
    int n = 1 + static_cast<int>(e.nops() - symbolic::detail::pairs(GiNaC::ex_to<GiNaC::expairseq>(e)).size());
    for (const GiNaC::expair& p : symbolic::detail::pairs(GiNaC::ex_to<GiNaC::expairseq>(e))) {
        n += expression_size(p.rest);
        if (p.coeff.is_equal(1)) continue;
        n += sum ? (symbolic::is_a<GiNaC::mul>(p.rest) ? 1 : 2) : 2;
    }
    return n;
}

const char* describe(Pattern p) {
    switch (p) {
        case Pattern::cos_sin_pair: return "a1 cos(t) + b1 sin(t) = d1, a2 cos(t) + b2 sin(t) = d2";
        case Pattern::cos_sin: return "a cos(t) + b sin(t) = d";
        case Pattern::cos_and_sin_squared: return "a cos(t) = d, sin(t)^2 = y";
        case Pattern::sin_and_cos_squared: return "b sin(t) = d, cos(t)^2 = y";
        case Pattern::linear: return "a x = d";
        case Pattern::linear_group: return "a1 x = d1, a2 x = d2";
        case Pattern::quadratic: return "a x^2 + b x = d";
    }
    return "?";
}

int Step::solutions() const {
    return pattern == Pattern::cos_sin_pair || pattern == Pattern::linear || pattern == Pattern::linear_group ? 1 : 2;
}

int Derivation::branches() const {
    int n = 1;
    for (const Step& s : steps) n *= s.solutions();
    return n;
}

Derivation derive_ik(const model::Model& model, int frame, const std::vector<int>& free, const Location& where) {
    return Search(cut_chain(model, frame, free), model.parameter_values()).run(model, where);
}

}  // namespace kingen::ik
