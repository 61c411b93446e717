#include "kingen/emit/cpp_header.hpp"

#include "kingen/emit/print_contexts.hpp"
#include "kingen/version.hpp"

#include <fmt/format.h>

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
    names[derive::precision()] = "Eigen::NumTraits<S>::dummy_precision()";
    return names;
}

std::string matrix_type(const derive::Output& o) {
    return fmt::format("Eigen::Matrix<S, {}, {}>", o.rows, o.per_joint ? "dof" : std::to_string(o.cols));
}

std::string function(const derive::Kernel& k, const print_cpp::Names& names) {
    const bool returns = k.outputs.size() == 1;
    const auto type = [](const derive::Output& o) { return matrix_type(o); };
    std::vector<std::string> arguments{"[[maybe_unused]] const Eigen::Matrix<S, dof, 1>& q"};
    if (k.takes_velocity) arguments.push_back("const Eigen::Matrix<S, dof, 1>& qd");
    if (!returns)
        for (const derive::Output& o : k.outputs) arguments.push_back(type(o) + "& " + o.name);
    arguments.push_back("[[maybe_unused]] const Params& p = {}");
    if (!k.flag.is_zero()) arguments.push_back("bool* singular = nullptr");
    const std::string head = (returns ? type(k.outputs[0]) : "void") + " " + k.name + "(";
    std::string out = "// " + k.summary + ".\ntemplate <class S = double>\n" + head;
    for (std::size_t i = 0; i < arguments.size(); ++i)
        out += (i ? fmt::format(",\n{:{}}", "", head.size()) : "") + arguments[i];
    out += ") noexcept {\n    using std::atan2;\n    using std::cos;\n    using std::sin;\n    using std::sqrt;\n";
    for (const derive::Step& s : k.steps) out += fmt::format("    const S {} = {};\n", s.lhs.get_name(), to_cpp(s.rhs, names));
    for (const derive::Output& o : k.outputs) {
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

}  // namespace

std::string cpp_header(const model::Model& model, const std::vector<derive::Kernel>& kernels) {
    const std::string source = std::filesystem::path(model.source).filename().string();
    std::string out = fmt::format("// Generated by kingen {} from {}: do not edit, regenerate instead.\n", version, source);
    GiNaC::exmap defaults;
    for (const model::Parameter& p : model.parameters) defaults[p.symbol] = p.value;
    if (!model.description.empty()) out += "// " + model.description + "\n";
    out += "#pragma once\n\n#include <Eigen/Core>\n\n#include <array>\n#include <cmath>\n#include <limits>\n#include <string_view>\n\n";
    // The build that uses this header states the format its kingen generates (kingen_add_kinematics does).
    out += fmt::format("#if defined(KINGEN_GENERATED_FORMAT) && KINGEN_GENERATED_FORMAT != {}\n", generated_format);
    out += fmt::format("#error \"{}.hpp was generated by an incompatible kingen (format {}): regenerate it with 'kingen generate'\"\n#endif\n\n",
                       model.name, generated_format);
    out += fmt::format("namespace {} {{\n\n", model.name);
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
    const print_cpp::Names names = operand_names(model);
    for (const derive::Kernel& k : kernels) out += "\n" + function(k, names);
    out += registries(model);
    out += fmt::format("\n}}  // namespace {}\n", model.name);
    return out;
}

}  // namespace kingen::emit
