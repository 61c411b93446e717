// The axis structure of a chain cut for IK, decided exactly: which consecutive joint axes are parallel or meet,
// and which three meet at one point (a spherical wrist or shoulder) or are parallel (a planar sub-chain).
#pragma once

#include "kingen/ik/chain.hpp"
#include "kingen/model/model.hpp"

#include <string>
#include <vector>

namespace kingen::ik {

struct AxisRelation {
    enum class Kind { parallel, meeting };
    Kind kind = Kind::parallel;
    int first = 0, count = 2;  // Chain::unknowns first … first + count − 1, revolute
};

// Triples of consecutive revolute axes, then pairs, each in the order of their first joint; each relation once.
std::vector<AxisRelation> axis_structure(const Chain& chain);

// "axes of q2, q3, q4 are parallel; axes of q4, q5, q6 meet at one point", or "no consecutive axes are parallel or
// meet" (pairs that a triple covers are left out).
std::string describe_structure(const model::Model& model, const Chain& chain);

}  // namespace kingen::ik
