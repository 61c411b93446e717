// spec::to_yaml writes what spec::parse reads back: every spec in specs/ through it generates the same headers.
#include "kingen/emit/c_header.hpp"
#include "kingen/emit/cpp_header.hpp"
#include "kingen/spec/load.hpp"
#include "kingen/spec/to_yaml.hpp"
#include "symbolic_support.hpp"

#include <catch2/catch.hpp>

#include <filesystem>

namespace {

std::string headers(const kingen::spec::Spec& s) {
    const kingen::model::Model m = kingen::model::build(s);
    const std::vector<kingen::ir::Kernel> kernels = kingen::test::optimised_kernels(m);
    return kingen::emit::cpp_header(m, kernels) + kingen::emit::c_header(m, kernels);
}

}  // namespace

TEST_CASE("every spec written by to_yaml and read back generates the same headers", "[spec][to_yaml]") {
    for (const std::string& path : kingen::test::spec_files()) {
        INFO(path);
        const kingen::spec::Spec original = kingen::spec::load(path);
        const std::string yaml = kingen::spec::to_yaml(original, "");
        // Read under the same file name, which the headers' first line names.
        const kingen::spec::Spec reread = kingen::spec::parse(yaml, path);
        CHECK(headers(reread) == headers(original));
        CHECK(kingen::spec::to_yaml(reread, "") == yaml);
    }
}

TEST_CASE("to_yaml quotes what YAML would misread, and writes the heading and comments as comments", "[spec][to_yaml]") {
    kingen::spec::Spec s;
    s.name.value = "arm";
    s.description = "a: tricky \"description\"\n# on two lines";
    s.source = kingen::spec::Text{"arm #1.urdf", {}, {}};
    s.joints.push_back({{"q", {}, {}}, {"revolute", {}, {}}, kingen::spec::Text{"-pi/2", {}, {}},
                        kingen::spec::Text{"pi", {}, {}}, kingen::spec::Text{"1.5", {}, {}},
                        kingen::spec::Text{"joint-1: [a]", {}, {}}, {}});
    kingen::spec::Frame f;
    f.name.value = "link";
    f.parent.value = "world";
    f.transform.value = "T(0, 0, 0.1) Rz(q)";
    f.comment = "joint joint-1 (revolute)";
    s.frames.push_back(f);
    const std::string yaml = kingen::spec::to_yaml(s, "Imported by a test");
    CHECK_THAT(yaml, Catch::StartsWith("# Imported by a test\n"));
    CHECK_THAT(yaml, Catch::Contains("transform: \"T(0, 0, 0.1) Rz(q)\"}  # joint joint-1 (revolute)\n"));
    const kingen::spec::Spec back = kingen::spec::parse(yaml, "arm.yaml");
    CHECK(back.description == s.description);
    REQUIRE(back.source);
    CHECK(back.source->value == "arm #1.urdf");
    REQUIRE(back.joints.size() == 1);
    REQUIRE(back.joints[0].urdf_name);
    CHECK(back.joints[0].urdf_name->value == "joint-1: [a]");
    CHECK(back.joints[0].lower->value == "-pi/2");
    CHECK(back.joints[0].velocity->value == "1.5");
    CHECK(back.frames.at(0).transform.value == f.transform.value);
}
