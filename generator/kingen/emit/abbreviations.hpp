// The lecture's short names for cosines and sines of joint angles: c_phi1, s_phi12 (text), c_{\varphi_{1}} (LaTeX).
#pragma once

#include <ginac/ginac.h>

#include <string>
#include <vector>

namespace kingen::emit {

struct Abbreviations {
    GiNaC::exmap symbols;                 // cos(phi1) -> c_phi1, ...: substitute before printing
    std::vector<GiNaC::ex> functions;     // the abbreviated functions, in stable order
};

// Names every cos/sin in `expressions`: phi1 + phi2 -> c_phi12, alpha + beta -> c_alpha_beta.
Abbreviations abbreviate(const std::vector<GiNaC::ex>& expressions);

// "c_phi1 = cos(phi1)" lines, or the LaTeX equivalent.
std::vector<std::string> legend(const Abbreviations& abbreviations, bool tex);

}  // namespace kingen::emit
