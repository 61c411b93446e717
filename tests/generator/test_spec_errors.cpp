// Spec validation: every diagnostic of spec::parse and model::build, checked for its message and its line:column.
#include "kingen/model/build.hpp"
#include "kingen/model/expression.hpp"
#include "kingen/spec/load.hpp"

#include <catch2/catch.hpp>

#include <filesystem>
#include <set>
#include <string>
#include <vector>

namespace {

using namespace kingen;

const std::string file = "test.yaml";

// The specs below are raw literals R"yaml(...)yaml" that open with a newline for layout; drop it so line 1 is "kingen: 1".
std::string without_leading_newline(const std::string& text) {
    return !text.empty() && text[0] == '\n' ? text.substr(1) : text;
}

model::Model build(const std::string& text) {
    return model::build(spec::parse(without_leading_newline(text), file));
}

std::string replaced(std::string text, const std::string& placeholder, const std::string& by) {
    for (std::size_t i = 0; (i = text.find(placeholder, i)) != std::string::npos; i += by.size())
        text.replace(i, placeholder.size(), by);
    return text;
}

// The spec must be rejected at exactly line:column, with a message containing `message`.
void expect_error(const std::string& yaml, int line, int column, const std::string& message) {
    try {
        build(yaml);
    } catch (const Error& e) {
        INFO("diagnostic: " << e.what());
        CHECK(e.where().file == file);
        CHECK(e.where().line == line);
        CHECK(e.where().column == column);
        CHECK_THAT(e.message(), Catch::Contains(message));
        CHECK(std::string(e.what()) ==
              file + ":" + std::to_string(line) + ":" + std::to_string(column) + ": error: " + e.message());
        return;
    }
    FAIL("the spec was accepted; expected an error containing \"" << message << "\"");
}

struct Case {
    const char* what;
    const char* yaml;  // the offending line is marked "# <-"
    int line, column;
    std::string message;
};

void expect_errors(const std::vector<Case>& cases) {
    for (const Case& c : cases)
        DYNAMIC_SECTION(c.what) { expect_error(c.yaml, c.line, c.column, c.message); }
}

}  // namespace

TEST_CASE("YAML syntax, empty spec and format version", "[spec][errors]") {
    expect_errors({
        {"a second ': ' in a plain value", R"yaml(
kingen: 1
name: arm: x
)yaml", 2, 10, "invalid YAML: illegal map value"},
        {"an unclosed flow sequence", R"yaml(
kingen: 1
name: arm
joints: [ { name: q, type: revolute }
)yaml", 4, 1, "invalid YAML: end of sequence flow not found"},  // yaml-cpp notices at the end of the text
        {"an empty document", R"yaml(
# nothing here
)yaml", 1, 1, "the spec is empty"},
        {"a list instead of a mapping", R"yaml(
- kingen: 1
)yaml", 1, 1, "the spec must be a mapping"},
        {"no 'kingen:'", R"yaml(
name: arm
joints: []
)yaml", 1, 1, "the spec needs 'kingen'"},
        {"format version 2", R"yaml(
kingen: 2
name: arm
joints: []
)yaml", 1, 9, "unsupported spec format 'kingen: 2'"},
        {"no 'name:'", R"yaml(
kingen: 1
joints: []
)yaml", 1, 1, "the spec needs 'name'"},
    });
}

TEST_CASE("unknown keys are rejected where they are written", "[spec][errors]") {
    expect_errors({
        {"top level", R"yaml(
kingen: 1
name: arm
joint: []    # <-
)yaml", 3, 1, "unknown key 'joint' in the spec (expected one of: kingen, name, description"},
        {"in a joint", R"yaml(
kingen: 1
name: arm
joints:
  - { name: q, type: revolute, limit: [0, 1] }    # <-
frames:
  - { name: link, parent: world, transform: "Rz(q)" }
)yaml", 4, 32, "unknown key 'limit' in a joint (expected one of: name, type, limits)"},
        {"in a frame", R"yaml(
kingen: 1
name: arm
joints:
  - { name: q, type: revolute }
frames:
  - { name: link, parent: world, transfrom: "Rz(q)" }    # <-
)yaml", 6, 34, "unknown key 'transfrom' in a frame (expected one of: name, parent, transform)"},
        {"in a DH table", R"yaml(
kingen: 1
name: arm
joints:
  - { name: q, type: revolute }
dh:
  convention: standard
  base: world    # <-
  rows:
    - { joint: q, frame: link }
)yaml", 7, 3, "unknown key 'base' in 'dh'"},
        {"in a DH row", R"yaml(
kingen: 1
name: arm
joints:
  - { name: q, type: revolute }
dh:
  convention: standard
  rows:
    - { joint: q, frame: link, alfa: 0 }    # <-
)yaml", 8, 32, "unknown key 'alfa' in a DH row"},
        {"in a point", R"yaml(
kingen: 1
name: arm
joints:
  - { name: q, type: revolute }
frames:
  - { name: link, parent: world, transform: "Rz(q)" }
points:
  - { name: tip, frame: link, pos: [0, 0, 1] }    # <-
)yaml", 8, 31, "unknown key 'pos' in a point (expected one of: name, frame, at)"},
    });
}

TEST_CASE("repeated keys in one mapping", "[spec][errors]") {
    expect_errors({
        {"top level", R"yaml(
kingen: 1
name: arm
name: arm2    # <-
joints: []
)yaml", 3, 1, "duplicate key 'name' in the spec"},
        {"in a joint", R"yaml(
kingen: 1
name: arm
joints:
  - { name: q, type: revolute, name: r }    # <-
frames:
  - { name: link, parent: world, transform: "Rz(q)" }
)yaml", 4, 32, "duplicate key 'name' in a joint"},
    });
}

TEST_CASE("structural mistakes in joints, frames and points", "[spec][errors]") {
    expect_errors({
        {"a joint without a type", R"yaml(
kingen: 1
name: arm
joints:
  - { name: q }    # <-
)yaml", 4, 5, "joint 'q' needs 'type'"},
        {"an unknown joint type", R"yaml(
kingen: 1
name: arm
joints:
  - { name: q, type: rotary }    # <-
)yaml", 4, 22, "joint type must be 'revolute' or 'prismatic', not 'rotary'"},
        {"limits that are not a pair", R"yaml(
kingen: 1
name: arm
joints:
  - { name: q, type: revolute, limits: [1] }    # <-
)yaml", 4, 40, "'limits' of joint 'q' must be a list [lower, upper]"},
        {"a frame without a parent", R"yaml(
kingen: 1
name: arm
joints: []
frames:
  - { name: link, transform: "Tz(1)" }    # <-
)yaml", 5, 5, "frame 'link' needs 'parent'"},
        {"a point without 'at'", R"yaml(
kingen: 1
name: arm
joints: []
frames:
  - { name: link, parent: world }
points:
  - { name: tip, frame: link }    # <-
)yaml", 7, 5, "point 'tip' needs 'at'"},
        {"'at' with two coordinates", R"yaml(
kingen: 1
name: arm
joints: []
frames:
  - { name: link, parent: world }
points:
  - { name: tip, frame: link, at: [0, 1] }    # <-
)yaml", 7, 35, "'at' of point 'tip' must be a list [x, y, z]"},
    });
}

TEST_CASE("duplicate names", "[spec][errors]") {
    expect_errors({
        {"two joints", R"yaml(
kingen: 1
name: arm
joints:
  - { name: q, type: revolute }
  - { name: q, type: revolute }    # <-
frames:
  - { name: link, parent: world, transform: "Rz(q)" }
)yaml", 5, 13, "duplicate name 'q' (already declared at line 4)"},
        {"a joint named like a parameter", R"yaml(
kingen: 1
name: arm
parameters:
  q: 1.0
joints:
  - { name: q, type: revolute }    # <-
frames:
  - { name: link, parent: world, transform: "Rz(q)" }
)yaml", 6, 13, "duplicate name 'q' (already declared at line 4)"},
        {"two frames", R"yaml(
kingen: 1
name: arm
joints:
  - { name: q, type: revolute }
frames:
  - { name: link, parent: world, transform: "Rz(q)" }
  - { name: link, parent: world }    # <-
)yaml", 7, 13, "duplicate frame name 'link' (already declared at line 6)"},
        {"a frame named like a DH row's frame", R"yaml(
kingen: 1
name: arm
joints:
  - { name: q, type: revolute }
dh:
  convention: standard
  rows:
    - { joint: q, frame: link }
frames:
  - { name: link, parent: world }    # <-
)yaml", 10, 13, "duplicate frame name 'link' (already declared at line 8)"},
        {"two points", R"yaml(
kingen: 1
name: arm
joints: []
frames:
  - { name: link, parent: world }
points:
  - { name: tip, frame: link, at: [0, 0, 1] }
  - { name: tip, frame: link, at: [0, 0, 2] }    # <-
)yaml", 8, 13, "duplicate point name 'tip' (already declared at line 7)"},
    });
}

TEST_CASE("the frame tree: unknown parents and cycles", "[spec][errors]") {
    expect_errors({
        {"an unknown parent", R"yaml(
kingen: 1
name: arm
joints:
  - { name: q, type: revolute }
frames:
  - { name: link, parent: base, transform: "Rz(q)" }    # <-
)yaml", 6, 27, "unknown parent frame 'base' of frame 'link'"},
        {"an unknown DH parent", R"yaml(
kingen: 1
name: arm
joints:
  - { name: q, type: revolute }
dh:
  convention: standard
  parent: base    # <-
  rows:
    - { joint: q, frame: link }
)yaml", 7, 11, "unknown parent frame 'base' of frame 'link'"},
        {"a -> b -> a", R"yaml(
kingen: 1
name: arm
joints: []
frames:
  - { name: a, parent: b }    # <-
  - { name: b, parent: a }
)yaml", 5, 24, "frame 'a' is on a cycle of parents and never reaches 'world'"},
        {"a frame that is its own parent", R"yaml(
kingen: 1
name: arm
joints: []
frames:
  - { name: base, parent: world }
  - { name: a, parent: a }    # <-
)yaml", 6, 24, "frame 'a' is on a cycle of parents"},
    });
}

// Columns inside a transform count from the first character after the opening quote (column 46 below).
TEST_CASE("transform texts and expressions", "[spec][errors]") {
    const std::string frame_with = R"yaml(
kingen: 1
name: arm
parameters:
  len: 0.5
joints:
  - { name: q, type: revolute }
frames:
  - { name: link, parent: world, transform: "TRANSFORM" }    # <-
)yaml";
    struct TransformCase {
        const char* transform;
        int column;
        const char* message;
    };
    const TransformCase cases[] = {
        {"Rz(q) Tz(len2)", 55, "undefined symbol 'len2'"},
        {"Rz(q) T(0, len2, 0)", 57, "undefined symbol 'len2'"},
        {"Rz(q) Tz(tan(len))", 55, "unknown function 'tan' (allowed: sin, cos, sqrt, deg)"},
        {"Rz(q) Tz(exp(len))", 55, "unknown function 'exp'"},
        {"Rz(q) Rw(q)", 52, "unknown elementary transform 'Rw' (expected Rx, Ry, Rz, Tx, Ty, Tz, T, Rot, RPY, DH or MDH)"},
        {"Rz(q) T(1, 2)", 52, "T takes 3 arguments, got 2"},
        {"Rz(q, 1)", 46, "Rz takes 1 argument, got 2"},
        {"Rz(q) Rot(0, 0, 1)", 52, "Rot takes 4 arguments, got 3"},
        {"Rz(q) Tz()", 55, "empty expression"},
        {"Rz(q) Tz(len", 52, "missing ')' after the arguments of 'Tz'"},
        {"Rz(q) Tz", 54, "expected '(' after 'Tz'"},
        {"Rz(q) + Tz(len)", 52, "expected an elementary transform name, found '+'"},
        {"Rz(q) Tz(len +)", 55, "cannot parse expression 'len +'"},
        {"Tz(1) Rot(0, 0, 0, q)", 52, "the axis of Rot must not be zero"},
    };
    for (const TransformCase& c : cases)
        DYNAMIC_SECTION(c.transform) { expect_error(replaced(frame_with, "TRANSFORM", c.transform), 8, c.column, c.message); }
}

TEST_CASE("expressions outside transforms", "[spec][errors]") {
    expect_errors({
        {"a parameter defined by an unknown name", R"yaml(
kingen: 1
name: arm
parameters:
  a: 2 * b    # <-
joints: []
)yaml", 4, 10, "undefined symbol 'b'"},
        {"a parameter defined by another parameter", R"yaml(
kingen: 1
name: arm
parameters:
  a: 1
  b: 2 * a    # <-
joints: []
)yaml", 5, 10, "undefined symbol 'a'"},
        {"a function name used as a value", R"yaml(
kingen: 1
name: arm
parameters:
  a: sin    # <-
joints: []
)yaml", 4, 6, "'sin' is a function; write sin(x)"},
        {"a limit naming a joint", R"yaml(
kingen: 1
name: arm
joints:
  - { name: q, type: revolute, limits: [0, q] }    # <-
frames:
  - { name: link, parent: world, transform: "Rz(q)" }
)yaml", 4, 44, "undefined symbol 'q'"},
        {"a point coordinate naming an unknown symbol", R"yaml(
kingen: 1
name: arm
joints: []
frames:
  - { name: link, parent: world }
points:
  - { name: tip, frame: link, at: [0, 0, "2 * len"] }    # <-
)yaml", 7, 47, "undefined symbol 'len'"},
    });
}

TEST_CASE("joint usage: declared, kind and affinity", "[spec][errors]") {
    expect_errors({
        {"a joint declared but unused", R"yaml(
kingen: 1
name: arm
joints:
  - { name: q, type: revolute }
  - { name: r, type: revolute }    # <-
frames:
  - { name: link, parent: world, transform: "Rz(q)" }
)yaml", 5, 13, "joint 'r' is declared but never used"},
        {"a revolute joint in a translation", R"yaml(
kingen: 1
name: arm
joints:
  - { name: q, type: revolute }
frames:
  - { name: link, parent: world, transform: "Rz(q) Tx(q)" }    # <-
)yaml", 6, 52, "revolute joint 'q' is used in a translation of frame 'link'"},
        {"a prismatic joint in a rotation", R"yaml(
kingen: 1
name: arm
joints:
  - { name: d, type: prismatic }
frames:
  - { name: link, parent: world, transform: "Tz(d) Rx(d)" }    # <-
)yaml", 6, 52, "prismatic joint 'd' is used in a rotation of frame 'link'"},
        {"sin(q)", R"yaml(
kingen: 1
name: arm
joints:
  - { name: q, type: revolute }
frames:
  - { name: link, parent: world, transform: "Tz(1) Rz(sin(q))" }    # <-
)yaml", 6, 52, "joint 'q' enters non-affinely in frame 'link' (as sin(q)); a joint may only appear as k*q + c"},
        {"q^2", R"yaml(
kingen: 1
name: arm
joints:
  - { name: q, type: revolute }
frames:
  - { name: link, parent: world, transform: "Rz(q^2)" }    # <-
)yaml", 6, 46, "joint 'q' enters non-affinely in frame 'link' (as q^2)"},
        {"q1*q2", R"yaml(
kingen: 1
name: arm
joints:
  - { name: q1, type: revolute }
  - { name: q2, type: revolute }
frames:
  - { name: link, parent: world, transform: "Rz(q2) Rz(q1*q2)" }    # <-
)yaml", 7, 53, "joint 'q1' enters non-affinely in frame 'link' (as "},  // GiNaC may print q2*q1
        {"a joint in a rotation axis", R"yaml(
kingen: 1
name: arm
joints:
  - { name: q, type: revolute }
frames:
  - { name: link, parent: world, transform: "Rz(q) Rot(1, q, 0, 1)" }    # <-
)yaml", 6, 52, "joint 'q' may not appear in a rotation axis"},
        {"a joint in a point coordinate", R"yaml(
kingen: 1
name: arm
joints:
  - { name: q, type: revolute }
frames:
  - { name: link, parent: world, transform: "Rz(q)" }
points:
  - { name: tip, frame: link, at: [0, q, 0] }    # <-
)yaml", 8, 39, "a point's coordinates may not depend on joint 'q'; move the point with a frame instead"},
        {"a point in an unknown frame", R"yaml(
kingen: 1
name: arm
joints: []
frames:
  - { name: link, parent: world }
points:
  - { name: tip, frame: hand, at: [0, 0, 1] }    # <-
)yaml", 7, 25, "point 'tip' is in unknown frame 'hand'"},
    });
}

// Every name becomes a C++ identifier in generated code; NAME is replaced by each bad name in turn.
TEST_CASE("names that are not valid C++ identifiers", "[spec][errors]") {
    struct Place {
        const char* what;     // how the message names it
        const char* yaml;
        int line, column;
    };
    const Place places[] = {
        {"the chain name", R"yaml(
kingen: 1
name: NAME    # <-
joints: []
)yaml", 2, 7},
        {"frame name", R"yaml(
kingen: 1
name: arm
joints: []
frames:
  - { name: NAME, parent: world }    # <-
)yaml", 5, 13},
        {"joint", R"yaml(
kingen: 1
name: arm
joints:
  - { name: NAME, type: revolute }    # <-
)yaml", 4, 13},
        {"parameter", R"yaml(
kingen: 1
name: arm
parameters:
  NAME: 1.0    # <-
joints: []
)yaml", 4, 3},
        {"point name", R"yaml(
kingen: 1
name: arm
joints: []
frames:
  - { name: link, parent: world }
points:
  - { name: NAME, frame: link, at: [0, 0, 0] }    # <-
)yaml", 7, 13},
    };
    const char* const bad_names[] = {"2arm", "my-arm", "class", "_Arm", "my__arm"};
    for (const Place& p : places)
        for (const std::string name : bad_names)
            DYNAMIC_SECTION(p.what << " " << name) {
                const std::string suffix = name == "class" ? " (it is a C++ keyword)" : "";
                expect_error(replaced(p.yaml, "NAME", name), p.line, p.column,
                             std::string(p.what) + " '" + name + "' is not a valid C++ identifier" + suffix);
            }
}

TEST_CASE("reserved names", "[spec][errors]") {
    expect_errors({
        {"'world' as a frame", R"yaml(
kingen: 1
name: arm
joints: []
frames:
  - { name: world, parent: world }    # <-
)yaml", 5, 13, "'world' is the implicit root frame; choose another name"},
        {"'world' as a DH frame", R"yaml(
kingen: 1
name: arm
joints:
  - { name: q, type: revolute }
dh:
  convention: standard
  rows:
    - { joint: q, frame: world }    # <-
)yaml", 8, 26, "'world' is the implicit root frame"},
        {"'pi' as a parameter", R"yaml(
kingen: 1
name: arm
parameters:
  pi: 3.14    # <-
joints: []
)yaml", 4, 3, "parameter 'pi' is a reserved name in expressions"},
        {"'sin' as a joint", R"yaml(
kingen: 1
name: arm
joints:
  - { name: sin, type: revolute }    # <-
)yaml", 4, 13, "joint 'sin' is a reserved name in expressions"},
        {"'deg' as a parameter", R"yaml(
kingen: 1
name: arm
parameters:
  deg: 1    # <-
joints: []
)yaml", 4, 3, "parameter 'deg' is a reserved name in expressions"},
    });
}

TEST_CASE("DH tables", "[spec][errors][dh]") {
    expect_errors({
        {"an unknown convention", R"yaml(
kingen: 1
name: arm
joints:
  - { name: q, type: revolute }
dh:
  convention: craig    # <-
  rows:
    - { joint: q, frame: link }
)yaml", 6, 15, "DH convention must be 'standard' or 'modified', not 'craig'"},
        {"no rows", R"yaml(
kingen: 1
name: arm
joints: []
dh:
  convention: standard    # <- the table's mapping starts here
)yaml", 5, 3, "'dh' needs 'rows'"},
        {"a joint that is not declared", R"yaml(
kingen: 1
name: arm
joints:
  - { name: q, type: revolute }
dh:
  convention: standard
  rows:
    - { joint: q9, frame: link }    # <-
)yaml", 8, 16, "joint 'q9' is not declared in 'joints'"},
        {"'theta' in a revolute row", R"yaml(
kingen: 1
name: arm
joints:
  - { name: q, type: revolute }
dh:
  convention: standard
  rows:
    - { joint: q, frame: link, theta: 0.1 }    # <-
)yaml", 8, 39, "a revolute row's theta is its joint plus 'offset'; remove 'theta'"},
        {"'d' in a prismatic row", R"yaml(
kingen: 1
name: arm
joints:
  - { name: s, type: prismatic }
dh:
  convention: modified
  rows:
    - { joint: s, frame: link, d: 0.1 }    # <-
)yaml", 8, 35, "a prismatic row's d is its joint plus 'offset'; remove 'd'"},
        {"'offset' without a joint", R"yaml(
kingen: 1
name: arm
joints: []
dh:
  convention: standard
  rows:
    - { frame: link, offset: 0.1 }    # <-
)yaml", 7, 30, "'offset' needs a 'joint' in the same row"},
        {"'type' without a joint", R"yaml(
kingen: 1
name: arm
joints: []
dh:
  convention: standard
  rows:
    - { frame: link, type: revolute }    # <-
)yaml", 7, 28, "'type' needs a 'joint' in the same row"},
        {"a row type contradicting the joint", R"yaml(
kingen: 1
name: arm
joints:
  - { name: q, type: revolute }
dh:
  convention: standard
  rows:
    - { joint: q, type: prismatic, frame: link }    # <-
)yaml", 8, 25, "row type 'prismatic' contradicts joint 'q', declared revolute"},
        {"a tool with a parent", R"yaml(
kingen: 1
name: arm
joints:
  - { name: q, type: revolute }
dh:
  convention: standard
  rows:
    - { joint: q, frame: link }
  tool: { name: flange, parent: link, transform: "Tz(0.1)" }    # <-
)yaml", 9, 33, "the DH tool's parent is the last row's frame; remove 'parent'"},
        {"an undefined symbol in a row", R"yaml(
kingen: 1
name: arm
joints:
  - { name: q, type: revolute }
dh:
  convention: standard
  rows:
    - { joint: q, frame: link, a: "2 * l1" }    # <-
)yaml", 8, 40, "undefined symbol 'l1'"},
    });
}

TEST_CASE("joint limits", "[spec][errors]") {
    expect_errors({
        {"lower > upper", R"yaml(
kingen: 1
name: arm
joints:
  - { name: q, type: revolute, limits: [1, -1] }    # <-
frames:
  - { name: link, parent: world, transform: "Rz(q)" }
)yaml", 4, 41, "the lower limit of joint 'q' exceeds its upper limit"},
        {"lower > upper through a parameter", R"yaml(
kingen: 1
name: arm
parameters:
  stroke: 0.5
joints:
  - { name: s, type: prismatic, limits: [stroke, 0.2] }    # <-
frames:
  - { name: link, parent: world, transform: "Tz(s)" }
)yaml", 6, 42, "the lower limit of joint 's' exceeds its upper limit"},
    });
}

// Values that only go wrong when evaluated: caught by `kingen check`, with their location.
TEST_CASE("a parameter with a complex value is rejected", "[spec][errors]") {
    expect_error(R"yaml(
kingen: 1
name: arm
parameters:
  a: sqrt(-1)    # <-
joints:
  - { name: q, type: revolute }
frames:
  - { name: link, parent: world, transform: "Rz(q) Tz(a)" }
)yaml", 4, 6, "the value of parameter 'a' must be a real constant");
}

TEST_CASE("a Rot axis that is zero at the parameter defaults is rejected", "[spec][errors]") {
    expect_error(R"yaml(
kingen: 1
name: arm
parameters:
  len: 0.5
joints:
  - { name: q, type: revolute }
frames:
  - { name: link, parent: world, transform: "Tz(1) Rot(len - 0.5, 0, 0, q)" }    # <-
)yaml", 8, 52, "the axis of Rot is zero at the parameters' values");
}

// A block scalar's text starts on the line after its indicator.
TEST_CASE("an error inside a YAML block scalar is located on its own line",
          "[spec][errors]") {
    expect_error(R"yaml(
kingen: 1
name: arm
joints:
  - { name: q, type: revolute }
frames:
  - name: link
    parent: world
    transform: >-
      Rz(q)
      Tz(len2)
)yaml", 10, 10, "undefined symbol 'len2'");
}

TEST_CASE("every spec in specs/ builds", "[spec][valid]") {
    std::set<std::string> names;
    for (const auto& entry : std::filesystem::directory_iterator(KINGEN_SPECS_DIR))
        if (entry.path().extension() == ".yaml") names.insert(entry.path().stem().string());
    for (const char* known : {"chained_pose", "panda", "tower_crane", "two_link_arm", "ur5"}) CHECK(names.count(known));
    for (const std::string& name : names)
        DYNAMIC_SECTION(name) {
            const model::Model m = model::load(std::string(KINGEN_SPECS_DIR) + "/" + name + ".yaml");
            CHECK(m.name == name);
            CHECK(m.frames.size() > 1);
        }
}

TEST_CASE("valid corner cases are accepted", "[spec][valid]") {
    SECTION("joints: [] and a frame without a transform") {
        const model::Model m = build(R"yaml(
kingen: 1
name: fixed
joints: []
frames:
  - { name: base, parent: world }
)yaml");
        CHECK(m.dof() == 0);
        REQUIRE(m.frames.size() == 2);
        CHECK(m.frames[1].motions.empty());
    }
    SECTION("deg(90) and pi/2 are exactly Pi/2") {
        const model::ExpressionParser parser({});
        CHECK(parser.parse("deg(90)", {file, 1, 1}).is_equal(GiNaC::Pi / 2));
        CHECK(parser.parse("pi/2", {file, 1, 1}).is_equal(GiNaC::Pi / 2));
        CHECK(parser.parse("deg(-180)", {file, 1, 1}).is_equal(-GiNaC::Pi));

        const model::Model m = build(R"yaml(
kingen: 1
name: angles
parameters:
  a: deg(90)
  b: pi/2
joints: []
frames:
  - { name: f, parent: world, transform: "Rz(deg(90)) Rx(pi/2)" }
)yaml");
        REQUIRE(m.parameters.size() == 2);
        CHECK(m.parameters[0].value.is_equal(GiNaC::Pi / 2));
        CHECK(m.parameters[1].value.is_equal(GiNaC::Pi / 2));
        REQUIRE(m.frames.size() == 2);
        REQUIRE(m.frames[1].motions.size() == 2);
        CHECK(m.frames[1].motions[0].amount.is_equal(GiNaC::Pi / 2));
        CHECK(m.frames[1].motions[1].amount.is_equal(GiNaC::Pi / 2));
    }
    SECTION("a coupled joint drives two transforms, and k*q + c is affine") {
        const model::Model m = build(R"yaml(
kingen: 1
name: coupled
parameters:
  k: 2
  c: 0.25
joints:
  - { name: q, type: revolute }
  - { name: s, type: prismatic }
frames:
  - { name: a, parent: world, transform: "Rz(q) Tz(k*s + c)" }
  - { name: b, parent: a,     transform: "Rx(k*q + c) Ty(-s/2 + 1)" }
)yaml");
        CHECK(m.dof() == 2);
        REQUIRE(m.frames.size() == 3);
        const GiNaC::ex q = m.joints[0].symbol, s = m.joints[1].symbol;
        const GiNaC::ex k = m.parameters[0].symbol, c = m.parameters[1].symbol;
        REQUIRE(m.frames[2].motions.size() == 2);
        CHECK((m.frames[1].motions[0].amount - q).is_zero());
        CHECK((m.frames[1].motions[1].amount - (k * s + c)).expand().is_zero());
        CHECK((m.frames[2].motions[0].amount - (k * q + c)).expand().is_zero());
    }
    SECTION("a DH row with an offset, and a row without a joint") {
        const model::Model m = build(R"yaml(
kingen: 1
name: dh_offset
joints:
  - { name: q, type: revolute }
dh:
  convention: standard
  rows:
    - { joint: q, type: revolute, offset: pi/2, d: 1 }
    - { theta: pi, a: 2 }
)yaml");
        REQUIRE(m.frames.size() == 3);
        CHECK(m.frames[1].name == "link1");
        CHECK(m.frames[2].name == "link2");
        CHECK((m.frames[1].motions[0].amount - (m.joints[0].symbol + GiNaC::Pi / 2)).is_zero());
    }
}
