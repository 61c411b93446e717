// Factor sharing: k·(x·y) and k·(x·z), each product used only there, become u = k·x, u·y and u·z.
#pragma once

#include "kingen/ir/kernel.hpp"

namespace kingen::opt {

// The chain walker scales a world axis (x·y: a column of a rotation product) by a link length k. Where the axis
// itself is needed nowhere else, the length can scale the shared factor once instead, which saves a
// multiplication per further axis entry (the UR5's -0.425·c1 for c0·c1 and s0·c1). Only numbers k are shared, in
// the order of the steps; what becomes dead is left to remove_dead_code.
ir::Kernel share_factors(ir::Kernel kernel);

}  // namespace kingen::opt
