#include "kingen/emit/abbreviations.hpp"

#include "kingen/symbolic/stable_order.hpp"
#include "kingen/symbolic/trig_call.hpp"
#include "kingen/emit/print_contexts.hpp"

#include <cctype>
#include <set>

namespace kingen::emit {
namespace {

void collect(const GiNaC::ex& e, std::set<GiNaC::ex, symbolic::StableLess>& out) {
    if (symbolic::is_trig(e)) out.insert(e);
    for (std::size_t i = 0; i < e.nops(); ++i) collect(e.op(i), out);
}

std::string split_digits(const std::string& name, std::string& prefix) {
    std::size_t i = name.size();
    while (i > 0 && std::isdigit(static_cast<unsigned char>(name[i - 1]))) --i;
    prefix = name.substr(0, i);
    return name.substr(i);
}

// phi1 + phi2 -> "phi12"; alpha + beta -> "alpha_beta"; anything else -> "(its text)".
std::string compact(const GiNaC::ex& angle) {
    std::vector<std::string> names;
    for (const GiNaC::ex& term : symbolic::sorted_operands(angle)) {
        if (!GiNaC::is_a<GiNaC::symbol>(term)) return "(" + to_text(angle) + ")";
        names.push_back(GiNaC::ex_to<GiNaC::symbol>(term).get_name());
    }
    // One letter prefix with numeric suffixes reads as the lecture's indices.
    std::string first_prefix, suffixes;
    bool indexed = true;
    for (std::size_t i = 0; i < names.size(); ++i) {
        std::string prefix;
        const std::string digits = split_digits(names[i], prefix);
        if (i == 0) first_prefix = prefix;
        indexed = indexed && !digits.empty() && prefix == first_prefix;
        suffixes += digits;
    }
    if (indexed) return first_prefix + suffixes;
    std::string joined;
    for (const std::string& n : names) joined += (joined.empty() ? "" : "_") + n;
    return joined;
}

}  // namespace

Abbreviations abbreviate(const std::vector<GiNaC::ex>& expressions) {
    std::set<GiNaC::ex, symbolic::StableLess> functions;
    for (const GiNaC::ex& e : expressions) collect(e, functions);
    Abbreviations out;
    std::set<std::string> taken;
    for (const GiNaC::ex& f : functions) {
        const std::string letter(1, GiNaC::ex_to<GiNaC::function>(f).get_name()[0]);
        std::string name = letter + "_" + compact(f.op(0));
        // Distinct angles can compact alike (phi1 + phi2 and phi12): number the later ones.
        for (int n = 2; !taken.insert(name).second; ++n) name = letter + "_" + compact(f.op(0)) + "_" + std::to_string(n);
        out.symbols[f] = GiNaC::symbol(name, letter + "_{" + to_tex(f.op(0)) + "}");
        out.functions.push_back(f);
    }
    return out;
}

std::vector<std::string> legend(const Abbreviations& abbreviations, bool tex) {
    std::vector<std::string> lines;
    for (const GiNaC::ex& f : abbreviations.functions) {
        const GiNaC::ex& name = abbreviations.symbols.at(f);
        lines.push_back(tex ? to_tex(name) + " &= " + to_tex(f) : to_text(name) + " = " + to_text(f));
    }
    return lines;
}

}  // namespace kingen::emit
