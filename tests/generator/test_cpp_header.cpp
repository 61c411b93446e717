// The generated headers read well: no line over 120 columns, in C++ (scalar and --simd), in C and in the Python
// module's source, for every spec with its IK kernels; arguments are marked unused only when unused.
#include "kingen/emit/c_header.hpp"
#include "kingen/emit/cpp_header.hpp"
#include "kingen/emit/python_module.hpp"
#include "kingen/emit/wrap_lines.hpp"
#include "symbolic_support.hpp"

#include <catch2/catch.hpp>

#include <sstream>

namespace {

void check_widths(const std::string& header, const std::string& what) {
    std::istringstream in(header);
    std::string line;
    for (int n = 1; std::getline(in, line); ++n) {
        INFO(what << ", line " << n << ": " << line);
        CHECK(line.size() <= kingen::emit::line_width);
    }
}

}  // namespace

TEST_CASE("no generated line is longer than 120 columns, every spec, every target", "[header]") {
    for (const std::string& spec : kingen::test::spec_files()) {
        const kingen::model::Model m = kingen::model::load(spec);
        const std::vector<kingen::ir::Kernel> kernels = kingen::test::optimised_kernels(m);
        const std::vector<kingen::ik::IkKernel> iks = kingen::test::optimised_ik_kernels(m);
        check_widths(kingen::emit::cpp_header(m, kernels, {}, iks), spec + " (C++)");
        check_widths(kingen::emit::cpp_header(m, kernels, {true}, iks), spec + " (C++, --simd)");
        check_widths(kingen::emit::c_header(m, kernels, iks), spec + " (C)");
        check_widths(kingen::emit::python_module(m, kernels, false, iks), spec + " (Python)");
        check_widths(kingen::emit::python_module(m, kernels, true, iks), spec + " (Python, --simd)");
    }
}

TEST_CASE("[[maybe_unused]] only on arguments a kernel does not read", "[header]") {
    const kingen::model::Model m = kingen::test::spec_model("two_link_arm.yaml");
    const std::string header = kingen::emit::cpp_header(m, kingen::test::optimised_kernels(m));
    // pose_link1 reads q[0] but no parameter; pose_tip reads both.
    CHECK_THAT(header, Catch::Contains("pose_link1(const Eigen::Matrix<S, dof, 1>& q, [[maybe_unused]] const Params& p = {})"));
    CHECK_THAT(header, Catch::Contains("pose_tip(const Eigen::Matrix<S, dof, 1>& q, const Params& p = {})"));
}
