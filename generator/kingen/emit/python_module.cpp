#include "kingen/emit/python_module.hpp"

#include "kingen/emit/banner.hpp"
#include "kingen/emit/cpp_batch.hpp"
#include "kingen/emit/cpp_header.hpp"
#include "kingen/emit/cpp_types.hpp"
#include "kingen/emit/literal.hpp"
#include "kingen/emit/python_api.hpp"
#include "kingen/emit/python_support.hpp"
#include "kingen/emit/table_names.hpp"
#include "kingen/emit/wrap_lines.hpp"

#include <fmt/format.h>

#include <map>

namespace kingen::emit {
namespace {

std::string includes(const model::Model& model) {
    std::string out = fmt::format("#include \"{}\"\n\n#include <pybind11/numpy.h>\n#include <pybind11/pybind11.h>\n\n",
                                  cpp_header_file(model));
    for (const char* h :
         {"algorithm", "array", "cstddef", "cstdint", "cstring", "memory", "string", "string_view", "vector"})
        out += fmt::format("#include <{}>\n", h);
    return out;
}

// What the support code reads of the chain.
std::string chain_facts(const model::Model& model) {
    std::vector<std::string> kinds;
    for (ir::KernelKind kind : ir::all_kinds) kinds.push_back(fmt::format("\"{}\"", ir::signature(kind).name));
    return fmt::format("namespace chain = ::{0};\nconstexpr const char* module_name = \"{0}\";\n", model.name) +
           "// The names of the header's KernelKind, in its order.\n" +
           wrap_lines(fmt::format("constexpr const char* kind_names[] = {{{}}};\n", fmt::join(kinds, ", ")));
}

// The head of an evaluator (Evaluate), the arguments it does not read unnamed.
std::string evaluator_head(const ir::Kernel& k, bool reads_qd, bool reads_singular) {
    return signature("void " + k.name() + "(",
                     {"const Joints* q", reads_qd ? "const Joints* qd" : "const Joints*", "double* const* out",
                      reads_singular ? "bool* singular" : "bool*", "std::size_t count", "const Params& p"},
                     ") {\n");
}

// One evaluation of k in an evaluator's loop: `function` called with k's arguments in order, those of q, qd, p and
// singular from `inputs`, the outputs in `scalar` (declared first where the kind writes several into reference
// arguments), each result then put into out by `put(result, out[index], where)`.
std::string evaluation(const ir::Kernel& k, const std::string& scalar, const std::string& function,
                       const std::map<CppArgument::Role, std::string>& inputs, const std::string& put,
                       const std::string& where) {
    const ir::KindSignature& s = ir::signature(k.kind);
    std::vector<std::string> arguments;
    for (const CppArgument& a : cpp_arguments(k.kind, scalar)) {
        if (a.role == CppArgument::Role::output) arguments.push_back(a.name);
        else if (inputs.count(a.role)) arguments.push_back(inputs.at(a.role));
    }
    const std::string call = fmt::format("{}({})", function, fmt::join(arguments, ", "));
    if (s.outputs.size() == 1) return wrap_lines(fmt::format("        {}({}, out[0], {});\n", put, call, where));
    std::string locals, puts;
    for (std::size_t i = 0; i < s.outputs.size(); ++i) {
        locals += fmt::format("        {} {};\n", cpp_matrix_type(s.outputs[i], scalar), s.outputs[i].name);
        puts += fmt::format("        {}({}, out[{}], {});\n", put, s.outputs[i].name, i, where);
    }
    return locals + wrap_lines("        " + call + ";\n") + puts;
}

// k at each configuration in turn, the results stored row-major.
std::string evaluator(const ir::Kernel& k) {
    using Role = CppArgument::Role;
    const std::map<Role, std::string> inputs = {{Role::q, "q[i]"}, {Role::qd, "qd[i]"}, {Role::params, "p"},
                                                {Role::singular, "singular + i"}};
    return evaluator_head(k, k.takes_velocity(), ir::signature(k.kind).reports_singular) +
           "    for (std::size_t i = 0; i < count; ++i) {\n" +
           evaluation(k, "double", "chain::" + k.name(), inputs, "store", "i") + "    }\n}\n";
}

// N configurations of k, detail::Batch::size at a time, through its detail::Batch instantiation (the body of its
// _batch function), the results scattered row-major.
std::string batch_evaluator(const ir::Kernel& k) {
    using Role = CppArgument::Role;
    return evaluator_head(k, false, false) + "    for (std::size_t i = 0; i < count; i += lanes) {\n" +
           "        const std::size_t n = std::min(lanes, count - i);\n" +
           "        const Eigen::Matrix<Batch, dof, 1> x = chain::detail::gather(q + i, n);\n" +
           evaluation(k, "Batch", "chain::" + k.name() + "<Batch>", {{Role::q, "x"}, {Role::params, "p"}}, "scatter_rows",
                      "i, n") +
           "    }\n}\n";
}

// What the IK support code reads: the kind's name and the names of the arguments and the solutions.
std::string ik_facts() {
    return fmt::format("\nconstexpr const char* ik_kind = \"{}\";\n"
                       "constexpr const char* pose_argument = \"{}\";\n"
                       "constexpr const char* free_argument = \"{}\";\n"
                       "constexpr const char* solutions_result = \"{}\";\n",
                       ir::signature(ir::KernelKind::inverse_kinematics).name, python_pose_argument,
                       python_free_argument, python_solutions);
}

// An IK kernel at one pose, into room for every solution it can write.
std::string solver(const ik::IkKernel& ik) {
    const std::string name = ik.kernel.name();
    const std::string free = ik.free.empty() ? "" : fmt::format("a.free_joints<{}>(), ", ik.free.size());
    return fmt::format("py::tuple {0}(const IkArguments& a) {{\n"
                       "    const auto s = IkSolutions<chain::{1}>::make();\n"
                       "    return s->results(chain::{0}(a.H, {2}s->q, s->flags, a.p));\n}}\n",
                       name, ik_max_solutions_name(name), free);
}

// `text` as adjacent C++ string literals, one per line ending in its \n, each after the first indented by `indent`.
std::string literal_lines(const std::string& text, std::size_t indent) {
    std::string out;
    for (std::size_t start = 0; start < text.size();) {
        const std::size_t newline = text.find('\n', start);
        const std::size_t end = newline == std::string::npos ? text.size() : newline;
        std::string line = string_literal(text.substr(start, end - start));
        if (newline != std::string::npos) line.insert(line.size() - 1, "\\n");
        out += (start ? "\n" + std::string(indent, ' ') : "") + line;
        start = end + 1;
    }
    return out.empty() ? "\"\"" : out;
}

// The Kernel of k for bind_kernels: its descriptor (k is kernels[index]), shapes, singular flag, evaluators, doc.
std::string kernel_entry(const model::Model& model, const ir::Kernel& k, std::size_t index, bool batched) {
    const ir::KindSignature& s = ir::signature(k.kind);
    std::vector<std::string> shapes;
    for (const ir::OutputSignature& o : s.outputs) {
        const std::string shape = fmt::format("{}", fmt::join(python_shape(model, o), ", "));
        shapes.push_back("{" + shape + "}");
    }
    const std::string batch = batched ? ir::batch_name(k.name()) : "";
    const std::string head = wrap_lines(fmt::format(
        "        {{kp::chain::kernels[{}], {{{}}}, {}, &kp::evaluate::{}, {}, {},\n", index, fmt::join(shapes, ", "),
        s.reports_singular ? "true" : "false", k.name(), batched ? "&kp::batch::" + k.name() : "nullptr",
        batched ? "\"" + batch + "\"" : "nullptr"));
    return head + "         " + literal_lines(python_docstring(model, k, batch), 9) + "}";
}

// The IkKernel of ik for bind_ik_kernels.
std::string ik_entry(const model::Model& model, const ik::IkKernel& ik) {
    const std::string name = ik.kernel.name();
    std::vector<std::string> free, reads;
    for (int j : ik.free) free.push_back(string_literal(model.joints[j].name));
    for (int i : ik.reads) reads.push_back(fmt::format("{{{}, {}}}", i / 4, i % 4));
    const std::string head = wrap_lines(fmt::format(
        "        {{\"{0}\", {1}, {{{2}}}, kp::chain::{3}, kp::chain::{4}, {{{5}}}, &kp::solve::{0},\n", name,
        string_literal(ik.kernel.target), fmt::join(free, ", "), ik_branches_name(name), ik_max_solutions_name(name),
        fmt::join(reads, ", ")));
    return head + "         " + literal_lines(python_ik_docstring(model, ik), 9) + "}";
}

std::string parameter_entries(const model::Model& model) {
    std::vector<std::string> entries;
    for (const model::Parameter& p : model.parameters)
        if (!p.fixed)
            entries.push_back(fmt::format("{{\"{}\", [](kp::Params& p) -> double& {{ return p.{}; }}}}", python_name(p.name), p.name));
    std::string list;
    for (const std::string& e : entries) list += "                       " + e + ",\n";
    return (entries.empty() ? "    kp::bind_params(m, {},\n" : "    kp::bind_params(m, {\n" + list + "                   },\n") +
           "                   " + literal_lines(python_params_docstring(model), 19) + ");\n";
}

std::string module_init(const model::Model& model, const std::vector<ir::Kernel>& kernels, bool simd,
                        const std::vector<ik::IkKernel>& iks) {
    std::string out = fmt::format("PYBIND11_MODULE({}, m) {{\n", model.name);
    out += "    namespace kp = kingen_python;\n    pybind11::options options;\n    options.disable_function_signatures();\n";
    out += "    m.doc() = " + literal_lines(python_module_docstring(model), 14) + ";\n";
    out += "    kp::bind_constants(m);\n" + parameter_entries(model) + "    kp::bind_kernels(m, {\n";
    for (std::size_t i = 0; i < kernels.size(); ++i)
        out += kernel_entry(model, kernels[i], i, simd && batchable(model, kernels[i])) + (i + 1 < kernels.size() ? ",\n" : "\n");
    out += "    });\n";
    if (iks.empty()) return out + "}\n";
    out += "    kp::bind_ik_kernels(m, {\n";
    for (std::size_t i = 0; i < iks.size(); ++i) out += ik_entry(model, iks[i]) + (i + 1 < iks.size() ? ",\n" : "\n");
    return out + "    });\n}\n";
}

}  // namespace

std::string python_module_file(const model::Model& model) { return model.name + "_py.cpp"; }

std::string python_module(const model::Model& model, const std::vector<ir::Kernel>& kernels, bool simd,
                          const std::vector<ik::IkKernel>& iks) {
    std::string out = banner(model);
    out += comment_lines(fmt::format("The Python module {0}: the kernels of {1} for NumPy arrays, through pybind11. "
                                     "kingen_add_kinematics(... PYTHON) builds it.",
                                     model.name, cpp_header_file(model)));
    out += "\n" + includes(model) + "\nnamespace {\nnamespace kingen_python {\n\n" + chain_facts(model) + python_support();
    if (!iks.empty()) out += ik_facts() + python_ik_support();
    if (simd) out += python_batch_support();
    out += "\n// Each kernel at `count` configurations, one after the other.\nnamespace evaluate {\n";
    for (const ir::Kernel& k : kernels) out += "\n" + evaluator(k);
    out += "\n}  // namespace evaluate\n";
    if (simd) {
        out += "\n// The kernels with a _batch function, as it evaluates them.\nnamespace batch {\n";
        for (const ir::Kernel& k : kernels)
            if (batchable(model, k)) out += "\n" + batch_evaluator(k);
        out += "\n}  // namespace batch\n";
    }
    if (!iks.empty()) {
        out += "\n// Each IK kernel at one pose.\nnamespace solve {\n";
        for (const ik::IkKernel& ik : iks) out += "\n" + solver(ik);
        out += "\n}  // namespace solve\n";
    }
    out += "\n}  // namespace kingen_python\n}  // namespace\n\n";
    return out + module_init(model, kernels, simd, iks);
}

}  // namespace kingen::emit
