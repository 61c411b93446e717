// The target-neutral part of writing a kernel: its steps as declarations in a language's syntax, and the
// leading run of sin/cos steps (hoist_trig puts them first) that --simd computes in one vector call.
#pragma once

#include "kingen/ir/kernel.hpp"

#include <functional>
#include <string>
#include <vector>

namespace kingen::emit {

// What a target language says about a body: how a temporary is declared and how an expression reads.
struct Language {
    std::function<std::string(const std::string& name, const std::string& value)> declare;  // one line
    std::function<std::string(const GiNaC::ex& value)> print;
    std::function<std::string(const GiNaC::symbol& temporary)> name;
};

// Steps [first, last) as declarations, wrapped to the line width.
std::string declarations(std::vector<ir::Step>::const_iterator first, std::vector<ir::Step>::const_iterator last,
                         const Language& language);

// The leading sin/cos steps: from the first of them to the first step that is not one, or whose angle needs
// one of the run's values.
struct TrigRun {
    std::vector<ir::Step>::const_iterator first, last;
};
TrigRun leading_trig_run(const std::vector<ir::Step>& steps);

}  // namespace kingen::emit
