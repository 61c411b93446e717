// Closure constraints of closed kinematic loops: Φ(q) row by row (definition in rt::Loop), on any sink.
#pragma once

#include "kingen/derive/sink.hpp"
#include "kingen/model/model.hpp"

#include <vector>

namespace kingen::derive {

// The rows of one loop: position differences in the `to` frame (or world), then the quaternion vector part
// sin(θ/2)·u of the relative rotation for rx, ry, rz, each in the order the spec lists them.
std::vector<GiNaC::ex> closure(Sink& sink, const model::Model& model, const model::Loop& loop);

// All loops' rows stacked.
std::vector<GiNaC::ex> closures(Sink& sink, const model::Model& model);

}  // namespace kingen::derive
