// The C++ of closed-form IK kernels (see cpp_ik.hpp).
#include "kingen/emit/cpp_ik.hpp"

#include "kingen/emit/banner.hpp"
#include "kingen/emit/cpp_function.hpp"
#include "kingen/emit/cpp_types.hpp"
#include "kingen/emit/ik_body.hpp"
#include "kingen/emit/ik_comment.hpp"
#include "kingen/emit/operand_names.hpp"
#include "kingen/emit/table_names.hpp"
#include "kingen/emit/wrap_lines.hpp"
#include "kingen/opt/op_count.hpp"

#include <fmt/format.h>

namespace kingen::emit {

std::string cpp_ik_support() {
    return R"(
// How a solution of an ik_<frame> kernel came about.
struct IkFlags {
    bool singular = false;  // the pose left an angle free (a wrist or shoulder singularity): set by convention to 0
};

namespace detail {

// x from within (2 rounds + 1)/2 periods of 0 into (-period/2, period/2]: per round a shift by one period or none,
// by arithmetic rather than a branch on the angle's sign, which the processor would mispredict (one factor of
// -1, 0 or 1: GCC turns a product with one 0-or-1 flag back into a branch).
template <class S>
S principal(S x, double period, int rounds) noexcept {
    for (int i = 0; i < rounds; ++i) x -= S(period) * S(int(x > S(period / 2)) - int(!(x > S(-period / 2))));
    return x;
}

// Shifts x by whole periods into (-period/2, period/2], then, where that is outside [lower, upper], by the
// fewest periods into it: false where no shift fits.
template <class S>
bool wrap_into(S& x, double period, double lower, double upper) noexcept {
    using std::ceil;
    const S half(period / 2);
    if (!(x > -half && x <= half)) x -= S(period) * ceil((x - half) / S(period));
    if (x < S(lower)) x += S(period) * ceil((S(lower) - x) / S(period));
    else if (x > S(upper)) x -= S(period) * ceil((x - S(upper)) / S(period));
    return !(x < S(lower) || x > S(upper));
}

// atan2(y, x) from the first octant's angle (in [0, pi/4]) and the octant by arithmetic: the library's atan2
// branches on the signs and on which of |y|, |x| is larger, and the processor mispredicts those branches on a
// kernel's arguments. Within an ulp or two of atan2(y, x).
template <class S>
S atan2_by_octant(const S& y, const S& x) noexcept {
    using std::abs;
    using std::atan2;
    const S ay = abs(y), ax = abs(x);
    const bool steep = ay > ax;
    S a = atan2(steep ? ax : ay, steep ? ay : ax);
    a += S(int(steep)) * (S(EIGEN_PI / 2) - 2 * a);
    a += S(int(x < S(0))) * (S(EIGEN_PI) - 2 * a);
    return a * S(1 - 2 * int(y < S(0)));
}

// x within [lower, upper] up to rounding, clamped into it: false where it is outside.
template <class S>
bool clamp_into(S& x, double lower, double upper) noexcept {
    using std::abs;
    const S slack = Eigen::NumTraits<S>::dummy_precision();
    if (x < S(lower) - slack * (1 + abs(S(lower))) || x > S(upper) + slack * (1 + abs(S(upper)))) return false;
    x = x < S(lower) ? S(lower) : x > S(upper) ? S(upper) : x;
    return true;
}

// A joint's value into its limits: wrapped where the joint has a period, else checked and clamped.
template <class S>
bool fit_into(S& x, double period, double lower, double upper) noexcept {
    return period > 0 ? wrap_into(x, period, lower, upper) : clamp_into(x, lower, upper);
}

// The valid branches (their joints already fit_into the limits) as solutions, a branch that coincides with an
// earlier one modulo the periods (only one that `may_repeat` can) left out; then every other 2*pi variant the limits
// allow. Writes at most N; returns how many it wrote.
template <class S, std::size_t Branches, std::size_t Dof, std::size_t N>
int collect_ik_solutions(const Eigen::Matrix<S, int(Branches), int(Dof)>& x, const std::array<bool, Branches>& valid,
                         const std::array<bool, Branches>& may_repeat, const std::array<bool, Branches>& singular,
                         const std::array<double, Dof>& period, const std::array<double, Dof>& lower,
                         const std::array<double, Dof>& upper, std::array<Eigen::Matrix<S, int(Dof), 1>, N>& q,
                         std::array<IkFlags, N>& flags) noexcept {
    static_assert(N > 0, "room for at least one solution");
    using std::abs;
    using std::ceil;
    using std::floor;
    constexpr int B = int(Branches), D = int(Dof);
    std::array<int, Branches> kept_rows{};
    int kept = 0, n = 0;
    for (int b = 0; b < B && n < static_cast<int>(N); ++b) {
        if (!valid[b]) continue;
        bool seen = false;
        for (int k = 0; k < kept && may_repeat[b] && !seen; ++k) {
            const S tolerance = Eigen::NumTraits<S>::dummy_precision() * (1 + x.row(b).cwiseAbs().maxCoeff());
            seen = true;
            for (int j = 0; j < D && seen; ++j) {
                S d = abs(x(kept_rows[k], j) - x(b, j));
                if (period[j] > 0) d = abs(d - S(period[j]) * floor(d / S(period[j]) + S(0.5)));  // pi and -pi meet
                seen = d <= tolerance;
            }
        }
        if (seen) continue;
        kept_rows[kept++] = b;
        q[n] = x.row(b).transpose();
        flags[n++] = IkFlags{singular[b]};
    }
    // The variants: x_j + m_j period_j for every m_j the limits allow, in mixed-radix order, m = 0 left out.
    for (int k = 0; k < kept && n < static_cast<int>(N); ++k) {
        std::array<int, Dof> first{}, count{}, digit{};
        for (int j = 0; j < D; ++j) {
            const bool shifts = period[j] > 0 && abs(lower[j]) < 1e300 && abs(upper[j]) < 1e300;
            const double principal = double(x(kept_rows[k], j));
            first[j] = shifts ? static_cast<int>(ceil((lower[j] - principal) / period[j])) : 0;
            count[j] = shifts ? static_cast<int>(floor((upper[j] - principal) / period[j])) - first[j] + 1 : 1;
        }
        for (bool more = true; more && n < static_cast<int>(N);) {
            bool zero = true;
            Eigen::Matrix<S, D, 1> v = x.row(kept_rows[k]).transpose();
            for (int i = 0; i < D; ++i) {
                const int m = first[i] + digit[i];
                zero = zero && m == 0;
                v[i] += S(m * period[i]);
            }
            if (!zero) {
                q[n] = v;
                flags[n++] = IkFlags{singular[kept_rows[k]]};
            }
            int j = 0;
            while (j < D && ++digit[j] == count[j]) digit[j++] = 0;
            more = j < D;
        }
    }
    return n;
}

}  // namespace detail
)";
}

namespace {

// H(r, c) for H's entries, free[k] for the free joints.
SymbolNames ik_names(const model::Model& model, const ik::IkKernel& ik, const ir::Kernel& k) {
    SymbolNames names = operand_names(model, k, {"S(p.{})", "Eigen::NumTraits<S>::dummy_precision()", "{0}({1}, {2})"});
    for (int i = 0; i < 12; ++i) names[ik.target[i]] = fmt::format("H({}, {})", i / 4, i % 4);
    for (std::size_t f = 0; f < ik.free.size(); ++f) names[model.joints[ik.free[f]].symbol] = fmt::format("free[{}]", f);
    return names;
}

}  // namespace

std::string cpp_ik_function(const model::Model& model, const ik::IkKernel& ik) {
    const ir::Kernel& k = ik.kernel;
    const std::string name = k.name();
    const SymbolNames names = ik_names(model, ik, k);
    const Language language = cpp_language(names);
    const IkSpelling spelling{"S", "detail::atan2_by_octant", "detail::principal", "detail::fit_into", false,
                              "lower_limits", "upper_limits", "const std::array<bool, {count}> {name} = {{{list}}};"};
    std::string body = ik_steps(k, language, spelling);
    body += wrap_lines("    static constexpr std::array<double, dof> period = {" + ik_period_list(ik) + "};\n");
    const FittedBranches fitted = fit_branches(ik, language, spelling);
    body += fitted.code + fmt::format("    Eigen::Matrix<S, {}, dof> branches;\n", ik.branches) +
            assignment(fitted.branches, language) + ik_branch_flags(ik, fitted, language, spelling);
    body += wrap_lines("    return detail::collect_ik_solutions(branches, valid, may_repeat, singular, period, "
                       "lower_limits, upper_limits, q, flags);\n");

    std::vector<std::string> arguments{"const Eigen::Matrix<S, 4, 4>& H"};
    if (!ik.free.empty()) arguments.push_back(fmt::format("const Eigen::Matrix<S, {}, 1>& free", ik.free.size()));
    arguments.push_back("std::array<Eigen::Matrix<S, dof, 1>, N>& q");
    arguments.push_back("std::array<IkFlags, N>& flags");
    arguments.push_back(std::string(reads(model, k).p ? "" : "[[maybe_unused]] ") + "const Params& p = {}");

    const std::string comment = ik_comment(model, ik, "Writes at most N solutions and returns how many", "");
    std::string out = fmt::format("\ninline constexpr int {} = {};\n", ik_branches_name(name), ik.branches);
    out += fmt::format("inline constexpr int {} = {};\n\n", ik_max_solutions_name(name), ik.max_solutions);
    out += comment_lines(comment) + "// " + opt::ops_summary(k) + "\ntemplate <class S, std::size_t N>\n";
    out += signature("int " + name + "(", arguments, ") noexcept {\n") + usings(body) + body + "}\n";
    return out;
}

}  // namespace kingen::emit
