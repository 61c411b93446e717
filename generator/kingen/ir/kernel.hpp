// A kernel: one generated function as a straight-line program, its kind and target, and the matrices it
// computes. derive builds kernels, opt rewrites them, emit writes them in a target language.
#pragma once

#include "kingen/ir/kernel_kind.hpp"
#include "kingen/ir/step.hpp"

#include <optional>
#include <string>
#include <vector>

namespace kingen::ir {

// A matrix the kernel computes, named and sized as its kind's signature says.
struct Output {
    std::string name;
    int rows = 0, cols = 0;
    std::vector<GiNaC::ex> entries;  // row-major; each a constant or an operand
};

// Another kernel whose result a kernel starts from: a deep frame's pose kernel starts from its parent's pose
// (derive::straight_line_depth), so that a long chain's header grows linearly, not quadratically, with its length.
struct Base {
    KernelKind kind = KernelKind::pose;
    std::string target;                 // the called kernel's frame
    std::vector<GiNaC::symbol> entries; // its result's entries, row-major: what the steps read

    std::string name() const { return kernel_name(kind, target); }
};

struct Kernel {
    KernelKind kind = KernelKind::pose;
    std::string target;            // the frame or point; empty for the loop kernels
    std::string variant;           // an orientation kernel's parametrisation ("zyz"), else empty
    std::string summary;           // what it computes, for the comment above it
    std::vector<Step> steps;
    std::vector<Output> outputs;   // in the order of signature(kind).outputs
    GiNaC::ex flag;                // a relational reported through `bool* singular` (orientations), or empty
    std::optional<Base> base;      // the kernel called first, if any

    std::string name() const { return kernel_name(kind, target, variant); }
    bool takes_velocity() const;
};

// Output `index` of a kernel of `kind` for a chain with `dof` joints and `constraints` closure rows.
Output make_output(KernelKind kind, std::size_t index, int dof, int constraints, std::vector<GiNaC::ex> entries);

// The kernels of `kind` among `kernels`, in order.
std::vector<const Kernel*> of_kind(const std::vector<Kernel>& kernels, KernelKind kind);

// The symbol for the working precision of the scalar type in guarded formulas (Eigen's dummy_precision).
const GiNaC::symbol& precision();

}  // namespace kingen::ir
