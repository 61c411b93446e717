// Lays out symbolic matrices for `kingen print`: aligned text grids (entry lists when too wide), or LaTeX bmatrix.
#pragma once

#include <ginac/ginac.h>

#include <string>

namespace kingen::emit {

enum class Format { text, latex };

// `title` is e.g. H_world^load (text) or H_{\mathrm{world}}^{\mathrm{load}} (LaTeX), chosen by the caller.
std::string format_matrix(const std::string& title, const GiNaC::matrix& m, Format format);

}  // namespace kingen::emit
