// The URDF reader: the spec AST a robot description gives (frames, transforms, joints, limits, mimic joints,
// names, comments, locations), the exactness rule for angles, identifiers, selections and is_urdf. Its
// diagnostics are in the corpus of test_spec_errors.cpp.
#include "cli_runner.hpp"
#include "kingen/diagnostics.hpp"
#include "kingen/model/build.hpp"
#include "kingen/urdf/exact_angle.hpp"
#include "kingen/urdf/identifiers.hpp"
#include "kingen/urdf/read.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <string>
#include <vector>

namespace {

using namespace kingen;

const double pi = std::acos(-1.0);

// Line 1 is <robot>. A tree: base -> link-1 -> {link2 -> slider, tool -> finger}, base -> wheel.
const std::string arm = R"xml(<robot name="my-arm">
  <link name="base"/>
  <link name="link-1"/>
  <link name="link2"/>
  <link name="tool"/>
  <link name="finger"/>
  <link name="slider"/>
  <link name="wheel"/>
  <joint name="j1" type="revolute">
    <parent link="base"/>
    <child link="link-1"/>
    <origin xyz="0 0 0.089159" rpy="0 0 0"/>
    <axis xyz="0 0 -1"/>
    <limit lower="-3.14159265359" upper="1.5708" effort="1" velocity="3.15"/>
  </joint>
  <joint name="joint-2" type="continuous">
    <parent link="link-1"/>
    <child link="link2"/>
    <origin xyz="0.1 0 0" rpy="1.57079632679 0 -1.5708"/>
    <axis xyz="0 1 1"/>
  </joint>
  <joint name="class" type="prismatic">
    <parent link="link2"/>
    <child link="slider"/>
    <axis xyz="0.6 0 0.8"/>
    <limit lower="-0.1" upper="0.2" effort="1" velocity="0.5"/>
  </joint>
  <joint name="tool_joint" type="fixed">
    <parent link="link-1"/>
    <child link="tool"/>
    <origin rpy="0 3.14159265359 0"/>
  </joint>
  <joint name="pi" type="prismatic">
    <parent link="tool"/>
    <child link="finger"/>
    <axis xyz="0 -1 0"/>
    <limit lower="0" upper="0.04" effort="1" velocity="0.2"/>
    <mimic joint="class" multiplier="-2" offset="0.01"/>
  </joint>
  <joint name="wheel-joint" type="continuous">
    <parent link="base"/>
    <child link="wheel"/>
    <mimic joint="j1" offset="1.57079632679"/>
  </joint>
</robot>
)xml";

const std::string file = "robots/arm.urdf";

std::vector<std::string> frame_names(const spec::Spec& s) {
    std::vector<std::string> names;
    for (const spec::Frame& f : s.frames) names.push_back(f.name.value);
    return names;
}

std::vector<std::string> joint_names(const spec::Spec& s) {
    std::vector<std::string> names;
    for (const spec::Joint& j : s.joints) names.push_back(j.name.value);
    return names;
}

std::string value(const std::optional<spec::Text>& text) { return text ? text->value : "(none)"; }

// The kingen::Error reading `text` throws.
Error rejection(const std::string& text, const urdf::Selection& selection = {}) {
    try {
        urdf::parse(text, file, selection);
    } catch (const Error& e) {
        return e;
    }
    FAIL("accepted");
    throw;
}

// The message of an error without a location, as for command-line misuse.
std::string plain_error(const urdf::Selection& selection) {
    const Error e = rejection(arm, selection);
    CHECK(!e.diagnostic());
    CHECK(e.where().line == 0);
    return e.message();
}

std::string replaced(std::string text, const std::string& placeholder, const std::string& by) {
    for (std::size_t i = 0; (i = text.find(placeholder, i)) != std::string::npos; i += by.size())
        text.replace(i, placeholder.size(), by);
    return text;
}

}  // namespace

TEST_CASE("a URDF tree becomes frames, joints and mimic joints", "[urdf]") {
    const spec::Spec s = urdf::parse(arm, file);
    CHECK(s.file == file);
    CHECK(s.name.value == "my_arm");
    CHECK(s.name.where.line == 1);
    REQUIRE(s.source);
    CHECK(s.source->value == "arm.urdf");
    CHECK(s.description == "my-arm, imported from arm.urdf");

    SECTION("joints: the independent ones in document order, continuous as revolute without limits") {
        CHECK(joint_names(s) == std::vector<std::string>{"j1", "joint_2", "class_"});
        const spec::Joint& j1 = s.joints[0];
        CHECK(j1.type.value == "revolute");
        CHECK(value(j1.lower) == "-pi");
        CHECK(value(j1.upper) == "1.5708");
        CHECK(value(j1.velocity) == "3.15");
        CHECK(!j1.urdf_name);
        CHECK(j1.where.file == file);
        CHECK(j1.where.line == 9);
        CHECK(j1.where.column == 3);
        CHECK(j1.lower->where.line == 14);
        CHECK(j1.lower->where.column == 5);

        const spec::Joint& j2 = s.joints[1];
        CHECK(j2.type.value == "revolute");
        CHECK(!j2.lower);
        CHECK(!j2.upper);
        CHECK(!j2.velocity);
        CHECK(value(j2.urdf_name) == "joint-2");

        const spec::Joint& slide = s.joints[2];
        CHECK(slide.type.value == "prismatic");
        CHECK(value(slide.lower) == "-0.1");
        CHECK(value(slide.upper) == "0.2");
        CHECK(value(slide.velocity) == "0.5");
        CHECK(value(slide.urdf_name) == "class");
    }
    SECTION("mimic joints: master, multiplier and offset as written, a revolute offset snapped") {
        REQUIRE(s.mimic.size() == 2);
        const spec::Mimic& finger = s.mimic[0];
        CHECK(finger.name.value == "pi_");
        CHECK(value(finger.urdf_name) == "pi");
        CHECK(finger.joint.value == "class_");
        CHECK(value(finger.multiplier) == "-2");
        CHECK(value(finger.offset) == "0.01");
        CHECK(finger.joint.where.line == 38);
        const spec::Mimic& wheel = s.mimic[1];
        CHECK(wheel.name.value == "wheel_joint");
        CHECK(value(wheel.urdf_name) == "wheel-joint");
        CHECK(wheel.joint.value == "j1");
        CHECK(!wheel.multiplier);
        CHECK(value(wheel.offset) == "pi/2");
    }
    SECTION("frames: depth first from the root, the origin then the joint's motion") {
        CHECK(frame_names(s) ==
              std::vector<std::string>{"base", "link_1", "link2", "slider", "tool", "finger", "wheel"});
        struct Expected {
            const char *parent, *transform, *comment;
        };
        const std::vector<Expected> expected = {
            {"world", "", "root link"},
            {"base", "T(0, 0, 0.089159) Rz(-j1)", "joint j1 (revolute)"},
            {"link_1", "T(0.1, 0, 0) RPY(pi/2, 0, -1.5708) Rot(0, 1, 1, joint_2)", "joint joint-2 (continuous)"},
            {"link2", "Tu(0.6, 0, 0.8, class_)", "joint class (prismatic)"},
            {"link_1", "RPY(0, pi, 0)", "joint tool_joint (fixed)"},
            {"tool", "Ty(-pi_)", "joint pi (prismatic)"},
            {"base", "Rx(wheel_joint)", "joint wheel-joint (continuous)"},
        };
        REQUIRE(s.frames.size() == expected.size());
        for (std::size_t i = 0; i < expected.size(); ++i) {
            INFO("frame " << s.frames[i].name.value);
            CHECK(s.frames[i].parent.value == expected[i].parent);
            CHECK(s.frames[i].transform.value == expected[i].transform);
            CHECK(s.frames[i].comment == expected[i].comment);
            CHECK(s.frames[i].where.file == file);
        }
        CHECK(value(s.frames[1].urdf_name) == "link-1");
        CHECK(!s.frames[2].urdf_name);
        // Each value at its element: the link, the joint's <parent>, its <origin> (else the joint).
        CHECK(s.frames[1].name.where.line == 3);
        CHECK(s.frames[1].parent.where.line == 10);
        CHECK(s.frames[1].parent.where.column == 5);
        CHECK(s.frames[1].transform.where.line == 12);
        CHECK(s.frames[1].transform.where.column == 5);
        CHECK(s.frames[3].transform.where.line == 22);
        CHECK(s.frames[1].where.line == 9);
    }
}

TEST_CASE("a root link named world is kingen's world frame", "[urdf]") {
    const std::string text = R"xml(<robot name="on_world">
  <link name="world"/>
  <link name="base"/>
  <joint name="fix" type="fixed">
    <parent link="world"/>
    <child link="base"/>
    <origin xyz="0 0 1"/>
  </joint>
</robot>
)xml";
    for (const std::string& root : {std::string(), std::string("world")}) {
        const spec::Spec s = urdf::parse(text, file, {root, {}});
        REQUIRE(s.frames.size() == 1);
        CHECK(s.frames[0].name.value == "base");
        CHECK(s.frames[0].parent.value == "world");
        CHECK(s.frames[0].transform.value == "T(0, 0, 1)");
        CHECK(s.frames[0].comment == "joint fix (fixed)");
        CHECK(model::build(s).frames.size() == 2);
    }
}

TEST_CASE("a selection keeps the links from its root to its tips", "[urdf]") {
    SECTION("a root inside the tree sits on world") {
        const spec::Spec s = urdf::parse(arm, file, {"link-1", {"slider"}});
        CHECK(frame_names(s) == std::vector<std::string>{"link_1", "link2", "slider"});
        CHECK(s.frames[0].parent.value == "world");
        CHECK(s.frames[0].transform.value.empty());
        CHECK(joint_names(s) == std::vector<std::string>{"joint_2", "class_"});
        CHECK(s.mimic.empty());
    }
    SECTION("without tips, the root's whole subtree") {
        const spec::Spec s = urdf::parse(arm, file, {"link2", {}});
        CHECK(frame_names(s) == std::vector<std::string>{"link2", "slider"});
        CHECK(joint_names(s) == std::vector<std::string>{"class_"});
    }
    SECTION("several tips, from the URDF's root") {
        const spec::Spec s = urdf::parse(arm, file, {"", {"slider", "tool", "wheel"}});
        CHECK(frame_names(s) == std::vector<std::string>{"base", "link_1", "link2", "slider", "tool", "wheel"});
        CHECK(joint_names(s) == std::vector<std::string>{"j1", "joint_2", "class_"});
        REQUIRE(s.mimic.size() == 1);
        CHECK(s.mimic[0].name.value == "wheel_joint");
    }
    SECTION("a mimic whose master is left out is an error at its <mimic>") {
        const Error e = rejection(arm, {"", {"finger"}});
        REQUIRE(e.diagnostic());
        CHECK(*e.diagnostic() == Diagnostic::urdf_mimic_not_free);
        CHECK(e.where().line == 38);
        CHECK(e.where().column == 5);
        CHECK(e.message() == "mimic joint 'pi' follows joint 'class', which is outside the selected links; a mimic "
                             "follows a moving joint of the selection");
    }
    SECTION("links that are not there, or not below the root, are errors without a location") {
        CHECK(plain_error({"nope", {}}) == "unknown root link 'nope' in robots/arm.urdf");
        CHECK(plain_error({"", {"nope"}}) == "unknown tip link 'nope' in robots/arm.urdf");
        CHECK(plain_error({"link2", {"tool"}}) == "tip link 'tool' is not below the root link 'link2' in robots/arm.urdf");
    }
}

TEST_CASE("a mimic follows a moving joint, under a name of its own", "[urdf]") {
    const std::string text = R"xml(<robot name="r">
  <link name="a"/>
  <link name="b"/>
  <link name="c"/>
  <joint name="FIRST" type="TYPE">
    <parent link="a"/>
    <child link="b"/>
  </joint>
  <joint name="q_1" type="continuous">
    <parent link="b"/>
    <child link="c"/>
    <mimic joint="FIRST"/>
  </joint>
</robot>
)xml";
    SECTION("a mimic of a fixed joint is an error at its <mimic>") {
        const Error e = rejection(replaced(replaced(text, "FIRST", "fixed_one"), "TYPE", "fixed"));
        CHECK(e.where().line == 12);
        CHECK_THAT(e.message(), Catch::Contains("follows joint 'fixed_one', which is not a moving joint"));
    }
    SECTION("a mimic's name may not map to a joint's identifier") {
        const Error e = rejection(replaced(replaced(text, "FIRST", "q-1"), "TYPE", "continuous"));
        CHECK(e.where().line == 9);
        CHECK(e.message() == "joint names 'q-1' (line 5) and 'q_1' both map to the identifier 'q_1'");
    }
}

TEST_CASE("angles within 1e-9 of a multiple of pi/12 become that multiple", "[urdf]") {
    SECTION("URDF's truncated decimals of pi/2 and pi") {
        CHECK(urdf::exact_angle(1.57079632679) == "pi/2");  // 4.9e-12 away
        CHECK(urdf::exact_angle(3.14159265359) == "pi");
        CHECK(urdf::exact_angle(-1.57079632679) == "-pi/2");
    }
    SECTION("1.5708 is 3.7e-6 from pi/2 and stays what the file says") {
        CHECK(urdf::exact_angle(1.5708) == "1.5708");
        CHECK(urdf::exact_angle(-3.1416) == "-3.1416");
    }
    SECTION("both sides of the tolerance") {
        CHECK(urdf::exact_angle(pi / 4 + 0.9e-9) == "pi/4");
        CHECK(urdf::exact_angle(pi / 4 - 0.9e-9) == "pi/4");
        CHECK(urdf::exact_angle(pi / 4 + 1.1e-9) == urdf::decimal(pi / 4 + 1.1e-9));
        CHECK(urdf::exact_angle(pi / 4 - 1.1e-9) == urdf::decimal(pi / 4 - 1.1e-9));
        CHECK(urdf::exact_angle(0.9e-9) == "0");
        CHECK(urdf::exact_angle(1.1e-9) == "1.1e-09");
    }
    SECTION("multiples written reduced, negative ones too") {
        CHECK(urdf::exact_angle(0) == "0");
        CHECK(urdf::exact_angle(-0.0) == "0");
        CHECK(urdf::exact_angle(pi / 12) == "pi/12");
        CHECK(urdf::exact_angle(pi / 6) == "pi/6");
        CHECK(urdf::exact_angle(pi / 3) == "pi/3");
        CHECK(urdf::exact_angle(5 * pi / 12) == "5*pi/12");
        CHECK(urdf::exact_angle(2 * pi / 3) == "2*pi/3");
        CHECK(urdf::exact_angle(2 * pi) == "2*pi");
        CHECK(urdf::exact_angle(-pi) == "-pi");
        CHECK(urdf::exact_angle(-7 * pi / 6) == "-7*pi/6");
        CHECK(urdf::exact_angle(-6.28318530718) == "-2*pi");
    }
    SECTION("other numbers: the shortest decimal that reads back as the same double") {
        CHECK(urdf::decimal(0.089159) == "0.089159");
        CHECK(urdf::decimal(1.5708) == "1.5708");
        CHECK(urdf::decimal(-0.0) == "0");
        CHECK(urdf::decimal(1e-5) == "1e-05");
        CHECK(urdf::exact_angle(1e7) == "10000000");
    }
}

TEST_CASE("URDF names become identifiers", "[urdf]") {
    using urdf::NameKind;
    CHECK(urdf::identifier("joint1-a1_l", NameKind::joint) == "joint1_a1_l");
    CHECK(urdf::identifier("panda_link0", NameKind::link) == "panda_link0");
    CHECK(urdf::identifier("a--b", NameKind::link) == "a_b");
    CHECK(urdf::identifier("a__b", NameKind::link) == "a_b");
    CHECK(urdf::identifier("wrist 3/link.1", NameKind::link) == "wrist_3_link_1");
    CHECK(urdf::identifier("6dof", NameKind::robot) == "urdf_6dof");
    CHECK(urdf::identifier("-Link", NameKind::link) == "urdf_Link");
    CHECK(urdf::identifier("", NameKind::link) == "urdf_");
    CHECK(urdf::identifier("class", NameKind::link) == "class_");
    CHECK(urdf::identifier("pi", NameKind::joint) == "pi_");
    CHECK(urdf::identifier("sin", NameKind::joint) == "sin_");
    CHECK(urdf::identifier("pi", NameKind::link) == "pi");
    CHECK(urdf::identifier("std", NameKind::robot) == "std_");
    CHECK(urdf::identifier("std", NameKind::link) == "std");
}

TEST_CASE("is_urdf: by extension, else by a first character '<'", "[urdf]") {
    const test::TempDir dir;
    CHECK(urdf::is_urdf(dir / "absent.URDF"));
    CHECK(urdf::is_urdf(dir / "absent.Xml"));
    CHECK(!urdf::is_urdf(dir / "absent.yaml"));
    test::write_file(dir / "robot.txt", "\n  \t<robot name=\"r\"/>\n");
    CHECK(urdf::is_urdf(dir / "robot.txt"));
    test::write_file(dir / "spec.yaml", "kingen: 1\nname: arm\n");
    CHECK(!urdf::is_urdf(dir / "spec.yaml"));
    test::write_file(dir / "empty", "");
    CHECK(!urdf::is_urdf(dir / "empty"));
}

TEST_CASE("the vendored Panda reads as its tree and builds", "[urdf]") {
    const std::string path = std::string(KINGEN_TEST_DATA_DIR) + "/robots/panda.urdf";
    SECTION("the whole tree: seven arm joints, a finger and its mimic") {
        const spec::Spec s = urdf::load(path);
        CHECK(s.name.value == "panda");
        CHECK(joint_names(s) == std::vector<std::string>{"panda_joint1", "panda_joint2", "panda_joint3",
                                                         "panda_joint4", "panda_joint5", "panda_joint6",
                                                         "panda_joint7", "panda_finger_joint1"});
        CHECK(value(s.joints[3].lower) == "-3.0718");
        CHECK(value(s.joints[3].velocity) == "2.175");
        REQUIRE(s.mimic.size() == 1);
        CHECK(s.mimic[0].name.value == "panda_finger_joint2");
        CHECK(s.mimic[0].joint.value == "panda_finger_joint1");
        REQUIRE(s.frames.size() == 13);
        CHECK(s.frames[2].transform.value == "RPY(-pi/2, 0, 0) Rz(panda_joint2)");
        CHECK(s.frames[10].name.value == "panda_hand_tcp");
        CHECK(s.frames[12].transform.value == "T(0, 0, 0.0584) Ty(-panda_finger_joint2)");
    }
    SECTION("without the mimic finger it builds") {
        const model::Model m = model::build(urdf::load(path, {"", {"panda_hand_tcp", "panda_leftfinger"}}));
        CHECK(m.dof() == 8);
        CHECK(m.frames.size() == 13);  // world and twelve links
    }
}
