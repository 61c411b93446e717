#include "kingen/ir/kernel.hpp"

#include <algorithm>
#include <stdexcept>

namespace kingen::ir {

bool Kernel::takes_velocity() const {
    const std::vector<Input>& inputs = signature(kind).inputs;
    return std::find(inputs.begin(), inputs.end(), Input::qd) != inputs.end();
}

Output make_output(KernelKind kind, std::size_t index, int dof, int constraints, std::vector<GiNaC::ex> entries) {
    const OutputSignature& s = signature(kind).outputs.at(index);
    Output out{std::string(s.name), size_of(s.rows, dof, constraints), size_of(s.cols, dof, constraints), std::move(entries)};
    if (out.entries.size() != static_cast<std::size_t>(out.rows * out.cols))
        throw std::logic_error("kernel output " + out.name + ": entries do not match its shape");
    return out;
}

std::vector<const Kernel*> of_kind(const std::vector<Kernel>& kernels, KernelKind kind) {
    std::vector<const Kernel*> out;
    for (const Kernel& k : kernels)
        if (k.kind == kind) out.push_back(&k);
    return out;
}

const GiNaC::symbol& precision() {
    static const GiNaC::symbol eps("eps");
    return eps;
}

}  // namespace kingen::ir
