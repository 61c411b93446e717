// Lays out symbolic matrices for `kingen print` and `kingen report`: aligned text grids (entry lists when too wide),
// LaTeX bmatrix, or a MathML table in brackets.
#pragma once

#include <ginac/ginac.h>

#include <string>

namespace kingen::emit {

enum class Format { text, latex, mathml };

// `title` is e.g. H_world^load (text), H_{\mathrm{world}}^{\mathrm{load}} (LaTeX) or MathML markup, chosen by the
// caller; MathML is the content of a <math> element.
std::string format_matrix(const std::string& title, const GiNaC::matrix& m, Format format);

}  // namespace kingen::emit
