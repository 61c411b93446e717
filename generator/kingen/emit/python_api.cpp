#include "kingen/emit/python_api.hpp"

#include "kingen/emit/ik_comment.hpp"
#include "kingen/error.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>

namespace kingen::emit {
namespace {

// Python 3's keywords; those that are C++ keywords too never reach here, but the list is Python's own.
constexpr std::array<const char*, 35> keywords = {
    "False", "None",   "True",    "and",      "as",   "assert", "async", "await",  "break",
    "class", "continue", "def",   "del",      "elif", "else",   "except", "finally", "for",
    "from",  "global", "if",      "import",   "in",   "is",     "lambda", "nonlocal", "not",
    "or",    "pass",   "raise",   "return",   "try",  "while",  "with",  "yield"};

bool is_keyword(const std::string& name) {
    return std::find(keywords.begin(), keywords.end(), name) != keywords.end();
}

// The length of the UTF-8 sequence at `at`, or 0 where none starts there (RFC 3629: no overlong forms, no
// surrogates, nothing past U+10FFFF).
std::size_t sequence_length(const std::string& text, std::size_t at) {
    const auto byte = [&](std::size_t i) { return static_cast<unsigned char>(text[i]); };
    const unsigned char lead = byte(at);
    if (lead < 0x80) return 1;
    const std::size_t length = lead >= 0xc2 && lead <= 0xdf ? 2 : lead >= 0xe0 && lead <= 0xef ? 3 : lead >= 0xf0 && lead <= 0xf4 ? 4 : 0;
    if (length == 0 || at + length > text.size()) return 0;
    for (std::size_t i = 1; i < length; ++i)
        if ((byte(at + i) & 0xc0) != 0x80) return 0;
    const unsigned char second = byte(at + 1);
    if ((lead == 0xe0 && second < 0xa0) || (lead == 0xed && second > 0x9f) || (lead == 0xf0 && second < 0x90) ||
        (lead == 0xf4 && second > 0x8f))
        return 0;
    return length;
}

// Each line of `text` broken at spaces to at most `width` columns, as PEP 257 would have a docstring.
std::string wrapped(const std::string& text, std::size_t width = 79) {
    std::string out;
    for (std::size_t start = 0; start <= text.size();) {
        std::size_t end = text.find('\n', start);
        if (end == std::string::npos) end = text.size();
        std::string line = text.substr(start, end - start);
        while (line.size() > width) {
            const std::size_t at = line.rfind(' ', width);
            if (at == std::string::npos || at == 0) break;
            out += line.substr(0, at) + "\n";
            line = line.substr(at + 1);
        }
        out += line + (end < text.size() ? "\n" : "");
        start = end + 1;
    }
    return out;
}

std::string joined(const std::vector<std::string>& items, const char* last) {
    std::string out;
    for (std::size_t i = 0; i < items.size(); ++i) out += (i == 0 ? "" : i + 1 == items.size() ? last : ", ") + items[i];
    return out;
}

}  // namespace

void check_python_names(const model::Model& model) {
    if (is_keyword(model.name))
        throw Error(fmt::format("--lang python: the module would be named '{}', a Python keyword, which no import "
                                "statement can name; name it otherwise with --name",
                                model.name));
    if (model.name == "pybind11" || model.name == "kingen_python")
        throw Error(fmt::format("--lang python: '{}' is a namespace the Python binding uses; name the module otherwise "
                                "with --name",
                                model.name));
    for (std::size_t i = 0; i < model.parameters.size(); ++i)
        for (std::size_t j = 0; j < i; ++j)
            if (!model.parameters[i].fixed && !model.parameters[j].fixed &&
                python_name(model.parameters[i].name) == python_name(model.parameters[j].name))
                throw Error(fmt::format("--lang python: the parameters '{}' and '{}' would both be Params.{}",
                                        model.parameters[j].name, model.parameters[i].name,
                                        python_name(model.parameters[i].name)));
}

// `self` too: the stub's Params.__init__ takes it first.
std::string python_name(const std::string& identifier) {
    return is_keyword(identifier) || identifier == "self" ? identifier + "_" : identifier;
}

std::string python_text(const std::string& text) {
    std::string out;
    for (std::size_t at = 0; at < text.size();) {
        const std::size_t length = sequence_length(text, at);
        out += length == 0 ? std::string("?") : text.substr(at, length);
        at += std::max<std::size_t>(length, 1);
    }
    return out;
}

std::vector<int> python_shape(const model::Model& model, const ir::OutputSignature& o) {
    const int rows = ir::size_of(o.rows, model.dof(), model.constraint_count());
    const bool vector = o.cols.of == ir::Extent::Of::number && o.cols.number == 1;
    if (vector) return {rows};
    return {rows, ir::size_of(o.cols, model.dof(), model.constraint_count())};
}

std::string shape_text(const std::vector<int>& shape, bool batched) {
    std::vector<std::string> extents;
    if (batched) extents.push_back("N");
    for (int n : shape) extents.push_back(std::to_string(n));
    return extents.size() == 1 ? "(" + extents[0] + ",)" : fmt::format("({})", fmt::join(extents, ", "));
}

std::vector<std::string> python_arguments(ir::KernelKind kind) {
    std::vector<std::string> out;
    for (ir::Input input : ir::signature(kind).inputs) out.push_back(input == ir::Input::q ? "q" : "qd");
    out.push_back("p");
    return out;
}

std::vector<std::string> python_results(ir::KernelKind kind) {
    const ir::KindSignature& s = ir::signature(kind);
    std::vector<std::string> out;
    for (const ir::OutputSignature& o : s.outputs) out.emplace_back(o.name);
    if (s.reports_singular) out.push_back(python_singular);
    return out;
}

std::string python_docstring(const model::Model& model, const ir::Kernel& k, const std::string& batch) {
    const ir::KindSignature& s = ir::signature(k.kind);
    const std::vector<std::string> arguments = python_arguments(k.kind), results = python_results(k.kind);
    const std::string joints = shape_text({model.dof()}, false), many = shape_text({model.dof()}, true);
    std::string out = fmt::format("{}({}=None) -> {}\n\n{}.\n\n", k.name(), fmt::join(arguments, ", "),
                                  results.size() == 1 ? results[0] : fmt::format("({})", fmt::join(results, ", ")),
                                  python_text(k.summary));
    out += fmt::format("q: joint positions, {} for one configuration or {} for N.\n", joints, many);
    if (k.takes_velocity()) out += "qd: joint velocities, of q's shape.\n";
    out += fmt::format("p: a {}.Params; None for the spec's values.\n", model.name);
    std::vector<std::string> one, each;
    for (const ir::OutputSignature& o : s.outputs) {
        one.push_back(fmt::format("{} {}", o.name, shape_text(python_shape(model, o), false)));
        each.push_back(fmt::format("{} {}", o.name, shape_text(python_shape(model, o), true)));
    }
    if (s.reports_singular) {
        one.push_back(fmt::format("{}, a bool: True at a singularity of the parametrisation", python_singular));
        each.push_back(fmt::format("{} (N,) of bool", python_singular));
    }
    out += fmt::format("Returns {}.\nFor N configurations: {}, ", joined(one, " and "), joined(each, " and "));
    out += batch.empty() ? "each computed in turn in C++ without the GIL."
                         : "computed SIMD across configurations as " + batch + " computes them, without the GIL.";
    return wrapped(out);
}

std::vector<std::string> python_ik_arguments(const ik::IkKernel& ik) {
    std::vector<std::string> out{python_pose_argument};
    if (!ik.free.empty()) out.emplace_back(python_free_argument);
    out.emplace_back("p");
    return out;
}

std::string python_ik_docstring(const model::Model& model, const ik::IkKernel& ik) {
    const ir::Kernel& k = ik.kernel;
    std::string out = fmt::format("{}({}=None) -> ({}, {})\n\n", k.name(), fmt::join(python_ik_arguments(ik), ", "),
                                  python_solutions, python_singular);
    const std::string comment =
        ik_comment(model, ik, fmt::format("Returns them all as the rows of {}", python_solutions), "");
    out += python_text(comment.substr(0, comment.find('\n'))) + "\n\n";
    out += fmt::format("{}: the pose, (4, 4); only the entries named above are read.\n", python_pose_argument);
    if (!ik.free.empty()) {
        std::vector<std::string> names;
        for (int j : ik.free) names.push_back(python_text(model.joints[j].name));
        out += fmt::format("{}: the value of {}, {}.\n", python_free_argument, joined(names, " and "),
                           shape_text({int(ik.free.size())}, false));
    }
    out += fmt::format("p: a {}.Params; None for the spec's values.\n", model.name);
    out += fmt::format("Returns {0} (n, {1}), the n solutions (at most {2}; none where H is out of reach), and "
                       "{3} (n,) of bool: True where the pose left an angle free and it was set by convention. One "
                       "pose per call: the number of solutions differs from pose to pose.",
                       python_solutions, model.dof(), ik.max_solutions, python_singular);
    return wrapped(out);
}

std::string python_params_docstring(const model::Model& model) {
    std::vector<std::string> members;
    for (const model::Parameter& p : model.parameters)
        if (!p.fixed) members.push_back(python_name(p.name) + "=...");
    if (members.empty()) return fmt::format("The spec's parameters: none that the spec does not fix, so {}.Params() is all.", model.name);
    return wrapped(fmt::format("The spec's parameters, by name, each defaulting to the spec's value: {}.Params({}).",
                               model.name, fmt::join(members, ", ")));
}

std::string python_module_docstring(const model::Model& model) {
    const std::string joints = shape_text({model.dof()}, false), many = shape_text({model.dof()}, true);
    std::string out = model.description.empty() ? "" : wrapped(python_text(model.description)) + "\n\n";
    return out + wrapped(fmt::format(
                     "The kinematics of {0} generated by kingen, for NumPy: every kernel takes q of shape {1}, or {2} "
                     "for N configurations at once, and returns float64 arrays. q (and qd) may be anything NumPy casts "
                     "to float64 safely (lists, integers, float32), and is copied unless a C-contiguous float64 array; "
                     "anything else raises TypeError, another shape ValueError.{3} {0}.kernels describes every kernel.",
                     model.name, joints, many,
                     model.iks.empty() ? "" : " The inverse kinematics kernels (ik_<frame>) take a pose H of shape "
                                              "(4, 4) instead, and return every solution."));
}

}  // namespace kingen::emit
