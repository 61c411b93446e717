// Big synthetic specs (long serial chains, many siblings, one frame of many factors) check and generate, with
// the right size in the header. Their times are measured (README, Performance), never asserted here.
#include "cli_runner.hpp"

#include <catch2/catch.hpp>

#include <string>

using kingen::test::read_file;
using kingen::test::run_kingen;
using kingen::test::TempDir;
using kingen::test::write_file;

namespace {

std::string joints(int n) {
    std::string out = "joints:\n";
    for (int i = 1; i <= n; ++i) out += "  - { name: q" + std::to_string(i) + ", type: revolute }\n";
    return out;
}

// n frames f1 ... fn, each the child of the one before, each turned by its own joint about z, y, z, ...
std::string serial_chain(int n) {
    std::string out = "kingen: 1\nname: chain\n" + joints(n) + "frames:\n";
    for (int i = 1; i <= n; ++i)
        out += "  - { name: f" + std::to_string(i) + ", parent: " + (i == 1 ? "world" : "f" + std::to_string(i - 1)) +
               ", transform: \"R" + (i % 2 ? "z" : "y") + "(q" + std::to_string(i) + ") Tx(0.1)\" }\n";
    return out;
}

// n frames on world, each turned by its own joint.
std::string siblings(int n) {
    std::string out = "kingen: 1\nname: siblings\n" + joints(n) + "frames:\n";
    for (int i = 1; i <= n; ++i)
        out += "  - { name: f" + std::to_string(i) + ", parent: world, transform: \"Rz(q" + std::to_string(i) + ") Tx(0.1)\" }\n";
    return out;
}

// One frame whose transform is Rz(q1) and then n - 1 fixed translations.
std::string many_factors(int n) {
    std::string transform = "Rz(q1)";
    for (int i = 2; i <= n; ++i) transform += i % 2 ? " Tx(0.001)" : " Ty(0.001)";
    return "kingen: 1\nname: factors\n" + joints(1) + "frames:\n  - { name: tip, parent: world, transform: \"" + transform + "\" }\n";
}

// `kingen check` of the spec `text`, its stdout.
std::string checked(const std::string& text) {
    const TempDir dir;
    write_file(dir / "big.yaml", text);
    const auto run = run_kingen({"check", dir / "big.yaml"});
    REQUIRE(run.exit_code == 0);
    return run.out;
}

// `kingen generate` of the spec `text` (chain name `name`), the header.
std::string generated(const std::string& text, const std::string& name) {
    const TempDir dir;
    write_file(dir / "big.yaml", text);
    const auto run = run_kingen({"generate", dir / "big.yaml", "-o", dir.path().string()});
    REQUIRE(run.exit_code == 0);
    return read_file(dir / (name + ".hpp"));
}

}  // namespace

TEST_CASE("check reads a serial chain of 10,000 joints and 10,000 siblings", "[cli][scale]") {
    const std::string chain = checked(serial_chain(10000));
    CHECK(chain.find("dof: 10000 — q1 (revolute), q2 (revolute)") != std::string::npos);
    CHECK(chain.find("frames: 10000 besides world (1 leaf)") != std::string::npos);
    CHECK(checked(siblings(10000)).find("frames: 10000 besides world (10000 leaf)") != std::string::npos);
}

TEST_CASE("generate writes a pose kernel per frame and the leaf's Jacobians for a 40-frame serial chain", "[cli][scale]") {
    const std::string header = generated(serial_chain(40), "chain");
    CHECK(header.find("inline constexpr int dof = 40;") != std::string::npos);
    CHECK(header.find("std::array<KernelEntry<PoseFunction<S>>, 40> pose_kernels") != std::string::npos);
    CHECK(header.find("std::array<KernelEntry<JacobianFunction<S>>, 1> jacobian_kernels") != std::string::npos);
    CHECK(header.find("std::array<KernelEntry<PoseAndJacobianFunction<S>>, 1> pose_and_jacobian_kernels") != std::string::npos);
    CHECK(header.find("Eigen::Matrix<S, 6, dof> jacobian_f40(") != std::string::npos);
    CHECK(header.find("jacobian_f39(") == std::string::npos);
}

// The function `name` of `header`, from its signature to its closing brace.
std::string function_body(const std::string& header, const std::string& name) {
    const std::size_t start = header.find(" " + name + "(");
    REQUIRE(start != std::string::npos);
    return header.substr(start, header.find("\n}\n", start) - start);
}

TEST_CASE("a frame deeper than 16 frames starts from its parent's pose kernel, so the header grows linearly", "[cli][scale]") {
    const std::string short_chain = generated(serial_chain(100), "chain");
    const std::string long_chain = generated(serial_chain(200), "chain");
    CHECK(function_body(short_chain, "pose_f16").find("pose_f15(") == std::string::npos);
    CHECK(function_body(short_chain, "pose_f17").find("const Eigen::Matrix<S, 4, 4> H_f16 = pose_f16(q, p);") != std::string::npos);
    CHECK(function_body(long_chain, "pose_f200").find("H_f199 = pose_f199(q, p);") != std::string::npos);
    // Twice the joints: twice the header, give or take the first 16 frames (written out, a square's worth).
    CHECK(static_cast<double>(long_chain.size()) / short_chain.size() < 2.1);
}

TEST_CASE("generate writes one pose kernel for a frame of 2,000 factors", "[cli][scale]") {
    const std::string header = generated(many_factors(2000), "factors");
    CHECK(header.find("inline constexpr int dof = 1;") != std::string::npos);
    CHECK(header.find("std::array<KernelEntry<PoseFunction<S>>, 1> pose_kernels") != std::string::npos);
    CHECK(header.find("Eigen::Matrix<S, 4, 4> pose_tip(") != std::string::npos);
}
