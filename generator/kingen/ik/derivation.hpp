// An IK derivation: the chain's joints solved one at a time, each from equations in it alone (the others solved
// before), matched to a pattern of the slides' atan2 toolbox ("Winkelberechnung mit ATAN2").
#pragma once

#include "kingen/ik/chain.hpp"
#include "kingen/ik/equations.hpp"

#include <ginac/ginac.h>

#include <string>
#include <vector>

namespace kingen::ik {

enum class Pattern {
    // a_i c + b_i s = d_i, i = 1 … m ≥ 2, a group's rows (det ≠ 0): θ = atan2(A Q − B P, C P − B Q) from the normal
    // equations, A = Σ a², B = Σ ab, C = Σ b², P = Σ ad, Q = Σ bd, det = AC − B² ≥ 0; for m = 2 the slides'
    // a cos θ − b sin θ = c, a sin θ + b cos θ = d and Cramer's rule; one
    cos_sin_pair,
    cos_sin,              // a c + b s = d: θ = atan2(b, a) ± atan2(√(a² + b² − d²), d); two
    cos_and_sin_squared,  // a c = d and s² = y: θ = atan2(±√y, d/a); two
    sin_and_cos_squared,  // b s = d and c² = y: θ = atan2(d/b, ±√y); two
    linear,               // a x = d (a prismatic joint); one
    // a_i x = d_i, i = 1 … m ≥ 2, a group's rows (Σ a² ≠ 0): x = Σ a d / Σ a² from the normal equations, well
    // conditioned wherever the group's vector a is not 0 (a prismatic joint); one
    linear_group,
    quadratic,            // a x² + b x = d; two
};

const char* describe(Pattern p);  // "a cos θ + b sin θ = d", for the printed derivation

// GiNaC's expression tree's nodes: the size the search ranks coefficients by, and `print --ik` bounds them by.
int expression_size(const GiNaC::ex& e);

// a c + b s = d, or a x = d, or a x² + b x = d: an equation's coefficients, in H's entries, the parameters and
// the earlier steps' cos, sin (or x).
struct Coefficients {
    GiNaC::ex a, b, d;
};

struct Step {
    int unknown = 0;  // into Chain::unknowns
    Pattern pattern = Pattern::cos_sin;
    std::vector<Coefficients> equations;  // several for cos_sin_pair and linear_group, else one
    GiNaC::ex y;                          // sin² or cos² (the squared patterns)
    int dimension = 0;                    // of the equations, in lengths
    std::vector<std::string> origins;     // the equations used

    int solutions() const;
};

struct Derivation {
    Chain chain;
    std::vector<Step> steps;  // one per unknown, in the order solved

    int branches() const;  // the product of the steps' solutions
    bool reads_rotation = false;  // whether H's rotation entries enter
};

// Derives the IK of `frame` with the joints `free` as inputs. Throws kingen::Error at `where` (the spec's
// `ik:` entry) when some joint has no equation in it alone, naming the joints solved and those left.
Derivation derive_ik(const model::Model& model, int frame, const std::vector<int>& free, const Location& where);

}  // namespace kingen::ik
