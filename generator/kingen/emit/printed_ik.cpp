// The printed IK derivation (see printed_ik.hpp).
#include "kingen/emit/printed_ik.hpp"

#include "kingen/derive/closed_form.hpp"
#include "kingen/emit/print_contexts.hpp"
#include "kingen/ik/structure.hpp"

#include <fmt/format.h>

namespace kingen::emit {
namespace {

struct Formulas {
    const char* text;
    const char* latex;
};

// The solution of each pattern in the coefficients' letters.
Formulas formula(ik::Pattern p) {
    switch (p) {
        case ik::Pattern::cos_sin_pair:
            return {"t = atan2(A Q - B P, C P - B Q), A = sum a_i^2, B = sum a_i b_i, C = sum b_i^2, P = sum a_i d_i, "
                    "Q = sum b_i d_i; singular where A C - B^2 = 0: the angle (t) then by a convention that keeps the later "
                    "steps in reach and within the limits",
                    "\\theta = \\operatorname{atan2}(AQ - BP,\\ CP - BQ),\\quad A = \\sum a_i^2,\\ B = \\sum a_i b_i,\\ "
                    "C = \\sum b_i^2,\\ P = \\sum a_i d_i,\\ Q = \\sum b_i d_i"};
        case ik::Pattern::cos_sin:
            return {"t = atan2(b, a) +- atan2(sqrt(a^2 + b^2 - d^2), d)",
                    "\\theta = \\operatorname{atan2}(b, a) \\pm \\operatorname{atan2}\\bigl(\\sqrt{a^2 + b^2 - d^2},\\ d\\bigr)"};
        case ik::Pattern::cos_and_sin_squared:
            return {"t = atan2(+-sqrt(y), d/a)", "\\theta = \\operatorname{atan2}\\bigl(\\pm\\sqrt{y},\\ d/a\\bigr)"};
        case ik::Pattern::sin_and_cos_squared:
            return {"t = atan2(d/b, +-sqrt(y))", "\\theta = \\operatorname{atan2}\\bigl(d/b,\\ \\pm\\sqrt{y}\\bigr)"};
        case ik::Pattern::linear: return {"x = d/a", "x = d/a"};
        case ik::Pattern::linear_group:
            return {"x = (sum a_i d_i) / (sum a_i^2); singular (x = 0) where sum a_i^2 = 0",
                    "x = \\frac{\\sum a_i d_i}{\\sum a_i^2}"};
        case ik::Pattern::quadratic:
            return {"x = (-b +- sqrt(b^2 + 4 a d)) / (2 a)", "x = \\frac{-b \\pm \\sqrt{b^2 + 4ad}}{2a}"};
    }
    return {"?", "?"};
}

const char* const letters[] = {"a", "b", "d"};

}  // namespace

std::string printed_ik(const model::Model& model, const ik::Derivation& d, Format format) {
    const bool tex = format == Format::latex;
    GiNaC::exmap named;
    const char* const axes[] = {"x", "y", "z"};
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 4; ++c)
            named[d.chain.target[r * 4 + c]] =
                GiNaC::symbol(c < 3 ? fmt::format("r{}{}", r + 1, c + 1) : fmt::format("p{}", axes[r]),
                              c < 3 ? fmt::format("r_{{{}{}}}", r + 1, c + 1) : fmt::format("p_{}", axes[r]));
    const auto show = [&](const GiNaC::ex& e) {
        const GiNaC::ex x = e.subs(named);
        if (static_cast<std::size_t>(ik::expression_size(x)) > derive::print_size_bound)
            return fmt::format(tex ? "\\text{{({} nodes: see the generated ik kernel)}}" : "({} nodes: see the generated ik kernel)",
                               ik::expression_size(x));
        return tex ? to_tex(x) : to_text(x);
    };
    const std::string& frame = model.frames[d.chain.frame].name;
    std::string out = fmt::format("inverse kinematics of {}: {} branches, H = [R p; 0 1], R = [r11 r12 r13; r21 r22 r23; "
                                  "r31 r32 r33], p = (px, py, pz)\n",
                                  frame, d.branches());
    out += "structure: " + ik::describe_structure(model, d.chain) + "\n";
    out += "A_k: joint k's motion and the constant motions after it; H' = H with the base's constant motions removed\n";
    for (std::size_t i = 0; i < d.steps.size(); ++i) {
        const ik::Step& s = d.steps[i];
        const ik::Unknown& u = d.chain.unknowns[s.unknown];
        const std::string& joint = model.joints[u.joint].name;
        const bool plain = u.offset.is_zero() && u.scale.is_equal(1);
        // The pattern in the joint's own name where it is the motion's angle (or length) itself.
        const auto in_joint = [&](std::string text) {
            if (!plain) return text;
            for (const std::string t : {"(t)", "t = "})
                for (std::size_t at = text.find(t); at != std::string::npos; at = text.find(t, at + joint.size()))
                    text.replace(at, t.size(), t[0] == '(' ? "(" + joint + ")" : joint + " = ");
            return text;
        };
        out += fmt::format("\n{}. {}: {} ({} solution{})\n", i + 1, joint, in_joint(ik::describe(s.pattern)),
                           s.solutions(), s.solutions() > 1 ? "s" : "");
        for (const std::string& origin : s.origins) out += "   from " + origin + "\n";
        const bool several = s.equations.size() > 1;
        for (std::size_t e = 0; e < s.equations.size(); ++e) {
            const GiNaC::ex values[] = {s.equations[e].a, s.equations[e].b, s.equations[e].d};
            for (int k = 0; k < 3; ++k) {
                if (u.prismatic && k == 1 && (s.pattern == ik::Pattern::linear || s.pattern == ik::Pattern::linear_group))
                    continue;
                const std::string letter = several ? fmt::format("{}{}", letters[k], e + 1) : letters[k];
                out += fmt::format("   {} = {}\n", letter, show(values[k]));
            }
        }
        if (!s.y.is_zero()) out += fmt::format("   y = {}\n", show(s.y));
        const Formulas f = formula(s.pattern);
        out += fmt::format("   {}\n", tex ? std::string(f.latex) : in_joint(f.text));
        if (!plain) out += fmt::format("   {} = {}\n", joint, show((GiNaC::symbol(u.prismatic ? "x" : "t") - u.offset) / u.scale));
    }
    return out;
}

}  // namespace kingen::emit
