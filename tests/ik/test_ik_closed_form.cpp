// The closed-form IK kernels of the robots in ik_robots.hpp (each generated at build time from its spec), held to
// their chains' pose kernels by ik_checks.hpp, and the traits' `calls` to the kernels' `// ops:` lines. A robot is
// added in ik_robots.hpp (its traits struct and its entry in the lists there) and in ik_robot_kinematics.cmake (its
// spec), not here: the cases run on every robot of their lists, as bench/bench_ik.cpp does on Robots.
#include "ik_checks.hpp"
#include "ik_robots.hpp"

#include <catch2/catch.hpp>

#include <fstream>
#include <regex>
#include <sstream>
#include <string>

using namespace kingen::ik_test;

namespace {

// The sqrt, atan2 and sincos counts of the `// ops:` line above the first ik_<frame> kernel of a generated header.
Calls ik_calls_in_header(const std::string& path) {
    std::ifstream in(path);
    INFO(path);
    REQUIRE(in);
    std::stringstream text;
    text << in.rdbuf();
    const std::string header = text.str();
    const std::size_t kernel = header.find("\nint ik_");
    REQUIRE(kernel != std::string::npos);
    const std::size_t ops = header.rfind("// ops:", kernel);
    REQUIRE(ops != std::string::npos);
    const std::string line = header.substr(ops, header.find('\n', ops) - ops);
    const auto count = [&](const char* what) {
        std::smatch m;
        return std::regex_search(line, m, std::regex(std::string("(\\d+) ") + what + "\\b")) ? std::stoi(m[1]) : 0;
    };
    return {count("sqrt"), count("atan2"), count("sincos")};
}

}  // namespace

// The floor bench/bench_ik.cpp times is what the kernel calls: the traits' `calls` are its header's `// ops:` line.
TEMPLATE_LIST_TEST_CASE("closed-form IK traits: calls as the kernel's ops line says", "[ik-closed-form]", Robots) {
    const Calls calls = ik_calls_in_header(std::string(KINGEN_IK_KINEMATICS_DIR) + "/ik_closed_form_" + TestType::name +
                                           "_kinematics/" + TestType::name + ".hpp");
    INFO(TestType::name);
    CHECK(TestType::calls.sqrt == calls.sqrt);
    CHECK(TestType::calls.atan2 == calls.atan2);
    CHECK(TestType::calls.sincos == calls.sincos);
}

TEMPLATE_LIST_TEST_CASE("closed-form IK at random configurations: q among the solutions, every solution exact",
                        "[ik-closed-form]", Checked) {
    check_random_configurations<TestType>(11);
}

TEMPLATE_LIST_TEST_CASE("closed-form IK near singular configurations: finite solutions reproducing the pose",
                        "[ik-closed-form]", Checked) {
    check_near_singular<TestType>(12);
}

TEMPLATE_LIST_TEST_CASE("closed-form IK at exactly singular configurations: flagged, pose reproduced",
                        "[ik-closed-form]", Checked) {
    check_singular<TestType>(13);
}

TEMPLATE_LIST_TEST_CASE("closed-form IK at partly flagged singular configurations: pose reproduced, flagged often",
                        "[ik-closed-form]", Checked) {
    check_partly_flagged<TestType>(13);
}

TEMPLATE_LIST_TEST_CASE("closed-form IK out of reach: no solution, no NaN", "[ik-closed-form]", Checked) {
    check_out_of_reach<TestType>(14);
}
