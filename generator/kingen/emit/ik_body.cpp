// The shared parts of the IK kernels' bodies (see ik_body.hpp).
#include "kingen/emit/ik_body.hpp"

#include "kingen/emit/literal.hpp"
#include "kingen/emit/wrap_lines.hpp"

#include <fmt/format.h>

#include <map>
#include <utility>

namespace kingen::emit {

std::string ik_period_list(const ik::IkKernel& ik) {
    std::string out;
    for (double p : ik.period) out += (out.empty() ? "" : ", ") + double_literal(GiNaC::numeric(p));
    return out;
}

std::string ik_steps(const ir::Kernel& kernel, const Language& language, const IkSpelling& spelling) {
    std::string out;
    for (const ir::Step& step : kernel.steps) {
        const bool angle = GiNaC::is_the_function<GiNaC::atan2_SERIAL>(step.rhs);
        out += wrap_lines(language.declare(language.name(step.lhs),
                                           angle ? spelling.atan2 + "(" + language.print(step.rhs.op(0)) + ", " +
                                                       language.print(step.rhs.op(1)) + ")"
                                                 : language.print(step.rhs)));
    }
    return out;
}

FittedBranches fit_branches(const ik::IkKernel& ik, const Language& language, const IkSpelling& spelling) {
    const ir::Output& raw = ik.kernel.outputs[0];
    FittedBranches out{"", raw, std::vector<std::string>(raw.rows)};
    std::map<std::pair<int, std::string>, std::pair<GiNaC::ex, std::string>> fitted;  // (joint, value) -> (w#, fits)
    const double margin = 1e-6;  // for the rounding of the ranges' ends
    for (int b = 0; b < raw.rows; ++b)
        for (int j = 0; j < raw.cols; ++j) {
            const int e = b * raw.cols + j;
            const std::string value = language.print(raw.entries[e]);
            auto found = fitted.find({j, value});
            if (found == fitted.end()) {
                const ik::Interval r = ik.ranges[e], limits = ik.limits[j];
                const double half = ik.period[j] / 2;
                const bool inside = r.low >= limits.low + margin && r.high <= limits.high - margin &&
                                    (half == 0 || (r.low > -half + margin && r.high < half - margin));
                const auto within = [&](int n) {  // n rounds of principal: (2 n + 1)/2 periods
                    return r.low > -(2 * n + 1) * half + margin && r.high < (2 * n + 1) * half - margin;
                };
                int rounds = 1;
                while (rounds < 4 && !within(rounds)) ++rounds;
                const bool near = half > 0 && within(rounds) && limits.low <= -half && limits.high >= half;
                const std::string w = fmt::format("w{}", fitted.size()), f = fmt::format("f{}", fitted.size());
                std::pair<GiNaC::ex, std::string> fit{raw.entries[e], ""};
                if (!inside && near) {
                    out.code += fmt::format("    const {} {} = {}({}, period[{}], {});\n", spelling.scalar, w,
                                            spelling.principal, value, j, rounds);
                    fit.first = GiNaC::symbol(w);
                } else if (!inside) {
                    out.code += fmt::format("    {} {} = {};\n    const bool {} = {}({}{}, period[{}], {}[{}], {}[{}]);\n",
                                            spelling.scalar, w, value, f, spelling.fit_into,
                                            spelling.fit_by_pointer ? "&" : "", w, j, spelling.lower, j,
                                            spelling.upper, j);
                    fit = {GiNaC::symbol(w), " && " + f};
                }
                found = fitted.emplace(std::make_pair(j, value), fit).first;
            }
            out.branches.entries[e] = found->second.first;
            out.fits[b] += found->second.second;
        }
    if (!out.code.empty())
        out.code = "    // Each joint's values into (-period/2, period/2] and its limits, as their ranges need.\n" + out.code;
    return out;
}

std::string ik_branch_flags(const ik::IkKernel& ik, const FittedBranches& fitted, const Language& language,
                            const IkSpelling& spelling) {
    const ir::Kernel& k = ik.kernel;
    // outputs[1]: 0, 1, or 2 where the branch may repeat an earlier one (ik::lower); outputs[2]: singular.
    const auto bools = [&](const std::string& name, int o, const std::string& test,
                           const std::vector<std::string>& also) {
        std::string list;
        for (std::size_t b = 0; b < k.outputs[o].entries.size(); ++b)
            list += (b ? ", " : "") + language.print(k.outputs[o].entries[b]) + test + (also.empty() ? "" : also[b]);
        return wrap_lines("    " + fmt::format(spelling.bool_array, fmt::arg("name", name),
                                                fmt::arg("count", ik.branches), fmt::arg("list", list)) + "\n");
    };
    return bools("valid", 1, " > 0", fitted.fits) + bools("may_repeat", 1, " > 1", {}) +
           bools("singular", 2, " > 0", {});
}

}  // namespace kingen::emit
