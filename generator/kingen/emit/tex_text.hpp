// Text as LaTeX text mode: its special characters escaped, and the few non-ASCII symbols kingen's own prose uses
// (Φ, ω, ×, ·, ≥, ∂, ö) as their LaTeX commands.
#pragma once

#include <string>

namespace kingen::emit {

std::string tex_text(const std::string& text);

}  // namespace kingen::emit
