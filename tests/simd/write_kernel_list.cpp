// Build-time helper of the simd tests: `write_kernel_list SPEC OUT NAME` writes OUT, a header that calls every
// kernel of NAME.hpp and of NAME_simd.hpp (generated from SPEC without and with --simd) and every _batch function,
// all with their outputs stacked in one column (the scalar kernels for any scalar type, for a long double
// reference). Only the model knows every kernel's name and signature.
#include "kingen/derive/kernels.hpp"
#include "kingen/emit/cpp_header.hpp"
#include "kingen/model/build.hpp"
#include "kingen/opt/passes.hpp"

#include <fmt/format.h>

#include <fstream>
#include <iostream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

using kingen::ir::Kernel;
using kingen::ir::Output;

std::string type(const Output& o, const std::string& scalar, const std::string& dof) {
    return fmt::format("Eigen::Matrix<{}, {}, {}>", scalar, o.rows, o.per_joint ? dof : std::to_string(o.cols));
}

// The outputs o0, o1, ... of k: their declarations (each from `declare(type, i)`), the arguments passing them
// (each from `pass(i)`) and the list of their names.
struct Outputs {
    std::string declarations, arguments, names;
};
template <class Declare, class Pass>
Outputs outputs(const Kernel& k, Declare declare, Pass pass) {
    Outputs out;
    for (std::size_t i = 0; i < k.outputs.size(); ++i) {
        out.declarations += declare(k.outputs[i], i);
        out.arguments += pass(i);
        out.names += fmt::format("{}o{}", i ? ", " : "", i);
    }
    return out;
}

// A generic lambda (q, qd) -> stacked outputs of namespace ns's kernel k, for q's scalar type S.
std::string single(const Kernel& k, const std::string& ns) {
    const std::string rates = k.takes_velocity() ? ", qd" : "";
    const Outputs o = outputs(
        k, [&](const Output& out, std::size_t i) { return fmt::format("{} o{}; ", type(out, "S", ns + "::dof"), i); },
        [](std::size_t i) { return fmt::format(", o{}", i); });
    const std::string body = k.outputs.size() == 1
                                 ? fmt::format("return st::stack({}::{}<S>(q{}));", ns, k.name(), rates)
                                 : fmt::format("{}{}::{}<S>(q{}{}); return st::stack({});", o.declarations, ns, k.name(),
                                               rates, o.arguments, o.names);
    return "[](const auto& q, [[maybe_unused]] const auto& qd) { using S = typename std::decay_t<decltype(q)>::Scalar; " +
           body + " }";
}

// A lambda (configurations) -> stacked outputs per configuration of k's _batch twin, or nullptr.
std::string batch(const kingen::model::Model& m, const Kernel& k, const std::string& ns) {
    if (!kingen::emit::batchable(m, k)) return "nullptr";
    const Outputs o = outputs(
        k,
        [&](const Output& out, std::size_t i) {
            return fmt::format("std::vector<{}> o{}(q.size()); ", type(out, "double", ns + "::dof"), i);
        },
        [](std::size_t i) { return fmt::format(", o{}.data()", i); });
    return fmt::format("[](const std::vector<Q>& q) {{ {}{}::{}_batch(q.data(){}, q.size()); return st::stack_each({}); }}",
                       o.declarations, ns, k.name(), o.arguments, o.names);
}

}  // namespace

int main(int argc, char** argv) {
    if (argc != 4) {
        std::cerr << "usage: write_kernel_list SPEC OUT NAME\n";
        return 2;
    }
    try {
        const kingen::model::Model m = kingen::model::load(argv[1]);
        const std::string name = argv[3], simd = name + "_simd";
        std::ostringstream out;
        out << "// Written by tests/simd/write_kernel_list.cpp from " << argv[1] << ": every kernel of " << name
            << ".hpp and " << simd << ".hpp.\n#pragma once\n\n#include \"" << name << ".hpp\"\n#include \"" << simd
            << ".hpp\"\n#include \"simd_checker.hpp\"\n\n#include <type_traits>\n#include <vector>\n\nnamespace " << name
            << "_kernel_list {\n\nnamespace st = kingen::simd_tests;\nusing Q = Eigen::Matrix<double, " << name
            << "::dof, 1>;\n\n// visit(name, simd, scalar, batch) per kernel; see simd_checker.hpp.\n"
               "template <class Visit>\nvoid for_each(Visit&& visit) {\n";
        for (const Kernel& k : kingen::derive::all_kernels(m)) {
            const Kernel o = kingen::opt::optimise(k);
            out << "    visit(\"" << o.name() << "\",\n          " << single(o, simd) << ",\n          " << single(o, name)
                << ",\n          " << batch(m, o, simd) << ");\n";
        }
        out << "}\n\n}  // namespace " << name << "_kernel_list\n";
        std::ofstream file(argv[2]);
        file << out.str();
        if (!file) throw std::runtime_error(std::string("cannot write ") + argv[2]);
    } catch (const std::exception& e) {
        std::cerr << "write_kernel_list: " << e.what() << "\n";
        return 1;
    }
    return 0;
}
