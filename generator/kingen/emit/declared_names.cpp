// The names a generated header declares, from the functions the emitters name them with, and their check.
#include "kingen/emit/declared_names.hpp"

#include "kingen/diagnostics.hpp"
#include "kingen/emit/c_function.hpp"
#include "kingen/emit/cpp_batch.hpp"
#include "kingen/emit/cpp_types.hpp"
#include "kingen/emit/table_names.hpp"

#include <fmt/format.h>

#include <map>
#include <stdexcept>

namespace kingen::emit {
namespace {

std::optional<NameOrigin> origin(const model::Model& model, const ir::Kernel& k) {
    const std::optional<model::Target> t = k.target.empty() ? std::nullopt : model.find_target(k.target);
    if (!t) return std::nullopt;
    if (t->kind == model::Target::Kind::frame) return NameOrigin{"frame", k.target, model.frames[t->index].where};
    return NameOrigin{"point", k.target, model.points[t->index].where};
}

std::string kernel_meaning(const ir::Kernel& k, const std::optional<NameOrigin>& from) {
    const std::string kind(ir::signature(k.kind).name);
    return from ? fmt::format("the {} kernel of {} '{}'", kind, from->what, from->name) : fmt::format("the {} kernel", kind);
}

// Whether the header declares any name twice: the first pair found, the blamed one first.
void check(const std::vector<DeclaredName>& names) {
    std::map<std::string, const DeclaredName*> seen;
    for (const DeclaredName& n : names) {
        const auto [first, fresh] = seen.emplace(n.name, &n);
        if (fresh) continue;
        const DeclaredName* a = first->second;
        const DeclaredName* b = &n;
        if (!a->from && !b->from) throw std::logic_error("kingen declares " + n.name + " twice in a generated header");
        // Blame the name with an origin; of two, the longer one (`x_batch` next to `x`), else the later one.
        const bool blame_a = !b->from || (a->from && a->from->name.size() > b->from->name.size());
        const DeclaredName& blamed = blame_a ? *a : *b;
        const DeclaredName& other = blame_a ? *b : *a;
        throw Error(blamed.from->where, Diagnostic::name_collision, blamed.from->what, blamed.from->name, blamed.name, other.meaning,
                    blamed.from->what);
    }
}

}  // namespace

std::vector<DeclaredName> declared_names(const model::Model& model, const std::vector<ir::Kernel>& kernels,
                                         HeaderLanguage language) {
    const bool c = language == HeaderLanguage::c, simd = language == HeaderLanguage::cpp_simd;
    const auto named = [&](const std::string& name) { return c ? c_name(model, name) : name; };
    std::vector<DeclaredName> out;
    const auto header = [&](const std::string& name, const char* what) {
        out.push_back({name, fmt::format("{} of the generated header", what), std::nullopt});
    };
    for (const ir::Kernel& k : kernels) {
        const std::optional<NameOrigin> from = origin(model, k);
        out.push_back({named(k.name()), kernel_meaning(k, from), from});
        if (simd && batchable(model, k))
            out.push_back({ir::batch_name(k.name()), "the _batch function of " + kernel_meaning(k, from), from});
    }
    for (const model::IkOutput& ik : model.iks) {
        const model::Frame& frame = model.frames[ik.frame];
        const std::string kernel = ir::kernel_name(ir::KernelKind::inverse_kinematics, frame.name);
        const NameOrigin from{"frame", frame.name, ik.where};
        const std::string meaning = fmt::format("the closed-form IK kernel of frame '{}'", frame.name);
        out.push_back({named(kernel), meaning, from});
        for (const std::string& constant : {ik_branches_name(kernel), ik_max_solutions_name(kernel)})
            out.push_back({c ? c_macro(model, constant) : constant, "a constant of " + meaning, from});
    }
    if (!model.iks.empty()) {
        header(c ? c_name(model, c_ik_flags_type) : cpp_ik_flags_type, "a type");
        if (c)
            for (const char* function : {c_collect_ik, c_ik_atan2, c_ik_principal, c_ik_fit_into})
                header(c_name(model, function), "a function");
    }
    if (c) {
        header(c_name(model, c_kind_enum), "a type");
        for (ir::KernelKind kind : ir::all_kinds) header(c_name(model, c_kind_constant(kind)), "an enumerator");
        header(c_name(model, c_output_type), "a type");
        header(c_name(model, c_info_type), "a type");
        header(c_kernel_count(model), "a macro");
        header(c_name(model, kernels_table), "a table");
    } else {
        header(cpp_kind_enum, "a type");
        header(cpp_output_type, "a type");
        header(cpp_info_type, "a type");
        header(kernels_table, "a table");
        header(cpp_entry_type, "a type");
    }
    for (ir::KernelKind kind : ir::all_kinds) {
        if (c) {
            header(c_name(model, c_function_type(kind)), "a type");
            header(c_name(model, c_entry_type(kind)), "a type");
            header(c_kernel_count(model, kind), "a macro");
            // C has no empty arrays: a kind without kernels has no table.
            if (!ir::of_kind(kernels, kind).empty()) header(c_name(model, ir::table_name(kind)), "a table");
            continue;
        }
        header(cpp_function_type_name(kind), "a type");
        header(ir::table_name(kind), "a table");
        if (simd && batchable_kind(kind)) {
            header(cpp_function_type_name(kind, true), "a type");
            header(ir::table_name(kind, true), "a table");
        }
    }
    return out;
}

void check_declared_names(const model::Model& model, const std::vector<ir::Kernel>& kernels, HeaderLanguage language) {
    check(declared_names(model, kernels, language));
}

}  // namespace kingen::emit
