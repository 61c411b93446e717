#include "kingen/emit/cpp_header.hpp"

#include "kingen/symbolic/constant.hpp"
#include "kingen/symbolic/trig_call.hpp"
#include "kingen/emit/print_contexts.hpp"
#include "kingen/emit/simd_support.hpp"
#include "kingen/opt/op_count.hpp"
#include "kingen/version.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <filesystem>

namespace kingen::emit {
namespace {

// A double literal that reads as one: 12.0, not 12.
std::string double_literal(const GiNaC::ex& value) {
    std::string s = shortest(GiNaC::ex_to<GiNaC::numeric>(value.evalf()).to_double());
    if (s.find_first_of(".eni") == std::string::npos) s += ".0";
    return s;
}

print_cpp::Names operand_names(const model::Model& model) {
    print_cpp::Names names;
    for (int i = 0; i < model.dof(); ++i) {
        names[model.joints[i].symbol] = fmt::format("q[{}]", i);
        names[model.joints[i].velocity] = fmt::format("qd[{}]", i);
    }
    for (const model::Parameter& p : model.parameters) names[p.symbol] = "S(p." + p.name + ")";
    names[ir::precision()] = "Eigen::NumTraits<S>::dummy_precision()";
    return names;
}

std::string matrix_type(const ir::Kernel& k, const ir::Output& o, const std::string& scalar = "S") {
    bool per_joint = false;
    for (const ir::OutputSignature& s : ir::signature(k.kind).outputs)
        if (s.name == o.name) per_joint = s.cols.of == ir::Extent::Of::dof;
    return fmt::format("Eigen::Matrix<{}, {}, {}>", scalar, o.rows, per_joint ? "dof" : std::to_string(o.cols));
}

// `head` and the arguments, one per line, aligned after the opening parenthesis.
std::string signature(const std::string& head, const std::vector<std::string>& arguments) {
    std::string out = head;
    for (std::size_t i = 0; i < arguments.size(); ++i)
        out += (i ? fmt::format(",\n{:{}}", "", head.size()) : "") + arguments[i];
    return out;
}

// The kernel's steps as declarations. With `simd`, the leading run of sin/cos steps that hoist_trig formed is one
// detail::SinCos over the distinct angles, whose results the steps then name.
std::string steps(const ir::Kernel& k, const print_cpp::Names& names, bool simd) {
    const std::vector<ir::Step>& all = k.steps;
    const auto first = std::find_if(all.begin(), all.end(), [](const ir::Step& s) { return symbolic::is_trig(s.rhs); });
    // The run ends at the first step that is not a sin/cos, or whose angle needs one of the run's.
    symbolic::SymbolSet run;
    auto last = first;
    for (; last != all.end() && symbolic::is_trig(last->rhs); ++last) {
        symbolic::SymbolSet uses;
        symbolic::collect_symbols(last->rhs, uses);
        if (std::any_of(uses.begin(), uses.end(), [&](const GiNaC::ex& u) { return run.count(u) > 0; })) break;
        run.insert(last->lhs);
    }
    const auto declare = [&](const ir::Step& s, const std::string& value) {
        return fmt::format("    const S {} = {};\n", s.lhs.get_name(), value);
    };
    std::string out;
    if (!simd || first == last) {
        for (const ir::Step& s : all) out += declare(s, to_cpp(s.rhs, names));
        return out;
    }
    std::vector<GiNaC::ex> angles;  // distinct, in order of first use
    const auto index = [&](const GiNaC::ex& angle) {
        const auto at = std::find_if(angles.begin(), angles.end(), [&](const GiNaC::ex& a) { return a.is_equal(angle); });
        if (at != angles.end()) return static_cast<std::size_t>(at - angles.begin());
        angles.push_back(angle);
        return angles.size() - 1;
    };
    std::string named;
    for (auto s = first; s != last; ++s) {
        const bool sine = GiNaC::is_the_function<GiNaC::sin_SERIAL>(s->rhs);
        named += declare(*s, fmt::format("trig.{}[{}]", sine ? "s" : "c", index(s->rhs.op(0))));
    }
    for (auto s = all.begin(); s != first; ++s) out += declare(*s, to_cpp(s->rhs, names));
    out += fmt::format("    const detail::SinCos<S, {}> trig({{", angles.size());
    for (std::size_t i = 0; i < angles.size(); ++i) out += (i ? ", " : "") + to_cpp(angles[i], names);
    out += "});\n" + named;
    for (auto s = last; s != all.end(); ++s) out += declare(*s, to_cpp(s->rhs, names));
    return out;
}

std::string function(const ir::Kernel& k, const print_cpp::Names& names, bool simd) {
    const bool returns = k.outputs.size() == 1;
    const auto type = [&](const ir::Output& o) { return matrix_type(k, o); };
    std::vector<std::string> arguments{"[[maybe_unused]] const Eigen::Matrix<S, dof, 1>& q"};
    if (k.takes_velocity()) arguments.push_back("[[maybe_unused]] const Eigen::Matrix<S, dof, 1>& qd");
    if (!returns)
        for (const ir::Output& o : k.outputs) arguments.push_back(type(o) + "& " + o.name);
    arguments.push_back("[[maybe_unused]] const Params& p = {}");
    if (!k.flag.is_zero()) arguments.push_back("bool* singular = nullptr");
    const std::string head = (returns ? type(k.outputs[0]) : "void") + " " + k.name() + "(";
    std::string out = "// " + k.summary + ".\n// " + opt::ops_summary(opt::count_ops(k)) + "\ntemplate <class S = double>\n" +
                      signature(head, arguments);
    out += ") noexcept {\n    using std::atan2;\n    using std::cos;\n    using std::sin;\n    using std::sqrt;\n";
    out += steps(k, names, simd);
    for (const ir::Output& o : k.outputs) {
        if (returns) out += fmt::format("    {} {};\n", type(o), o.name);
        const std::string lead = fmt::format("    {} << ", o.name);
        out += lead;
        for (int i = 0; i < o.rows; ++i) {
            if (i) out += fmt::format(",\n{:{}}", "", lead.size());
            for (int j = 0; j < o.cols; ++j) out += (j ? ", " : "") + to_cpp(o.entries[i * o.cols + j], names);
        }
        out += ";\n";
    }
    if (!k.flag.is_zero()) out += "    if (singular) *singular = " + to_cpp(k.flag, names) + ";\n";
    if (returns) out += "    return " + k.outputs[0].name + ";\n";
    return out + "}\n";
}

// `<kernel>_batch`: the kernel at count configurations, detail::Batch::size of them per evaluation.
std::string batch_function(const ir::Kernel& k) {
    const bool returns = k.outputs.size() == 1;
    std::vector<std::string> arguments{"const Eigen::Matrix<double, dof, 1>* q"};
    for (const ir::Output& o : k.outputs) arguments.push_back(matrix_type(k, o, "double") + "* " + o.name);
    arguments.push_back("std::size_t count");
    arguments.push_back("const Params& p = {}");
    const std::string head = "inline void " + k.name() + "_batch(";
    std::string out = fmt::format("// {} at q[0], ..., q[count - 1], into {}[0], ...: SIMD across configurations.\n", k.name(),
                                  k.outputs[0].name) +
                      signature(head, arguments);
    out += ") noexcept {\n    for (std::size_t i = 0; i < count; i += detail::Batch::size) {\n"
           "        const std::size_t n = std::min<std::size_t>(detail::Batch::size, count - i);\n"
           "        const Eigen::Matrix<detail::Batch, dof, 1> lanes = detail::gather(q + i, n);\n";
    if (returns) {
        out += fmt::format("        detail::scatter({}<detail::Batch>(lanes, p), {} + i, n);\n", k.name(), k.outputs[0].name);
    } else {
        std::string call = k.name() + "<detail::Batch>(lanes";
        for (const ir::Output& o : k.outputs) {
            out += fmt::format("        {} {}_lanes;\n", matrix_type(k, o, "detail::Batch"), o.name);
            call += ", " + o.name + "_lanes";
        }
        out += "        " + call + ", p);\n";
        for (const ir::Output& o : k.outputs) out += fmt::format("        detail::scatter({0}_lanes, {0} + i, n);\n", o.name);
    }
    return out + "    }\n}\n";
}

// A table of kernels by frame or point name, for callers that choose what to evaluate at run time.
std::string registry(const std::string& table, const std::string& type, const std::string& key,
                     const std::string& signature, const std::vector<std::pair<std::string, std::string>>& entries) {
    std::string out = fmt::format("\ntemplate <class S = double>\nstruct {} {{\n    std::string_view {};\n    {};\n}};\n",
                                  type, key, signature);
    out += fmt::format("template <class S = double>\ninline constexpr std::array<{}<S>, {}> {} = {{{{", type, entries.size(), table);
    for (std::size_t i = 0; i < entries.size(); ++i)
        out += fmt::format("{}\n    {{\"{}\", &{}<S>}}", i ? "," : "", entries[i].first, entries[i].second);
    return out + (entries.empty() ? "}};\n" : "\n}};\n");
}

std::string registries(const model::Model& model) {
    std::vector<std::pair<std::string, std::string>> poses, positions, jacobians, accelerations;
    for (std::size_t f = 1; f < model.frames.size(); ++f) poses.emplace_back(model.frames[f].name, "pose_" + model.frames[f].name);
    for (const model::Point& p : model.points) positions.emplace_back(p.name, "position_" + p.name);
    for (const model::Target& t : model.jacobians) {
        jacobians.emplace_back(model.name_of(t), "jacobian_" + model.name_of(t));
        accelerations.emplace_back(model.name_of(t), "jacobian_dot_qdot_" + model.name_of(t));
    }
    const std::string q = "const Eigen::Matrix<S, dof, 1>&";
    std::string out = "\n// Every kernel of a kind by frame or point name.";
    out += registry("pose_kernels", "PoseKernel", "frame", "Eigen::Matrix<S, 4, 4> (*function)(" + q + ", const Params&) noexcept", poses);
    out += registry("position_kernels", "PositionKernel", "point", "Eigen::Matrix<S, 3, 1> (*function)(" + q + ", const Params&) noexcept",
                    positions);
    if (model.dof() == 0) return out;
    out += registry("jacobian_kernels", "JacobianKernel", "target", "Eigen::Matrix<S, 6, dof> (*function)(" + q + ", const Params&) noexcept",
                    jacobians);
    out += registry("jacobian_dot_qdot_kernels", "JacobianDotKernel", "target",
                    "Eigen::Matrix<S, 6, 1> (*function)(" + q + ", " + q + ", const Params&) noexcept", accelerations);
    return out;
}

std::string int_list(const std::vector<int>& v) {
    std::string s;
    for (std::size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + std::to_string(v[i]);
    return s;
}

std::vector<int> dependent_joints(const model::Model& model) {
    std::vector<int> out;
    for (int j = 0; j < model.dof(); ++j)
        if (std::find(model.independent.begin(), model.independent.end(), j) == model.independent.end()) out.push_back(j);
    return out;
}

bool square_partition(const model::Model& model) {
    return !model.independent.empty() && model.constraint_count() == model.dof() - static_cast<int>(model.independent.size());
}

std::string loop_declarations(const model::Model& model) {
    if (model.loops.empty()) return "";
    std::string out = fmt::format("\n// Closed loops: the number of closure constraints (rows of Phi).\ninline constexpr int constraint_count = {};\n",
                                  model.constraint_count());
    if (model.independent.empty()) return out;
    out += fmt::format("// The spec's independent (actuated) joints and the others, as indices into q.\n"
                       "inline constexpr int independent_count = {};\n"
                       "inline constexpr std::array<int, independent_count> independent_joints = {{{}}};\n"
                       "inline constexpr std::array<int, dof - independent_count> dependent_joints = {{{}}};\n",
                       model.independent.size(), int_list(model.independent), int_list(dependent_joints(model)));
    return out;
}

// Velocity-level reduced kinematics, composed from the kernels (square partitions: Phi_dep is m × m).
std::string projections(const model::Model& model) {
    if (!square_partition(model)) return "";
    std::string out = R"(
// dq/dq_independent (dof × independent_count) on the constraint manifold: identity rows for the independent
// joints, -Phi_dep^-1 Phi_ind for the dependent ones. Phi_dep must be regular (no singular configuration).
template <class S = double>
Eigen::Matrix<S, dof, independent_count> joint_map(const Eigen::Matrix<S, dof, 1>& q, const Params& p = {}) noexcept {
    const Eigen::Matrix<S, constraint_count, dof> Phi_q = constraint_jacobian(q, p);
    Eigen::Matrix<S, constraint_count, dof - independent_count> dependent;
    Eigen::Matrix<S, constraint_count, independent_count> independent;
    for (int i = 0; i < dof - independent_count; ++i) dependent.col(i) = Phi_q.col(dependent_joints[i]);
    for (int i = 0; i < independent_count; ++i) independent.col(i) = Phi_q.col(independent_joints[i]);
    const Eigen::Matrix<S, dof - independent_count, independent_count> solved = -dependent.partialPivLu().solve(independent);
    Eigen::Matrix<S, dof, independent_count> map = Eigen::Matrix<S, dof, independent_count>::Zero();
    for (int i = 0; i < independent_count; ++i) map(independent_joints[i], i) = S(1);
    for (int i = 0; i < dof - independent_count; ++i) map.row(dependent_joints[i]) = solved.row(i);
    return map;
}

// The dependent joints' velocities from the independent ones': Phi_dep qd_dep = -Phi_ind qd_ind.
template <class S = double>
Eigen::Matrix<S, dof - independent_count, 1> dependent_velocities(const Eigen::Matrix<S, dof, 1>& q,
                                                                  const Eigen::Matrix<S, independent_count, 1>& qd_independent,
                                                                  const Params& p = {}) noexcept {
    const Eigen::Matrix<S, dof, 1> qd = joint_map(q, p) * qd_independent;
    Eigen::Matrix<S, dof - independent_count, 1> dependent;
    for (int i = 0; i < dof - independent_count; ++i) dependent[i] = qd[dependent_joints[i]];
    return dependent;
}
)";
    for (const model::Target& t : model.jacobians)
        out += fmt::format(R"(
// The Jacobian of {0} with respect to the independent joints only: J_ind + J_dep (-Phi_dep^-1 Phi_ind).
template <class S = double>
Eigen::Matrix<S, 6, independent_count> independent_jacobian_{0}(const Eigen::Matrix<S, dof, 1>& q, const Params& p = {{}}) noexcept {{
    return jacobian_{0}(q, p) * joint_map(q, p);
}}
)", model.name_of(t));
    return out;
}

}  // namespace

bool batchable(const model::Model& model, const ir::Kernel& k) {
    return model.dof() > 0 && k.flag.is_zero() && !k.takes_velocity() && opt::count_ops(k).select == 0;
}

std::string cpp_header(const model::Model& model, const std::vector<ir::Kernel>& kernels, const CppOptions& options) {
    const std::string source = std::filesystem::path(model.source).filename().string();
    std::string out = fmt::format("// Generated by kingen {} from {}: do not edit, regenerate instead.\n", version, source);
    GiNaC::exmap defaults;
    for (const model::Parameter& p : model.parameters) defaults[p.symbol] = p.value;
    if (!model.description.empty()) out += "// " + model.description + "\n";
    out += "#pragma once\n\n#include <Eigen/Core>\n";
    if (square_partition(model)) out += "#include <Eigen/LU>\n";
    if (options.simd) out += "#include <xsimd/xsimd.hpp>\n#include <sleef.h>\n";
    const std::vector<std::string> standard = options.simd ? std::vector<std::string>{"algorithm", "array", "cmath", "cstddef", "limits",
                                                                                      "string_view", "tuple", "utility"}
                                                           : std::vector<std::string>{"array", "cmath", "limits", "string_view"};
    out += "\n";
    for (const std::string& h : standard) out += "#include <" + h + ">\n";
    out += "\n";
    // The build that uses this header states the format its kingen generates (kingen_add_kinematics does).
    out += fmt::format("#if defined(KINGEN_GENERATED_FORMAT) && KINGEN_GENERATED_FORMAT != {}\n", generated_format);
    out += fmt::format("#error \"{}.hpp was generated by an incompatible kingen (format {}): regenerate it with 'kingen generate'\"\n#endif\n\n",
                       model.name, generated_format);
    out += fmt::format("namespace {} {{\n\n", model.name);
    if (options.simd) out += simd_namespace_open() + "\n";
    out += fmt::format("inline constexpr int kingen_generated_format = {};\n", generated_format);
    out += fmt::format("inline constexpr int dof = {};\n", model.dof());
    out += "inline constexpr std::array<std::string_view, dof> joint_names = {";
    for (int i = 0; i < model.dof(); ++i) out += (i ? ", \"" : "\"") + model.joints[i].name + "\"";
    out += "};\n";
    const auto limits = [&](bool upper) {
        std::string list;
        for (int i = 0; i < model.dof(); ++i) {
            const auto& l = model.joints[i].limits;
            const std::string infinite = std::string(upper ? "" : "-") + "std::numeric_limits<double>::infinity()";
            list += (i ? ", " : "") + (l ? double_literal(upper ? l->second.subs(defaults) : l->first.subs(defaults)) : infinite);
        }
        return list;
    };
    out += "// Joint limits from the spec (at the spec's parameter values); infinite where it gives none.\n";
    out += "inline constexpr std::array<double, dof> lower_limits = {" + limits(false) + "};\n";
    out += "inline constexpr std::array<double, dof> upper_limits = {" + limits(true) + "};\n";
    out += "\n// The spec's parameters, defaulting to the spec's values.\nstruct Params {\n";
    std::string fixed;
    for (const model::Parameter& p : model.parameters) {
        if (p.fixed) fixed += fmt::format("{}{} = {}", fixed.empty() ? "" : ", ", p.name, double_literal(p.value));
        else out += fmt::format("    double {} = {};\n", p.name, double_literal(p.value));
    }
    out += "};\n";
    if (!fixed.empty()) out += "// Fixed in the spec, and folded into the code: " + fixed + ".\n";
    out += loop_declarations(model);
    if (options.simd) out += simd_support(model.dof() > 0);
    const print_cpp::Names names = operand_names(model);
    for (const ir::Kernel& k : kernels) {
        out += "\n" + function(k, names, options.simd);
        if (options.simd && batchable(model, k)) out += "\n" + batch_function(k);
    }
    out += projections(model);
    out += registries(model);
    if (options.simd) out += "\n" + simd_namespace_close();
    out += fmt::format("\n}}  // namespace {}\n", model.name);
    return out;
}

}  // namespace kingen::emit
