// Fresh temporary names for passes that add steps: u0, u1, ... that no step of the kernel uses yet.
#pragma once

#include "kingen/ir/kernel.hpp"
#include "kingen/symbolic/temporary.hpp"

#include <set>
#include <string>

namespace kingen::opt {

class FreshNames {
public:
    explicit FreshNames(const ir::Kernel& k) {
        for (const ir::Step& s : k.steps) used_.insert(s.lhs.get_name());
    }
    GiNaC::symbol next() {
        for (;;) {
            std::string name = "u" + std::to_string(count_++);
            if (used_.insert(name).second) return symbolic::make_temporary(name);
        }
    }

private:
    std::set<std::string> used_;
    int count_ = 0;
};

}  // namespace kingen::opt
