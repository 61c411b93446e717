// The entry and angle symbols of orientations.
#include "kingen/emit/rotation_symbols.hpp"

namespace kingen::emit {

GiNaC::matrix rotation_entries() {
    GiNaC::matrix R(3, 3);
    for (unsigned i = 0; i < 3; ++i)
        for (unsigned j = 0; j < 3; ++j)
            R(i, j) = GiNaC::symbol("R" + std::to_string(i + 1) + std::to_string(j + 1),
                                    "R_{" + std::to_string(i + 1) + std::to_string(j + 1) + "}");
    return R;
}

GiNaC::symbol angle_symbol(const std::string& n) {
    return GiNaC::symbol(n, n == "phi" ? "\\varphi" : (n == "theta" || n == "psi" ? "\\" + n : n));
}

}  // namespace kingen::emit
