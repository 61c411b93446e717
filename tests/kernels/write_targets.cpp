// Build-time helper of the kernel tests: `write_targets SPEC OUT` writes OUT, a header that lists every Jacobian
// target of the spec's model with all of its kernels. The generated header tabulates only jacobian_<T> and
// jacobian_dot_qdot_<T>; body_jacobian_<F>, pose_and_jacobian_<F> and position_and_jacobian_<P> exist only by
// name, and only the model knows those names.
#include "kingen/model/build.hpp"

#include <fstream>
#include <iostream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

using kingen::model::Model;
using kingen::model::Target;

// One brace-initializer of kingen::kernel_tests::TargetKernels per target of `kind`, in the model's order.
std::vector<std::string> initializers(const Model& m, Target::Kind kind) {
    const bool frame = kind == Target::Kind::frame;
    std::vector<std::string> out;
    for (const Target& t : m.jacobians) {
        if (t.kind != kind) continue;
        const std::string& n = m.name_of(t);
        std::string kernels = "{\"" + n + "\", &" + (frame ? "pose_" : "position_") + n + "<S>, &jacobian_" + n +
                              "<S>, &jacobian_dot_qdot_" + n + "<S>, &" +
                              (frame ? "pose_and_jacobian_" : "position_and_jacobian_") + n + "<S>";
        if (frame) kernels += ", &body_jacobian_" + n + "<S>";
        out.push_back(kernels + "}");
    }
    return out;
}

void write_array(std::ostream& out, const std::string& name, const std::string& type,
                 const std::vector<std::string>& elements) {
    out << "template <class S>\ninline constexpr std::array<kingen::kernel_tests::" << type << "<S, dof, Params>, "
        << elements.size() << "> " << name << " = {{\n";
    for (std::size_t i = 0; i < elements.size(); ++i)
        out << "    " << elements[i] << (i + 1 < elements.size() ? ",\n" : "\n");
    out << "}};\n";
}

}  // namespace

int main(int argc, char** argv) {
    if (argc != 3) {
        std::cerr << "usage: write_targets SPEC OUT\n";
        return 2;
    }
    try {
        const Model m = kingen::model::load(argv[1]);
        std::ostringstream out;
        out << "// Written by tests/kernels/write_targets.cpp from " << argv[1] << ": the Jacobian targets of "
            << m.name << " and their kernels.\n#pragma once\n\n";
        // Without joints there are no Jacobian kernels to list, and the tests must not name any.
        out << "#define KERNEL_TEST_JACOBIANS " << (m.dof() > 0 ? 1 : 0) << "\n";
        if (m.dof() > 0) {
            out << "\n#include \"" << m.name << ".hpp\"\n#include \"target_kernels.hpp\"\n\nnamespace " << m.name
                << "::targets {\n\n";
            write_array(out, "frames", "FrameKernels", initializers(m, Target::Kind::frame));
            write_array(out, "points", "PointKernels", initializers(m, Target::Kind::point));
            out << "\n}  // namespace " << m.name << "::targets\n";
        }
        std::ofstream file(argv[2]);
        file << out.str();
        if (!file.flush()) throw std::runtime_error(std::string("cannot write ") + argv[2]);
    } catch (const std::exception& e) {
        std::cerr << "write_targets: " << e.what() << "\n";
        return 1;
    }
}
