#include "kingen/emit/python_stub.hpp"

#include "kingen/emit/banner.hpp"
#include "kingen/emit/cpp_batch.hpp"
#include "kingen/emit/literal.hpp"
#include "kingen/emit/python_api.hpp"

#include <fmt/format.h>

namespace kingen::emit {
namespace {

// `text` as `#` comment lines: each of its lines one, control characters as '?'.
std::string python_comments(const std::string& text) {
    std::string out, line;
    const auto flush = [&] {
        out += line.empty() ? "#\n" : "# " + line + "\n";
        line.clear();
    };
    for (std::size_t i = 0; i < text.size(); ++i) {
        const char c = text[i];
        if (c == '\r' && i + 1 < text.size() && text[i + 1] == '\n') continue;
        if (c == '\n' || c == '\r') flush();
        else line += (static_cast<unsigned char>(c) < 0x20 && c != '\t') || c == 0x7f ? '?' : c;
    }
    flush();
    return python_text(out);
}

// `text` as a triple-quoted Python string, its lines indented: backslashes and quotes escaped, control characters
// other than newlines as \x.
std::string docstring(const std::string& text, const std::string& indent) {
    std::string out = indent + "\"\"\"";
    bool line_start = false;
    for (const char c : python_text(text)) {
        const auto byte = static_cast<unsigned char>(c);
        if (line_start && c != '\n') out += indent;
        line_start = c == '\n';
        if (c == '\\' || c == '"') out += {'\\', c};
        else if (c == '\n') out += c;
        else if ((byte < 0x20 && c != '\t') || byte == 0x7f) out += fmt::format("\\x{:02x}", byte);
        else out += c;
    }
    return out + (line_start ? indent : "") + "\"\"\"\n";
}

constexpr const char* array = "npt.NDArray[np.float64]";

std::string attributes() {
    return fmt::format("dof: int\nconstraint_count: int\njoint_names: Tuple[str, ...]\nlower_limits: {0}\nupper_limits: {0}\n"
                       "velocity_limits: {0}\nmimic_joints: Tuple[Dict[str, Any], ...]\nkernels: List[Dict[str, Any]]\n",
                       array);
}

std::string params(const model::Model& model) {
    std::string members, arguments;
    for (const model::Parameter& p : model.parameters) {
        if (p.fixed) continue;
        members += fmt::format("    {}: float\n", python_name(p.name));
        arguments += fmt::format(", {}: float = {}", python_name(p.name), double_literal(p.value));
    }
    return "\n\nclass Params:\n" + docstring(python_params_docstring(model), "    ") + "\n" + members +
           fmt::format("    def __init__(self{}{}) -> None: ...\n", arguments.empty() ? "" : ", *", arguments);
}

std::string function(const model::Model& model, const ir::Kernel& k, bool batched) {
    const ir::KindSignature& s = ir::signature(k.kind);
    std::vector<std::string> arguments, results;
    for (const std::string& a : python_arguments(k.kind))
        arguments.push_back(a == "p" ? "p: Optional[Params] = None" : a + ": npt.ArrayLike");
    for (std::size_t i = 0; i < s.outputs.size(); ++i) results.emplace_back(array);
    if (s.reports_singular) results.emplace_back("Union[bool, npt.NDArray[np.bool_]]");
    const std::string returns = results.size() == 1 ? results[0] : fmt::format("Tuple[{}]", fmt::join(results, ", "));
    return fmt::format("\n\ndef {}({}) -> {}:\n", k.name(), fmt::join(arguments, ", "), returns) +
           docstring(python_docstring(model, k, batched ? ir::batch_name(k.name()) : ""), "    ") + "    ...\n";
}

std::string ik_function(const model::Model& model, const ik::IkKernel& ik) {
    std::vector<std::string> arguments;
    for (const std::string& a : python_ik_arguments(ik))
        arguments.push_back(a == "p" ? "p: Optional[Params] = None" : a + ": npt.ArrayLike");
    return fmt::format("\n\ndef {}({}) -> Tuple[{}, npt.NDArray[np.bool_]]:\n", ik.kernel.name(),
                       fmt::join(arguments, ", "), array) +
           docstring(python_ik_docstring(model, ik), "    ") + "    ...\n";
}

}  // namespace

std::string python_stub_file(const model::Model& model) { return model.name + ".pyi"; }

std::string python_stub(const model::Model& model, const std::vector<ir::Kernel>& kernels, bool simd,
                        const std::vector<ik::IkKernel>& iks) {
    std::string out = python_comments(generated_by(model));
    if (!model.description.empty()) out += python_comments(model.description);
    out += docstring(python_module_docstring(model), "");
    out += "\nfrom typing import Any, Dict, List, Optional, Tuple, Union\n\nimport numpy as np\nimport numpy.typing as npt\n\n";
    out += attributes() + params(model);
    for (const ir::Kernel& k : kernels) out += function(model, k, simd && batchable(model, k));
    for (const ik::IkKernel& ik : iks) out += ik_function(model, ik);
    return out;
}

}  // namespace kingen::emit
