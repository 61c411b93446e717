// Generated headers do not depend on addresses: separate kingen processes (address randomisation on) write the same bytes.
#include "cli_runner.hpp"

#include <catch2/catch.hpp>

#include <filesystem>
#include <set>
#include <string>
#include <vector>

using kingen::test::read_file;
using kingen::test::run_kingen;
using kingen::test::TempDir;
using kingen::test::write_file;

namespace {

// Every file `kingen generate` writes for one run, names and contents, as one string.
std::string generate_once(const std::string& spec, const std::vector<std::string>& options) {
    const TempDir out;
    std::vector<std::string> arguments{"generate", spec, "-o", out.path().string()};
    arguments.insert(arguments.end(), options.begin(), options.end());
    const kingen::test::Run run = run_kingen(arguments);
    INFO(spec << ": " << run.err);
    REQUIRE(run.exit_code == 0);
    std::set<std::filesystem::path> files;
    for (const auto& entry : std::filesystem::directory_iterator(out.path())) files.insert(entry.path());
    std::string all;
    for (const std::filesystem::path& f : files) all += f.filename().string() + "\n" + read_file(f);
    return all;
}

// How many different outputs `runs` separate processes give.
std::size_t distinct_outputs(const std::string& spec, const std::vector<std::string>& options, int runs) {
    std::set<std::string> outputs;
    for (int i = 0; i < runs; ++i) outputs.insert(generate_once(spec, options));
    return outputs.size();
}

// Parameters and joints named like the temporaries kingen makes (t<n>, c<n>/s<n> for cos/sin, u<n> in passes),
// used where they meet those temporaries in one product or sum.
const char* const colliding_specs[] = {
    R"yaml(kingen: 1
name: collide_params
parameters:
  s0: 1.0
  t1: 0.8
  c3: 0.5
  u0: 0.4
joints:
  - { name: t2, type: revolute }
  - { name: s1, type: revolute }
frames:
  - { name: link1, parent: world, transform: "Rx(t2) Tz(s0)" }
  - { name: link2, parent: link1, transform: "Ty(t1) Rx(s1) Tz(u0)" }
  - { name: tip,   parent: link2, transform: "Ty(c3) Tx(s0)" }
points:
  - { name: com1, frame: link1, at: [s0, c3, u0] }
)yaml",
    R"yaml(kingen: 1
name: collide_joints
parameters:
  c0: 1.0
  s2: 0.7
  t0: 0.3
  u1: 0.2
joints:
  - { name: s0, type: revolute }
  - { name: c1, type: revolute }
  - { name: t3, type: prismatic }
frames:
  - { name: a,   parent: world, transform: "Rz(s0) Tx(c0) Tz(t0)" }
  - { name: b,   parent: a,     transform: "Ry(c1) Tx(s2) Tz(t3)" }
  - { name: tip, parent: b,     transform: "Rz(s0) T(u1, s2, c0)" }
)yaml",
};

}  // namespace

TEST_CASE("names that equal kingen's temporaries give the same header in every process", "[determinism]") {
    const TempDir dir;
    int n = 0;
    for (const char* text : colliding_specs) {
        const std::string spec = dir / ("collide" + std::to_string(n++) + ".yaml");
        write_file(spec, text);
        for (const std::vector<std::string>& options : {std::vector<std::string>{}, std::vector<std::string>{"--lang", "c"}}) {
            INFO(text << (options.empty() ? "C++" : "C"));
            CHECK(distinct_outputs(spec, options, 20) == 1);
        }
    }
}

// C++ only, and 5 runs for the three large specs (delta alone takes ~2.5 s a run): the C header comes from the
// same ordered kernels, and all of this has to stay within a few tens of seconds.
TEST_CASE("every spec gives the same header in every process", "[determinism]") {
    const std::set<std::string> large{"delta.yaml", "panda.yaml", "ur5.yaml"};
    for (const auto& entry : std::filesystem::directory_iterator(KINGEN_SPECS_DIR)) {
        if (entry.path().extension() != ".yaml") continue;
        INFO(entry.path());
        CHECK(distinct_outputs(entry.path().string(), {}, large.count(entry.path().filename().string()) ? 5 : 20) == 1);
    }
}

// Closed forms too: GiNaC chooses the sign of a sum inside a product by hashes ((a - b)/2 or -(b - a)/2), and the
// stable order compares such products in one canonical sign. The quaternion and axis-angle inverses, products of
// such sums under sqrt and select, were where it showed.
TEST_CASE("print gives the same text in every process", "[determinism]") {
    const std::string ur5 = std::string(KINGEN_SPECS_DIR) + "/ur5.yaml";
    for (const char* as : {"axis_angle", "quaternion", "zyz"})
        DYNAMIC_SECTION(as) {
            std::set<std::string> outputs;
            for (int i = 0; i < 10; ++i) {
                const kingen::test::Run run = run_kingen({"print", ur5, "--rotation", "tool0", "--as", as});
                REQUIRE(run.exit_code == 0);
                outputs.insert(run.out);
            }
            CHECK(outputs.size() == 1);
        }
}
