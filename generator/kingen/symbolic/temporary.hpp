// The symbols kingen makes for its temporaries, told apart from a user's symbol of the same name (a parameter s0).
#pragma once

#include <ginac/ginac.h>

#include <string>
#include <unordered_set>

namespace kingen::symbolic {

// GiNaC's serial number of a symbol: unique, and given in creation order, so the same in every run on one input
// (unlike its hash and address).
inline unsigned serial(const GiNaC::symbol& s) {
    // symbol::serial is protected; a pointer to it may be formed through a derived class.
    struct Access : GiNaC::symbol {
        static unsigned of(const GiNaC::symbol& s) { return s.*(&Access::serial); }
    };
    return Access::of(s);
}

namespace detail {
inline std::unordered_set<unsigned>& temporary_serials() {
    static std::unordered_set<unsigned> serials;
    return serials;
}
}  // namespace detail

// A new symbol that is_temporary knows as kingen's own for the rest of the run.
inline GiNaC::symbol make_temporary(const std::string& name) {
    GiNaC::symbol s(name);
    detail::temporary_serials().insert(serial(s));
    return s;
}

inline bool is_temporary(const GiNaC::symbol& s) { return detail::temporary_serials().count(serial(s)) != 0; }

}  // namespace kingen::symbolic
