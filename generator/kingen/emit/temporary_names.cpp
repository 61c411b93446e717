#include "kingen/emit/temporary_names.hpp"

#include "kingen/emit/abbreviations.hpp"
#include "kingen/model/names.hpp"
#include "kingen/symbolic/trig_call.hpp"

#include <set>

namespace kingen::emit {

SymbolNames temporary_names(const ir::Kernel& kernel) {
    std::vector<GiNaC::ex> trig;
    for (const ir::Step& s : kernel.steps)
        if (symbolic::is_trig(s.rhs)) trig.push_back(s.rhs);
    const Abbreviations lecture = abbreviate(trig);
    SymbolNames names;
    std::set<std::string> taken;
    // An angle that does not abbreviate to an identifier (q1 - q2) gets a numbered name, c_angle1 and s_angle1,
    // that cannot be read as the cosine of a joint q1.
    std::map<GiNaC::ex, int, GiNaC::ex_is_less> numbered_angles;
    int temporaries = 0;
    for (const ir::Step& s : kernel.steps) {
        std::string name;
        if (symbolic::is_trig(s.rhs)) {
            name = GiNaC::ex_to<GiNaC::symbol>(lecture.symbols.at(s.rhs)).get_name();
            if (!model::is_valid_name(name) || taken.count(name)) {
                const auto angle = numbered_angles.emplace(s.rhs.op(0), static_cast<int>(numbered_angles.size()) + 1).first;
                name = (symbolic::is_cos(s.rhs) ? "c_angle" : "s_angle") + std::to_string(angle->second);
            }
        } else {
            name = "t" + std::to_string(++temporaries);
        }
        taken.insert(name);
        names[s.lhs] = name;
    }
    return names;
}

}  // namespace kingen::emit
