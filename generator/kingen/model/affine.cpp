#include "kingen/model/affine.hpp"

#include "kingen/symbolic/constant.hpp"
#include "kingen/symbolic/temporary.hpp"

#include <algorithm>

namespace kingen::model {

JointSymbols::JointSymbols(const std::vector<Joint>& joints) : JointSymbols(std::vector<GiNaC::symbol>()) {
    for (const Joint& j : joints) {
        index_.emplace(symbolic::serial(j.symbol), static_cast<int>(symbols_.size()));
        symbols_.push_back(j.symbol);
    }
}

JointSymbols::JointSymbols(std::vector<GiNaC::symbol> joints) : symbols_(std::move(joints)) {
    for (std::size_t i = 0; i < symbols_.size(); ++i) index_.emplace(symbolic::serial(symbols_[i]), static_cast<int>(i));
}

std::vector<int> JointSymbols::in(const GiNaC::ex& e) const {
    symbolic::SymbolSet symbols;
    symbolic::collect_symbols(e, symbols);
    std::vector<int> out;
    for (const GiNaC::ex& s : symbols)
        if (const auto it = index_.find(symbolic::serial(GiNaC::ex_to<GiNaC::symbol>(s))); it != index_.end()) out.push_back(it->second);
    std::sort(out.begin(), out.end());
    return out;
}

AffineForm affine_form(const GiNaC::ex& amount, const JointSymbols& joints) {
    AffineForm form;
    const GiNaC::ex e = amount.expand();
    GiNaC::exmap at_zero;
    for (const int i : joints.in(e)) {
        at_zero[joints.symbol(i)] = 0;
        // Affine in every joint exactly when the derivative is free of all joints.
        const GiNaC::ex k = e.diff(joints.symbol(i)).expand();
        if (!joints.in(k).empty()) {
            form.nonaffine_joint = i;
            return form;
        }
        if (!k.is_zero()) form.terms.emplace_back(i, k);
    }
    form.constant = e.subs(at_zero);
    return form;
}

AffineForm affine_form(const GiNaC::ex& amount, const std::vector<Joint>& joints) {
    return affine_form(amount, JointSymbols(joints));
}

}  // namespace kingen::model
