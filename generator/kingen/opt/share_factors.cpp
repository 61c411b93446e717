#include "kingen/opt/share_factors.hpp"

#include "kingen/symbolic/constant.hpp"
#include "kingen/opt/fresh_names.hpp"
#include "kingen/symbolic/is_a.hpp"
#include "kingen/symbolic/stable_order.hpp"

#include <map>
#include <optional>
#include <vector>

namespace kingen::opt {
namespace {

using Index = std::map<GiNaC::ex, std::size_t, symbolic::KeyLess>;  // lookup only, never iterated

// a = k·b with a number k and a temporary b: (k, b).
std::optional<std::pair<GiNaC::ex, GiNaC::ex>> scaled(const GiNaC::ex& e) {
    if (!symbolic::is_a<GiNaC::mul>(e) || e.nops() != 2) return std::nullopt;
    for (int i = 0; i < 2; ++i)
        if (symbolic::is_a<GiNaC::numeric>(e.op(i)) && GiNaC::is_a<GiNaC::symbol>(e.op(1 - i))) return std::make_pair(e.op(i), e.op(1 - i));
    return std::nullopt;
}

bool product_of_two_symbols(const GiNaC::ex& e) {
    return symbolic::is_a<GiNaC::mul>(e) && e.nops() == 2 && GiNaC::is_a<GiNaC::symbol>(e.op(0)) &&
           GiNaC::is_a<GiNaC::symbol>(e.op(1)) && !e.op(0).is_equal(e.op(1));
}

}  // namespace

ir::Kernel share_factors(ir::Kernel kernel) {
    std::vector<ir::Step>& steps = kernel.steps;
    // How often each symbol is used, and where each temporary is defined.
    std::map<GiNaC::ex, int, symbolic::KeyLess> uses;  // lookup only
    const auto count = [&](const GiNaC::ex& e) {
        symbolic::SymbolSet seen;
        symbolic::collect_symbols(e, seen);
        for (const GiNaC::ex& s : seen) ++uses[s];
    };
    Index defined;
    for (std::size_t i = 0; i < steps.size(); ++i) {
        count(steps[i].rhs);
        defined[steps[i].lhs] = i;
    }
    for (const ir::Output& o : kernel.outputs)
        for (const GiNaC::ex& e : o.entries) count(e);

    // Candidates a = k·(x·y), grouped by (k, x) in the order of the steps: (step of a, the other factor y).
    std::vector<std::pair<GiNaC::ex, GiNaC::ex>> keys;  // (k, x), in order of first appearance
    Index group_of;                                      // {k, x} -> its index in keys
    std::vector<std::vector<std::pair<std::size_t, GiNaC::ex>>> groups;
    std::vector<bool> taken(steps.size(), false);
    for (std::size_t i = 0; i < steps.size(); ++i) {
        const auto ks = scaled(steps[i].rhs);
        if (!ks) continue;
        const auto b = defined.find(ks->second);
        if (b == defined.end() || uses[ks->second] != 1 || !product_of_two_symbols(steps[b->second].rhs)) continue;
        for (int f = 0; f < 2; ++f) {
            const GiNaC::ex x = steps[b->second].rhs.op(f), y = steps[b->second].rhs.op(1 - f);
            const auto [key, fresh] = group_of.emplace(GiNaC::lst{ks->first, x}, keys.size());
            if (fresh) {
                keys.emplace_back(ks->first, x);
                groups.emplace_back();
            }
            groups[key->second].emplace_back(i, y);
        }
    }
    FreshNames names(kernel);
    std::map<std::size_t, ir::Step> inserted;  // before step index: u = k·x
    for (std::size_t g = 0; g < groups.size(); ++g) {
        std::vector<std::pair<std::size_t, GiNaC::ex>> members;
        for (const auto& m : groups[g])
            if (!taken[m.first]) members.push_back(m);
        if (members.size() < 2) continue;
        const GiNaC::symbol u = names.next();
        inserted.emplace(members.front().first, ir::Step{u, keys[g].first * keys[g].second});
        for (const auto& [i, y] : members) {
            steps[i].rhs = u * y;
            taken[i] = true;
        }
    }
    std::vector<ir::Step> out;
    for (std::size_t i = 0; i < steps.size(); ++i) {
        if (const auto at = inserted.find(i); at != inserted.end()) out.push_back(at->second);
        out.push_back(steps[i]);
    }
    kernel.steps = std::move(out);
    return kernel;
}

}  // namespace kingen::opt
