// A joint's glyph where its motion acts: a revolute joint an arc arrow about its axis (the right-hand sense of
// positive motion), a prismatic joint a double arrow along it; the axis itself a thin line through the origin.
#pragma once

#include "kingen/draw/canvas.hpp"
#include "kingen/draw/layout.hpp"
#include "kingen/draw/scene.hpp"

namespace kingen::draw {

// A group <g class="joint revolute|prismatic">.
void joint_glyph(Canvas& canvas, const Layout& layout, const JointAxis& joint);

}  // namespace kingen::draw
