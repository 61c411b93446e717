// A canvas as a TikZ picture (for the LaTeX report), scaled to a fraction of the line width.
#pragma once

#include "kingen/draw/canvas.hpp"

#include <string>

namespace kingen::draw {

// \begin{tikzpicture}...\end{tikzpicture}, `width` of \linewidth wide (needs \usepackage{tikz}).
std::string to_tikz(const Canvas& canvas, double width = 0.9);

}  // namespace kingen::draw
