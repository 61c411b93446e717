#include "kingen/emit/joint_table.hpp"

#include "kingen/emit/literal.hpp"

#include <fmt/format.h>

namespace kingen::emit {

const char* const joint_names_note =
    "The joints' names as the spec writes them, or as the robot description it was imported from does.";
const char* const limits_note =
    "Joint limits from the spec (at the spec's parameter values), position and |velocity|; infinite where it gives none.";
const char* const mimic_note =
    "Mimic joints (URDF <mimic>), not degrees of freedom: each stands at multiplier * q[master] + offset.";

JointTable joint_table(const model::Model& model, const std::string& infinity) {
    JointTable t;
    const GiNaC::exmap defaults = model.parameter_values();
    const auto literal = [&](const GiNaC::ex& e) { return double_literal(e.subs(defaults)); };
    const auto append = [](std::string& list, const std::string& item) { list += (list.empty() ? "" : ", ") + item; };
    for (int i = 0; i < model.dof(); ++i) {
        const model::Joint& j = model.joints[i];
        append(t.meaning, fmt::format("q[{}] = {}", i, j.name));
        append(t.names, string_literal(j.original_name));
        append(t.lower, j.limits ? literal(j.limits->first) : "-" + infinity);
        append(t.upper, j.limits ? literal(j.limits->second) : infinity);
        append(t.velocity, j.velocity_limit ? literal(*j.velocity_limit) : infinity);
    }
    for (const model::Mimic& m : model.mimics)
        t.mimics.push_back(fmt::format("{}, {}, {}, {}", string_literal(m.original_name), m.master, literal(m.multiplier),
                                       literal(m.offset)));
    return t;
}

}  // namespace kingen::emit
