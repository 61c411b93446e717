#include "kingen/emit/cpp_types.hpp"

#include "kingen/emit/wrap_lines.hpp"

#include <fmt/format.h>

#include <cctype>

namespace kingen::emit {

std::string cpp_extent(const ir::Extent& e) {
    switch (e.of) {
    case ir::Extent::Of::dof: return "dof";
    case ir::Extent::Of::constraints: return "constraint_count";
    case ir::Extent::Of::number: break;
    }
    return std::to_string(e.number);
}

std::string cpp_matrix_type(const ir::OutputSignature& o, const std::string& scalar) {
    return fmt::format("Eigen::Matrix<{}, {}, {}>", scalar, cpp_extent(o.rows), cpp_extent(o.cols));
}

std::vector<CppArgument> cpp_arguments(ir::KernelKind kind, const std::string& scalar) {
    using Role = CppArgument::Role;
    const ir::KindSignature& s = ir::signature(kind);
    const std::string joints = fmt::format("const Eigen::Matrix<{}, dof, 1>&", scalar);
    std::vector<CppArgument> out;
    for (ir::Input input : s.inputs)
        out.push_back(input == ir::Input::q ? CppArgument{Role::q, joints, "q"} : CppArgument{Role::qd, joints, "qd"});
    if (s.outputs.size() > 1)
        for (const ir::OutputSignature& o : s.outputs)
            out.push_back({Role::output, cpp_matrix_type(o, scalar) + "&", std::string(o.name)});
    out.push_back({Role::params, "const Params&", "p"});
    if (s.reports_singular) out.push_back({Role::singular, "bool*", "singular"});
    return out;
}

std::string cpp_function_type(ir::KernelKind kind) {
    const ir::KindSignature& s = ir::signature(kind);
    std::vector<std::string> types;
    for (const CppArgument& a : cpp_arguments(kind, "S")) types.push_back(a.type);
    const std::string list = fmt::format("{}", fmt::join(types, ", "));
    return fmt::format("{}({}) noexcept", s.outputs.size() == 1 ? cpp_matrix_type(s.outputs[0]) : "void", list);
}

std::string cpp_function_type_name(ir::KernelKind kind, bool batch) {
    std::string out;
    bool upper = true;
    for (char c : ir::signature(kind).name) {
        if (c == '_') {
            upper = true;
            continue;
        }
        out += upper ? static_cast<char>(std::toupper(static_cast<unsigned char>(c))) : c;
        upper = false;
    }
    return out + (batch ? "BatchFunction" : "Function");
}

std::string signature(const std::string& head, const std::vector<std::string>& arguments, const std::string& tail) {
    std::string line = head;
    for (std::size_t i = 0; i < arguments.size(); ++i) line += (i ? ", " : "") + arguments[i];
    const std::string one_line = line + tail;
    if (one_line.substr(0, one_line.find('\n')).size() <= line_width) return one_line;
    std::string aligned = head;
    for (std::size_t i = 0; i < arguments.size(); ++i)
        aligned += (i ? fmt::format(",\n{:{}}", "", head.size()) : "") + arguments[i];
    aligned += tail;
    bool fits = true;
    for (std::size_t start = 0, end; start < aligned.size(); start = end + 1) {
        end = aligned.find('\n', start);
        if (end == std::string::npos) end = aligned.size();
        fits = fits && end - start <= line_width;
    }
    if (fits) return aligned;
    // A long head: the arguments go on lines of their own, indented once.
    std::string out = head;
    for (std::size_t i = 0; i < arguments.size(); ++i) out += (i ? ",\n    " : "\n    ") + arguments[i];
    return out + tail;
}

}  // namespace kingen::emit
