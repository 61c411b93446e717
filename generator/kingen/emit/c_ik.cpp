// The C99 of closed-form IK kernels (see c_ik.hpp).
#include "kingen/emit/c_ik.hpp"

#include "kingen/emit/banner.hpp"
#include "kingen/emit/c_function.hpp"
#include "kingen/emit/cpp_types.hpp"
#include "kingen/emit/ik_body.hpp"
#include "kingen/emit/ik_comment.hpp"
#include "kingen/emit/literal.hpp"
#include "kingen/emit/operand_names.hpp"
#include "kingen/emit/table_names.hpp"
#include "kingen/emit/wrap_lines.hpp"
#include "kingen/opt/op_count.hpp"

#include <fmt/format.h>

namespace kingen::emit {

// The C++ detail:: functions (emit/cpp_ik) step for step, so that both give the same bits.
std::string c_ik_support(const model::Model& model, int max_branches) {
    const std::string rows = fmt::format("[][{}]", model.dof());
    const std::vector<std::string> arguments{"int branch_count", "const double branches" + rows, "const bool* valid",
                                             "const bool* may_repeat", "const bool* singular",
                                             fmt::format("const double period[{}]", model.dof()), "double q" + rows,
                                             c_name(model, c_ik_flags_type) + "* flags", "int capacity"};
    return fmt::format(R"(
// How a solution of a {chain}_ik_<frame> kernel came about.
typedef struct {flags} {{
    bool singular;  // the pose left an angle free (a wrist or shoulder singularity): set by convention to 0
}} {flags};

// atan2(y, x) from the first octant's angle (in [0, pi/4]) and the octant by arithmetic: the library's atan2
// branches on the signs and on which of |y|, |x| is larger, and the processor mispredicts those branches on a
// kernel's arguments. Within an ulp or two of atan2(y, x).
static inline double {atan2}(double y, double x) {{
    const double ay = fabs(y), ax = fabs(x);
    const bool steep = ay > ax;
    double a = atan2(steep ? ax : ay, steep ? ay : ax);
    a += (double)(int)steep * (1.57079632679489661923 - 2 * a);
    a += (double)(int)(x < 0) * (3.14159265358979323846 - 2 * a);
    return a * (double)(1 - 2 * (int)(y < 0));
}}

// x from within (2 rounds + 1)/2 periods of 0 into (-period/2, period/2]: per round a shift by one period or none,
// by arithmetic rather than a branch on the angle's sign.
static inline double {principal}(double x, double period, int rounds) {{
    for (int i = 0; i < rounds; ++i) x -= period * (double)((int)(x > period / 2) - (int)!(x > -period / 2));
    return x;
}}

// A joint's value into its limits: where the joint has a period, shifted by whole periods into
// (-period/2, period/2], then, where that is outside [lower, upper], by the fewest periods into it; else within
// [lower, upper] up to rounding and clamped into it. False where it does not fit.
static inline bool {fit_into}(double* x, double period, double lower, double upper) {{
    const double precision = {precision};  // as the C++ kernels for double
    if (period > 0) {{
        const double half = period / 2;
        if (!(*x > -half && *x <= half)) *x -= period * ceil((*x - half) / period);
        if (*x < lower) *x += period * ceil((lower - *x) / period);
        else if (*x > upper) *x -= period * ceil((*x - upper) / period);
        return !(*x < lower || *x > upper);
    }}
    if (*x < lower - precision * (1 + fabs(lower)) || *x > upper + precision * (1 + fabs(upper))) return false;
    *x = *x < lower ? lower : *x > upper ? upper : *x;
    return true;
}}

// The valid branches (their joints already fitted into the limits) as solutions, a branch that coincides with an
// earlier one modulo the periods (only one that `may_repeat` can) left out; then every other 2*pi variant the
// limits allow. Writes at most `capacity` rows of q (and of flags, unless it is NULL) and returns how many.
{signature}    const double precision = {precision};  // as the C++ kernels for double
    const double* lower = {chain}_lower_limits;
    const double* upper = {chain}_upper_limits;
    int kept_rows[{branches_bound}];
    int kept = 0, n = 0;
    for (int b = 0; b < branch_count && n < capacity; ++b) {{
        bool seen = false;
        if (!valid[b]) continue;
        for (int k = 0; k < kept && may_repeat[b] && !seen; ++k) {{
            double size = 0;
            for (int j = 0; j < {dof}; ++j) size = fabs(branches[b][j]) > size ? fabs(branches[b][j]) : size;
            seen = true;
            for (int j = 0; j < {dof} && seen; ++j) {{
                double d = fabs(branches[kept_rows[k]][j] - branches[b][j]);
                if (period[j] > 0) d = fabs(d - period[j] * floor(d / period[j] + 0.5));  // pi and -pi meet
                seen = d <= precision * (1 + size);
            }}
        }}
        if (seen) continue;
        kept_rows[kept++] = b;
        for (int j = 0; j < {dof}; ++j) q[n][j] = branches[b][j];
        if (flags) flags[n].singular = singular[b];
        ++n;
    }}
    // The variants: x_j + m_j period_j for every m_j the limits allow, in mixed-radix order, m = 0 left out.
    for (int k = 0; k < kept && n < capacity; ++k) {{
        const double* x = branches[kept_rows[k]];
        int first[{dof}], count[{dof}], digit[{dof}] = {{0}};
        for (int j = 0; j < {dof}; ++j) {{
            const bool shifts = period[j] > 0 && fabs(lower[j]) < 1e300 && fabs(upper[j]) < 1e300;
            first[j] = shifts ? (int)ceil((lower[j] - x[j]) / period[j]) : 0;
            count[j] = shifts ? (int)floor((upper[j] - x[j]) / period[j]) - first[j] + 1 : 1;
        }}
        for (bool more = true; more && n < capacity;) {{
            bool zero = true;
            double v[{dof}];
            for (int j = 0; j < {dof}; ++j) {{
                const int m = first[j] + digit[j];
                zero = zero && m == 0;
                v[j] = x[j] + m * period[j];
            }}
            if (!zero) {{
                for (int j = 0; j < {dof}; ++j) q[n][j] = v[j];
                if (flags) flags[n].singular = singular[kept_rows[k]];
                ++n;
            }}
            int j = 0;
            while (j < {dof} && ++digit[j] == count[j]) digit[j++] = 0;
            more = j < {dof};
        }}
    }}
    return n;
}}
)",
                       fmt::arg("chain", model.name), fmt::arg("dof", model.dof()), fmt::arg("precision", c_precision),
                       fmt::arg("flags", c_name(model, c_ik_flags_type)), fmt::arg("atan2", c_name(model, c_ik_atan2)),
                       fmt::arg("principal", c_name(model, c_ik_principal)),
                       fmt::arg("fit_into", c_name(model, c_ik_fit_into)),
                       fmt::arg("branches_bound", max_branches),
                       fmt::arg("signature", signature("static inline int " + c_name(model, c_collect_ik) + "(", arguments, ") {\n")));
}

namespace {

// The C++ emitter's names (emit/cpp_ik) spelled for C: H's entries H[row + 4*col], the free joints free[k].
SymbolNames ik_names(const model::Model& model, const ik::IkKernel& ik) {
    SymbolNames names = c_operand_names(model, ik.kernel);
    for (int i = 0; i < 12; ++i) names[ik.target[i]] = fmt::format("H[{}]", i / 4 + 4 * (i % 4));
    for (std::size_t f = 0; f < ik.free.size(); ++f) names[model.joints[ik.free[f]].symbol] = fmt::format("free[{}]", f);
    return names;
}

// `const double branches[B][dof] = {{...}, ...};`, a branch per row.
std::string branch_rows(const ir::Output& o, const Language& language) {
    std::string out = fmt::format("    const double {}[{}][{}] = {{\n", o.name, o.rows, o.cols);
    for (int i = 0; i < o.rows; ++i) {
        std::string row;
        for (int j = 0; j < o.cols; ++j) row += (j ? ", " : "") + language.print(o.entries[i * o.cols + j]);
        out += wrap_lines("        {" + row + (i + 1 < o.rows ? "},\n" : "}\n"));
    }
    return out + "    };\n";
}

}  // namespace

std::string c_ik_function(const model::Model& model, const ik::IkKernel& ik) {
    const ir::Kernel& k = ik.kernel;
    const std::string name = c_name(model, k.name());
    const SymbolNames names = ik_names(model, ik);
    const Language language = c_language(names);
    const int dof = model.dof();
    std::string body = reads(model, k).p ? fmt::format("    if (!p) p = &{}_default_params;\n", model.name) : "    (void)p;\n";
    const IkSpelling spelling{"double", c_name(model, c_ik_atan2), c_name(model, c_ik_principal),
                              c_name(model, c_ik_fit_into), true, c_name(model, "lower_limits"),
                              c_name(model, "upper_limits"), "const bool {name}[{count}] = {{{list}}};"};
    body += ik_steps(k, language, spelling);
    body += wrap_lines(fmt::format("    static const double period[{}] = {{{}}};\n", dof, ik_period_list(ik)));
    const FittedBranches fitted = fit_branches(ik, language, spelling);
    body += fitted.code + branch_rows(fitted.branches, language) + ik_branch_flags(ik, fitted, language, spelling);
    body += wrap_lines(fmt::format("    return {}({}, {}, valid, may_repeat, singular, period, q, flags, capacity);\n",
                                   c_name(model, c_collect_ik), ik.branches, k.outputs[0].name));

    std::vector<std::string> arguments{"const double H[16]"};
    if (!ik.free.empty()) arguments.push_back(fmt::format("const double free[{}]", ik.free.size()));
    arguments.push_back(fmt::format("double q[][{}]", dof));
    arguments.push_back(c_name(model, c_ik_flags_type) + "* flags");
    arguments.push_back("int capacity");
    arguments.push_back(fmt::format("const {}_params* p", model.name));

    const std::string comment =
        ik_comment(model, ik,
                   "Writes at most `capacity` solutions, q[n][j] joint j of solution n and flags[n] how it came about "
                   "(flags may be NULL), and returns how many",
                   ", column-major: H(row, col) = H[row + 4*col]. p may be NULL for the spec's values");
    std::string out = fmt::format("\n#define {} {}\n", c_macro(model, ik_branches_name(k.name())), ik.branches);
    out += fmt::format("#define {} {}\n\n", c_macro(model, ik_max_solutions_name(k.name())), ik.max_solutions);
    out += comment_lines(comment) + "// " + opt::ops_summary(k) + "\n";
    return out + signature("static inline int " + name + "(", arguments, ") {\n") + body + "}\n";
}

}  // namespace kingen::emit
