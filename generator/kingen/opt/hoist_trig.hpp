// Trig hoisting: the sin/cos steps whose angles need no other sin/cos move to the front of their kernel, after
// only the steps their angles need.
#pragma once

#include "kingen/ir/kernel.hpp"

namespace kingen::opt {

// The System V ABI saves no floating-point register across a call, so each value live across a sin/cos call is
// spilled and reloaded; with the calls first, the arithmetic after them runs in registers. The calls then also
// form one contiguous run, which the emitter can hand to a vector sincos at once. A sin/cos of an angle computed
// from other sines or cosines stays where it is (the chain walker's angles are affine in joints and parameters,
// so its kernels have none). Steps keep their relative order within each group.
ir::Kernel hoist_trig(ir::Kernel kernel);

}  // namespace kingen::opt
