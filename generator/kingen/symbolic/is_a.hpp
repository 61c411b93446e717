// GiNaC::is_a for the node tests kingen makes on every step of every kernel: GiNaC's is_a is a dynamic_cast,
// and each failed one compares type names with strcmp (GiNaC's classes live in its shared library). A sum,
// product, power or number has no subclass, so its registered class info, one pointer, says it.
#pragma once

#include <ginac/ginac.h>

#include <type_traits>

namespace kingen::symbolic {

// Whether e is of class T itself, not of a subclass.
template <class T>
bool is_exactly(const GiNaC::ex& e) {
    return &GiNaC::ex_to<GiNaC::basic>(e).get_class_info() == &T::get_class_info_static();
}

template <class T>
bool is_a(const GiNaC::ex& e) {
    static_assert(std::is_same_v<T, GiNaC::add> || std::is_same_v<T, GiNaC::mul> || std::is_same_v<T, GiNaC::power> ||
                      std::is_same_v<T, GiNaC::numeric>,
                  "only for classes without subclasses; use GiNaC::is_a");
    return is_exactly<T>(e);
}

}  // namespace kingen::symbolic
