// Geometric Jacobians and J̇·q̇ from the walker's world-frame events (formula collection 5.4):
// revolute z × (p − o) and z, prismatic z and 0, summed over every motion a joint drives.
#pragma once

#include "kingen/derive/chain_walker.hpp"

#include <vector>

namespace kingen::derive {

struct Jacobian {
    Vec3 position;                    // the end point, as the sum of all increments
    std::vector<Vec3> linear, angular;  // column per joint: J_v and J_ω
};

// Lever arms p − o are suffix sums of the increments, accumulated from the tip backwards.
Jacobian geometric_jacobian(Sink& sink, const std::vector<Event>& events, int dof);

// J̇(q, q̇)·q̇ = [a; α]: the velocity-product terms of the end point's acceleration and of the angular
// acceleration, by a forward recursion over the events. `qd` are the joint velocity symbols.
std::array<GiNaC::ex, 6> jacobian_dot_qdot(Sink& sink, const std::vector<Event>& events,
                                           const std::vector<GiNaC::symbol>& qd);

}  // namespace kingen::derive
