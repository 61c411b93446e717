#include "kingen/model/affine.hpp"

namespace kingen::model {

AffineForm affine_form(const GiNaC::ex& amount, const std::vector<Joint>& joints) {
    AffineForm form;
    const GiNaC::ex e = amount.expand();
    GiNaC::exmap at_zero;
    for (const Joint& j : joints) at_zero[j.symbol] = 0;
    for (std::size_t i = 0; i < joints.size(); ++i) {
        if (!e.has(joints[i].symbol)) continue;
        // Affine in every joint exactly when the derivative is free of all joints.
        const GiNaC::ex k = e.diff(joints[i].symbol).expand();
        for (const Joint& j : joints)
            if (k.has(j.symbol)) {
                form.nonaffine_joint = static_cast<int>(i);
                return form;
            }
        if (!k.is_zero()) form.terms.emplace_back(static_cast<int>(i), k);
    }
    form.constant = e.subs(at_zero);
    return form;
}

}  // namespace kingen::model
