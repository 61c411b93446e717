// Where the chain walker puts what it computes: a straight-line program, or closed-form expressions.
#pragma once

#include <ginac/ginac.h>

#include <utility>
#include <vector>

namespace kingen::derive {

class Sink {
public:
    virtual ~Sink() = default;
    // An expression standing for `value` that later computations may use as an operand.
    virtual GiNaC::ex bind(const GiNaC::ex& value) = 0;
    // (cos angle, sin angle) for any affine angle.
    virtual std::pair<GiNaC::ex, GiNaC::ex> cos_sin(const GiNaC::ex& angle) = 0;
};

}  // namespace kingen::derive
