// The command line on robot descriptions (cli/input.hpp, cli/import.cpp): every subcommand takes a URDF where it
// takes a spec, --root and --tip select a sub-tree, and kingen import writes the spec that generates the same.
#include "cli_runner.hpp"

#include <catch2/catch.hpp>

#include <string>

namespace {

using kingen::test::read_file;
using kingen::test::Run;
using kingen::test::run_kingen;
using kingen::test::TempDir;

const std::string robots = std::string(KINGEN_TEST_DATA_DIR) + "/robots";
const std::string panda = robots + "/panda.urdf";

std::string dof_line(const Run& run) {
    const std::size_t start = run.out.find("dof: ");
    return start == std::string::npos ? "" : run.out.substr(start, run.out.find('\n', start) - start);
}

}  // namespace

TEST_CASE("check, print, eval and stats read a URDF", "[cli][urdf]") {
    const Run check = run_kingen({"check", panda});
    REQUIRE(check.exit_code == 0);
    CHECK_THAT(check.out, Catch::StartsWith(panda + ": ok\nchain 'panda': panda, imported from panda.urdf\n"));
    CHECK_THAT(dof_line(check), Catch::StartsWith("dof: 8 — panda_joint1 (revolute)"));
    CHECK_THAT(check.out, Catch::Contains("\nmimic: panda_finger_joint2 = panda_finger_joint1\n"));
    CHECK(run_kingen({"print", panda, "--frame", "panda_link2"}).exit_code == 0);
    const Run eval = run_kingen({"eval", panda, "--frame", "panda_link8", "--q", "0,0,0,0,0,0,0,0"});
    REQUIRE(eval.exit_code == 0);
    // At q = 0 the flange is 0.088 m forward and 0.333 + 0.316 + 0.384 - 0.107 m up (Franka's DH table).
    CHECK_THAT(eval.out, Catch::Contains("[1, 0, 0, 0.088]") && Catch::Contains(", 0.9259999999999999]"));
    CHECK(run_kingen({"stats", panda}).exit_code == 0);
}

TEST_CASE("tips keep the links from the root to each tip; a root starts the tree at a link", "[cli][urdf]") {
    const Run arm = run_kingen({"check", panda, "--tip", "panda_link8"});
    REQUIRE(arm.exit_code == 0);
    CHECK_THAT(dof_line(arm), Catch::StartsWith("dof: 7 — ") && !Catch::Contains("finger"));
    CHECK_THAT(arm.out, !Catch::Contains("mimic:") && Catch::Contains("frames: 9 besides world (1 leaf)"));

    const Run fingers = run_kingen({"check", panda, "--tip", "panda_leftfinger", "--tip", "panda_rightfinger"});
    REQUIRE(fingers.exit_code == 0);
    CHECK_THAT(dof_line(fingers), Catch::StartsWith("dof: 8 — ") && Catch::EndsWith("panda_finger_joint1 (prismatic)"));
    CHECK_THAT(fingers.out, Catch::Contains("(2 leaf)"));

    const Run hand = run_kingen({"check", panda, "--root", "panda_hand"});
    REQUIRE(hand.exit_code == 0);
    CHECK(dof_line(hand) == "dof: 1 — panda_finger_joint1 (prismatic)");
    CHECK_THAT(hand.out, Catch::Contains("frames: 4 besides world (3 leaf)"));
}

TEST_CASE("root and tips must name links of the URDF, and belong to URDFs only", "[cli][urdf][errors]") {
    const Run unknown = run_kingen({"check", panda, "--tip", "panda_link9"});
    CHECK(unknown.exit_code == 1);
    CHECK_THAT(unknown.err, Catch::Contains("panda_link9"));
    CHECK(unknown.out.empty());
    const Run above = run_kingen({"check", panda, "--root", "panda_hand", "--tip", "panda_link3"});
    CHECK(above.exit_code == 1);
    CHECK_THAT(above.err, Catch::Contains("panda_link3"));
    const Run yaml = run_kingen({"check", std::string(KINGEN_SPECS_DIR) + "/ur5.yaml", "--tip", "tool0"});
    CHECK(yaml.exit_code == 1);
    CHECK_THAT(yaml.err, Catch::Contains("--root and --tip select links of a URDF"));
}

TEST_CASE("import -o writes the spec file and says so", "[cli][urdf][import]") {
    const TempDir dir;
    const Run imported = run_kingen({"import", panda, "-o", dir / "panda.yaml"});
    REQUIRE(imported.exit_code == 0);
    CHECK(imported.out == "wrote " + dir / "panda.yaml" + " (8 joints, 13 frames)\n");
    CHECK_THAT(read_file(dir / "panda.yaml"), Catch::StartsWith("# Imported by kingen "));
    // That the spec generates the URDF's header byte for byte, for every vendored URDF: tests/urdf.
    CHECK(run_kingen({"check", dir / "panda.yaml"}).exit_code == 0);
}

TEST_CASE("import without -o prints the spec, and refuses a kingen spec", "[cli][urdf][import]") {
    const Run printed = run_kingen({"import", panda, "--tip", "panda_link8", "--name", "panda_arm"});
    REQUIRE(printed.exit_code == 0);
    CHECK_THAT(printed.out, Catch::Contains("\nname: panda_arm\n") && !Catch::Contains("finger"));
    CHECK_THAT(printed.out, Catch::Contains("transform: \"T(0, 0, 0.333) Rz(panda_joint1)\"}  # joint panda_joint1 (revolute)"));
    const Run yaml = run_kingen({"import", std::string(KINGEN_SPECS_DIR) + "/ur5.yaml"});
    CHECK(yaml.exit_code == 1);
    CHECK_THAT(yaml.err, Catch::Contains("is not a URDF file"));
}

TEST_CASE("import of a bad URDF writes nothing", "[cli][urdf][import][errors]") {
    const TempDir dir;
    kingen::test::write_file(dir / "bad.urdf", "<robot name=\"r\">\n  <link name=\"a\"/>\n  <joint name=\"j\" type=\"revolute\">\n"
                                               "    <parent link=\"a\"/><child link=\"b\"/>\n  </joint>\n</robot>\n");
    const Run run = run_kingen({"import", dir / "bad.urdf", "-o", dir / "bad.yaml"});
    CHECK(run.exit_code == 1);
    CHECK_THAT(run.err, Catch::StartsWith("kingen: " + dir / "bad.urdf" + ":"));
    CHECK(!std::filesystem::exists(dir / "bad.yaml"));
}
