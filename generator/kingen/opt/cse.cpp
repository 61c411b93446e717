#include "kingen/opt/cse.hpp"

#include "kingen/opt/fresh_names.hpp"
#include "kingen/symbolic/is_a.hpp"

#include "kingen/symbolic/stable_order.hpp"
#include "kingen/symbolic/trig_call.hpp"

#include <map>
#include <string>

namespace kingen::opt {
namespace {

using Lookup = std::map<GiNaC::ex, std::size_t, symbolic::KeyLess>;  // lookup only, never iterated

bool half_integer_power(const GiNaC::ex& e) {
    return symbolic::is_a<GiNaC::power>(e) && symbolic::is_a<GiNaC::numeric>(e.op(1)) &&
           GiNaC::ex_to<GiNaC::numeric>(e.op(1)).denom() == 2 && !ir::is_operand(e.op(0));
}

// Operands in an order that depends on structure and names only: GiNaC's own order of the operands of a sum
// or product follows hashes, which change from run to run.
std::vector<GiNaC::ex> operands(const GiNaC::ex& e) {
    if (symbolic::is_a<GiNaC::add>(e) || symbolic::is_a<GiNaC::mul>(e)) return symbolic::sorted_operands(e);
    std::vector<GiNaC::ex> out;
    for (std::size_t i = 0; i < e.nops(); ++i) out.push_back(e.op(i));
    return out;
}

// A sum and its negation are one candidate: the key is whichever of the two comes first in stable order (GiNaC
// writes -(a - b)·x as (b - a)·x or not, by hashes), and `sign` says which one e is.
struct Canonical {
    GiNaC::ex key;
    int sign;
};

Canonical canonical(const GiNaC::ex& e) {
    if (!symbolic::is_a<GiNaC::add>(e)) return {e, 1};
    const GiNaC::ex negated = (-e).expand();
    return symbolic::stable_compare(negated, e) < 0 ? Canonical{negated, -1} : Canonical{e, 1};
}

struct Candidate {
    GiNaC::ex value;
    std::size_t first_step;
    int count;
    bool is_root;  // the whole right-hand side of first_step
    int sign;      // the expression first met is sign · value
};

// Substitutes chosen subexpressions by their temporaries, outermost first.
struct Replace : GiNaC::map_function {
    const Lookup& chosen;
    const std::vector<GiNaC::ex>& symbols;
    Replace(const Lookup& c, const std::vector<GiNaC::ex>& s) : chosen(c), symbols(s) {}
    GiNaC::ex operator()(const GiNaC::ex& e) override {
        if (ir::is_operand(e)) return e;
        if (GiNaC::is_a<GiNaC::relational>(e)) return e.map(*this);
        const Canonical c = canonical(e);
        if (const auto it = chosen.find(c.key); it != chosen.end()) return c.sign * symbols[it->second];
        return e.map(*this);
    }
};

// Inserts `added` (step index before which it goes, step) keeping program order; ties keep the order given.
std::vector<ir::Step> merge(const std::vector<ir::Step>& steps,
                                const std::vector<std::pair<std::size_t, ir::Step>>& added) {
    std::vector<std::vector<ir::Step>> before(steps.size() + 1);
    for (const auto& [at, step] : added) before[at].push_back(step);
    std::vector<ir::Step> out;
    for (std::size_t i = 0; i <= steps.size(); ++i) {
        out.insert(out.end(), before[i].begin(), before[i].end());
        if (i < steps.size()) out.push_back(steps[i]);
    }
    return out;
}

// One sqrt per radicand used in several half-integer powers.
ir::Kernel share_radicals(ir::Kernel k, FreshNames& names) {
    std::vector<Candidate> radicands;
    Lookup index;
    for (std::size_t s = 0; s < k.steps.size(); ++s) {
        std::vector<GiNaC::ex> stack{k.steps[s].rhs};
        while (!stack.empty()) {  // each subtree once per step is enough to find radicands used twice
            const GiNaC::ex e = stack.back();
            stack.pop_back();
            if (half_integer_power(e)) {
                const auto [it, fresh] = index.emplace(e.op(0), radicands.size());
                if (fresh) radicands.push_back({e.op(0), s, 1, false, 1});
                else ++radicands[it->second].count;
            }
            const std::vector<GiNaC::ex> ops = operands(e);
            stack.insert(stack.end(), ops.rbegin(), ops.rend());
        }
    }
    std::vector<std::pair<std::size_t, ir::Step>> added;
    std::map<std::size_t, GiNaC::ex> roots;  // radicand index -> r
    for (std::size_t i = 0; i < radicands.size(); ++i) {
        if (radicands[i].count < 2) continue;
        const GiNaC::symbol r = names.next();
        added.push_back({radicands[i].first_step, {r, GiNaC::sqrt(radicands[i].value)}});
        roots.emplace(i, r);
    }
    if (added.empty()) return k;
    struct Rewrite : GiNaC::map_function {
        const Lookup& index;
        const std::map<std::size_t, GiNaC::ex>& roots;
        Rewrite(const Lookup& i, const std::map<std::size_t, GiNaC::ex>& r) : index(i), roots(r) {}
        GiNaC::ex operator()(const GiNaC::ex& e) override {
            if (half_integer_power(e))
                if (const auto it = index.find(e.op(0)); it != index.end())
                    if (const auto root = roots.find(it->second); root != roots.end())
                        return GiNaC::pow(root->second, 2 * e.op(1));
            return e.map(*this);
        }
    } rewrite(index, roots);
    for (ir::Step& s : k.steps) s.rhs = rewrite(s.rhs);
    k.steps = merge(k.steps, added);
    return k;
}

// One round: finds subexpressions occurring twice and gives each a temporary. False when there is none.
bool hoist_round(ir::Kernel& k, FreshNames& names) {
    std::vector<Candidate> candidates;
    Lookup index;
    // Post-order, so that a candidate's operands come before it; a repeated occurrence is not entered again,
    // so operands count once per distinct enclosing expression.
    struct Visit {
        std::vector<Candidate>& candidates;
        Lookup& index;
        void operator()(const GiNaC::ex& e, std::size_t step, bool root) {
            if (ir::is_operand(e)) return;
            const bool relational = GiNaC::is_a<GiNaC::relational>(e);
            const Canonical c = canonical(e);
            if (!relational)
                if (const auto it = index.find(c.key); it != index.end()) {
                    ++candidates[it->second].count;
                    return;
                }
            for (const GiNaC::ex& operand : operands(e)) (*this)(operand, step, false);
            if (relational) return;
            index.emplace(c.key, candidates.size());
            candidates.push_back({c.key, step, 1, root, c.sign});
        }
    } visit{candidates, index};
    for (std::size_t s = 0; s < k.steps.size(); ++s)
        if (!symbolic::is_trig(k.steps[s].rhs)) visit(k.steps[s].rhs, s, true);

    Lookup chosen;
    std::vector<GiNaC::ex> symbols;
    std::vector<std::pair<std::size_t, ir::Step>> added;
    std::vector<std::size_t> definitions;  // per chosen: index into `added`, or npos for an existing step
    for (const Candidate& c : candidates) {
        if (c.count < 2) continue;
        chosen.emplace(c.value, symbols.size());
        if (c.is_root) {
            symbols.push_back(c.sign * k.steps[c.first_step].lhs);  // a value equal to the key
            definitions.push_back(std::string::npos);
        } else {
            // u is the value as first met (sign · key), whose operands were all met by then: the key itself may be
            // the negated sum, with negated operands met only later.
            const GiNaC::symbol u = names.next();
            symbols.push_back(c.sign * u);
            definitions.push_back(added.size());
            added.push_back({c.first_step, {u, (c.sign * c.value).expand()}});
        }
    }
    if (chosen.empty()) return false;
    Replace replace(chosen, symbols);
    for (ir::Step& s : k.steps) {
        if (symbolic::is_trig(s.rhs)) continue;
        const auto own = chosen.find(canonical(s.rhs).key);
        if (own != chosen.end() && symbols[own->second].has(s.lhs)) s.rhs = s.rhs.map(replace);
        else s.rhs = replace(s.rhs);
    }
    for (auto& [at, step] : added) step.rhs = step.rhs.map(replace);  // its operands, not itself
    if (!k.flag.is_zero()) k.flag = replace(k.flag);
    k.steps = merge(k.steps, added);
    return true;
}

// A step that became a (negated) temporary, its value hoisted earlier, is replaced by it.
void propagate_copies(ir::Kernel& k) {
    GiNaC::exmap copies;
    std::vector<ir::Step> kept;
    for (ir::Step& s : k.steps) {
        if (!copies.empty()) s.rhs = s.rhs.subs(copies);
        if (ir::is_operand(s.rhs)) copies[s.lhs] = s.rhs;
        else kept.push_back(s);
    }
    if (copies.empty()) return;
    k.steps = kept;
    for (ir::Output& o : k.outputs)
        for (GiNaC::ex& e : o.entries) e = e.subs(copies);
    if (!k.flag.is_zero()) k.flag = k.flag.subs(copies);
}

}  // namespace

ir::Kernel eliminate_common_subexpressions(ir::Kernel k) {
    FreshNames names(k);
    k = share_radicals(std::move(k), names);
    for (int round = 0; round < 16 && hoist_round(k, names); ++round) propagate_copies(k);
    return k;
}

}  // namespace kingen::opt
