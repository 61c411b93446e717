// Test support for symbolic results: the specs and their kernels, model symbols by name, and equality up to
// trigonometric identities.
#pragma once

#include "kingen/derive/kernels.hpp"
#include "kingen/ik/lower.hpp"
#include "kingen/model/build.hpp"
#include "kingen/opt/passes.hpp"

#include <ginac/ginac.h>

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

namespace kingen::test {

inline model::Model spec_model(const std::string& file) { return model::load(std::string(KINGEN_SPECS_DIR) + "/" + file); }

// Every spec in specs/, in name order.
inline std::vector<std::string> spec_files() {
    std::vector<std::string> out;
    for (const auto& entry : std::filesystem::directory_iterator(KINGEN_SPECS_DIR))
        if (entry.path().extension() == ".yaml") out.push_back(entry.path().string());
    std::sort(out.begin(), out.end());
    return out;
}

// Every kernel of the model, optimised: what `kingen generate` emits.
inline std::vector<ir::Kernel> optimised_kernels(const model::Model& m) {
    std::vector<ir::Kernel> out;
    for (ir::Kernel& k : derive::all_kernels(m)) out.push_back(opt::optimise(std::move(k)));
    return out;
}

// The closed-form IK kernels of every `ik:` output, optimised, as `kingen generate` writes them.
inline std::vector<ik::IkKernel> optimised_ik_kernels(const model::Model& m) {
    std::vector<ik::IkKernel> out;
    for (const model::IkOutput& output : m.iks) {
        out.push_back(ik::ik_kernel(m, output));
        out.back().kernel = opt::optimise(std::move(out.back().kernel));
    }
    return out;
}

// The symbol of the joint or parameter called `name`.
inline GiNaC::ex var(const model::Model& m, const std::string& name) {
    for (const model::Joint& j : m.joints)
        if (j.name == name) return j.symbol;
    for (const model::Parameter& p : m.parameters)
        if (p.name == name) return p.symbol;
    throw std::invalid_argument("no symbol " + name);
}

// Rewrites sin/cos of sums and multiples by the addition theorems, down to single symbols.
inline GiNaC::ex expand_angles(const GiNaC::ex& e) {
    if (GiNaC::is_a<GiNaC::function>(e) && e.nops() == 1) {
        const std::string f = GiNaC::ex_to<GiNaC::function>(e).get_name();
        const GiNaC::ex x = e.op(0).expand();
        if ((f == "cos" || f == "sin") && GiNaC::is_a<GiNaC::add>(x)) {
            const GiNaC::ex a = x.op(0), b = x - x.op(0);
            const GiNaC::ex ca = expand_angles(cos(a)), sa = expand_angles(sin(a));
            const GiNaC::ex cb = expand_angles(cos(b)), sb = expand_angles(sin(b));
            return f == "cos" ? ca * cb - sa * sb : sa * cb + ca * sb;
        }
        if ((f == "cos" || f == "sin") && GiNaC::is_a<GiNaC::mul>(x)) {
            const GiNaC::ex k = x.op(x.nops() - 1);
            if (GiNaC::is_a<GiNaC::numeric>(k) && k.info(GiNaC::info_flags::integer) && !k.is_equal(1)) {
                const GiNaC::ex unit = x / k;  // k·u = u + (k − 1)·u, or −(|k|·u)
                if (k.info(GiNaC::info_flags::negative))
                    return f == "cos" ? expand_angles(cos(-x)) : -expand_angles(sin(-x));
                return expand_angles(GiNaC::function(GiNaC::ex_to<GiNaC::function>(e).get_serial(), unit + (k - 1) * unit));
            }
        }
        return e;
    }
    return e.map(+[](const GiNaC::ex& x) { return expand_angles(x); });
}

// a == b using the addition theorems and sin² = 1 − cos², never by comparing strings.
inline bool trig_equal(const GiNaC::ex& a, const GiNaC::ex& b) {
    GiNaC::ex d = expand_angles(a - b).expand();
    const GiNaC::ex w = GiNaC::wild(0);
    for (int i = 0; i < 8 && !d.is_zero(); ++i)
        d = d.subs(GiNaC::pow(GiNaC::sin(w), 2) == 1 - GiNaC::pow(GiNaC::cos(w), 2), GiNaC::subs_options::algebraic).expand();
    return d.is_zero();
}

inline bool trig_equal(const GiNaC::matrix& a, const GiNaC::matrix& b) {
    if (a.rows() != b.rows() || a.cols() != b.cols()) return false;
    for (unsigned i = 0; i < a.rows(); ++i)
        for (unsigned j = 0; j < a.cols(); ++j)
            if (!trig_equal(a(i, j), b(i, j))) return false;
    return true;
}

}  // namespace kingen::test
