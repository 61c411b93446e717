// Spec validation: the corpus of bad specs, a case for every diagnostic of kingen/diagnostics.hpp checked for its
// diagnostic, message and line:column, and the test that no registered diagnostic lacks a case; valid corner cases.
#include "cli_runner.hpp"
#include "kingen/cli/commands.hpp"
#include "kingen/diagnostics.hpp"
#include "kingen/emit/banner.hpp"
#include "kingen/model/build.hpp"
#include "kingen/model/expression.hpp"
#include "kingen/spec/load.hpp"
#include "kingen/urdf/read.hpp"
#include "kingen/version.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <filesystem>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace {

using namespace kingen;
using test::TempDir;
using test::write_file;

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

// How a case reads its spec: model::load, or `kingen generate` (C++, C++ --simd or --lang c) for the errors
// found only in the header it would write, or urdf::load then model::build for a robot description (the case's
// text is then the URDF, written as test.urdf).
enum class Through { load, generate, generate_simd, generate_c, urdf };

// A bad spec: loading it raises `id` (an error from spec::load or model::build, a warning from `kingen check`,
// or an error of `kingen generate`) at exactly line:column, with a message containing `message`.
struct Case {
    Diagnostic id;
    std::string what;
    std::optional<std::string> yaml;  // the offending line is marked "# <-"; none: there is no such file
    int line, column;
    std::string message;
    Through through = Through::load;
};

struct Group {
    std::string title;
    std::vector<Case> cases;
};

// "file:line:column", or "file" for the file as a whole.
std::string position(const std::string& path, int line, int column) {
    return line == 0 ? path : path + ":" + std::to_string(line) + ":" + std::to_string(column);
}

// `kingen generate` as the command line runs it, writing into `output`.
void generate(const Case& c, const std::string& path, const std::string& output) {
    std::vector<std::string> arguments{"generate", path, "-o", output};
    if (c.through == Through::generate_simd) arguments.push_back("--simd");
    if (c.through == Through::generate_c) arguments.insert(arguments.end(), {"--lang", "c"});
    std::reverse(arguments.begin(), arguments.end());  // CLI11 takes them last first
    CLI::App app;
    int exit_code = 0;
    cli::add_generate(app, exit_code);
    app.parse(arguments);
}

void expect_error(const Case& c, const std::string& path, const std::string& output) {
    try {
        if (c.through == Through::load) model::load(path);
        else if (c.through == Through::urdf) model::build(urdf::load(path));
        else generate(c, path, output);
    } catch (const Error& e) {
        CHECK(!std::filesystem::exists(output));  // no partial output
        INFO("diagnostic: " << e.what());
        REQUIRE(e.diagnostic().has_value());
        CHECK(info(*e.diagnostic()).name == std::string(info(c.id).name));
        CHECK(e.where().file == path);
        CHECK(e.where().line == c.line);
        CHECK(e.where().column == c.column);
        CHECK_THAT(e.message(), Catch::Contains(c.message));
        CHECK(std::string(e.what()) == position(path, c.line, c.column) + ": error: " + e.message());
        return;
    }
    FAIL("the spec was accepted; expected an error containing \"" << c.message << "\"");
}

void expect_warning(const Case& c, const std::string& path) {
    const WarningCollector collected;
    std::ostringstream summary;
    CHECK(cli::check({path, {}}, summary) == 0);
    CHECK_THAT(summary.str(), Catch::StartsWith(path + ": ok\n"));
    REQUIRE(collected.warnings().size() == 1);
    const Warning& w = collected.warnings().front();
    INFO("diagnostic: " << w.text());
    CHECK(info(w.id).name == std::string(info(c.id).name));
    CHECK(w.where.file == path);
    CHECK(w.where.line == c.line);
    CHECK(w.where.column == c.column);
    CHECK_THAT(w.message, Catch::Contains(c.message));
    CHECK(w.text() == position(path, c.line, c.column) + ": warning: " + w.message);
}

// Through the front door: the spec is a file, read by model::load or by `kingen check`.
void expect(const Case& c) {
    const TempDir dir;
    const std::string path = dir / (c.through == Through::urdf ? "test.urdf" : file);
    if (c.yaml) write_file(path, without_leading_newline(*c.yaml));
    if (info(c.id).severity == Severity::warning) expect_warning(c, path);
    else expect_error(c, path, dir / "out");
}

// Columns inside a transform count from the first character after the opening quote (column 46 here).
std::vector<Case> transform_cases() {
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
        Diagnostic id;
        const char* transform;
        int column;
        const char* message;
    };
    const TransformCase cases[] = {
        {Diagnostic::undefined_symbol, "Rz(q) Tz(len2)", 55, "undefined symbol 'len2'"},
        {Diagnostic::undefined_symbol, "Rz(q) T(0, len2, 0)", 57, "undefined symbol 'len2'"},
        {Diagnostic::unknown_function, "Rz(q) Tz(tan(len))", 55, "unknown function 'tan' (allowed: sin, cos, sqrt, deg)"},
        {Diagnostic::unknown_function, "Rz(q) Tz(exp(len))", 55, "unknown function 'exp'"},
        {Diagnostic::malformed_number, "Rz(q) Tz(1e-99999999999999999999.99)", 55,  // hung GiNaC's own reader
         "'1e-99999999999999999999.99' is not a number"},
        {Diagnostic::malformed_number, "Rz(q) Tz(2len)", 55, "'2len' is not a number"},
        {Diagnostic::malformed_number, "Rz(q) Tz(1.2.3)", 55, "'1.2.3' is not a number"},
        {Diagnostic::function_arity, "Rz(q) Tz(sin())", 55, "'sin' takes one argument: write sin(x)"},  // crashed GiNaC
        {Diagnostic::function_arity, "Rz(q) Tz(deg( ))", 55, "'deg' takes one argument: write deg(x)"},
        {Diagnostic::function_arity, "Rz(q) Tz(sqrt(len, 1))", 55, "'sqrt' takes one argument: write sqrt(x)"},
        {Diagnostic::unknown_transform, "Rz(q) Rw(q)", 52,
         "unknown elementary transform 'Rw' (expected Rx, Ry, Rz, Tx, Ty, Tz, T, Rot, Tu, RPY, DH or MDH)"},
        {Diagnostic::wrong_arity, "Rz(q) T(1, 2)", 52, "T takes 3 arguments, got 2"},
        {Diagnostic::wrong_arity, "Rz(q, 1)", 46, "Rz takes 1 argument, got 2"},
        {Diagnostic::wrong_arity, "Rz(q) Rot(0, 0, 1)", 52, "Rot takes 4 arguments, got 3"},
        {Diagnostic::empty_expression, "Rz(q) Tz()", 55, "empty expression"},
        {Diagnostic::missing_parenthesis, "Rz(q) Tz(len", 52, "missing ')' after the arguments of 'Tz'"},
        {Diagnostic::expected_parenthesis, "Rz(q) Tz", 54, "expected '(' after 'Tz'"},
        {Diagnostic::expected_transform_name, "Rz(q) + Tz(len)", 52, "expected an elementary transform name, found '+'"},
        {Diagnostic::cannot_parse, "Rz(q) Tz(len +)", 55, "cannot parse expression 'len +'"},
        {Diagnostic::cannot_parse, "Rz(q) T(0,  len +, 0)", 58, "cannot parse expression 'len +'"},  // at its first character
        {Diagnostic::zero_axis, "Tz(1) Rot(0, 0, 0, q)", 52, "the axis of Rot is zero at the parameters' defaults"},
        {Diagnostic::zero_axis, "Tz(1) Rot(len - 0.5, 0, 0, q)", 52, "the axis of Rot is zero at the parameters' defaults"},
        {Diagnostic::zero_axis, "Rz(q) Tu(0, len - 0.5, 0, 1)", 52, "the axis of Tu is zero at the parameters' defaults"},
    };
    std::vector<Case> out;
    for (const TransformCase& c : cases)
        out.push_back({c.id, c.transform, replaced(frame_with, "TRANSFORM", c.transform), 8, c.column, c.message});
    return out;
}

// Expressions built to exhaust kingen: nesting, numbers and powers beyond their bounds, values that are not
// real numbers (columns inside the transform count from 46, as in transform_cases).
std::vector<Case> hostile_expression_cases() {
    const std::string frame_with = R"yaml(
kingen: 1
name: arm
parameters:
  l: 1.0
  k: 0
joints:
  - { name: q, type: revolute }
frames:
  - { name: link, parent: world, transform: "Rz(q) TRANSFORM" }    # <-
)yaml";
    const auto nested = [](const std::string& open, int n) {
        std::string text;
        for (int i = 0; i < n; ++i) text += open;
        return text + "1" + std::string(static_cast<std::size_t>(n), ')');
    };
    const auto c = [&](Diagnostic id, const std::string& what, const std::string& transform, int column,
                       const std::string& message) {
        return Case{id, what, replaced(frame_with, "TRANSFORM", transform), 9, column, message};
    };
    const std::string deep = "the expression nests more than 200 levels deep";
    return {
        // The 201st parenthesis (column 55 + 200) passes the bound; GiNaC's parser never sees the text.
        c(Diagnostic::too_deep, "10,000 nested parentheses", "Tz(" + nested("(", 10000) + ")", 255, deep),
        c(Diagnostic::too_deep, "1,000,000 nested parentheses", "Tz(" + nested("(", 1000000) + ")", 255, deep),
        c(Diagnostic::too_deep, "10,000 nested sin(...)", "Tz(" + nested("sin(", 10000) + ")", 858, deep),
        c(Diagnostic::too_deep, "100,000 signs", "Tz(" + std::string(100000, '-') + "1)", 255, deep),
        c(Diagnostic::number_too_long, "1e999999999999", "Tz(1e999999999999)", 55,
          "the number '1e999999999999' is out of range: at most 1000 digits and a decimal exponent within +-1000"),
        c(Diagnostic::number_too_long, "an exponent of -9223372036854775808", "Tz(1e-9223372036854775808)", 55,
          "the number '1e-9223372036854775808' is out of range"),
        c(Diagnostic::number_too_long, "1001 digits", "Tz(" + std::string(1001, '7') + ")", 55,
          "the number '" + std::string(40, '7') + "...' is out of range"),
        c(Diagnostic::power_too_large, "2^(2^64)", "Tz(2^(2^64))", 55,
          "'2^(2^64)' is too large to compute exactly (a power of more than 100000 bits)"),
        c(Diagnostic::too_large, "2^100000", "Tz(2^100000)", 55,
          "'2^100000' is 9.9900209301438450794E30102 at the parameters' defaults, too large for a double"),
        c(Diagnostic::not_real, "Tx(sqrt(-1))", "Tx(sqrt(-1))", 55,
          "'sqrt(-1)' is I at the parameters' defaults, not a real number"),
        c(Diagnostic::not_real, "(-8)^(1/3)", "Tx((-8)^(1/3))", 55,
          "'(-8)^(1/3)' is 1.0+1.7320508075688772935*I at the parameters' defaults, not a real number"),
        c(Diagnostic::divides_by_zero_literally, "l/0: a literal division by zero", "Tz(l/0)", 55, "'l/0' divides by zero"),
        c(Diagnostic::zero_to_the_zero, "(l-1)^(l-1) with l: 1.0", "Tz((l-1)^(l-1))", 55,
          "'(l-1)^(l-1)' is 0^0 at the parameters' defaults, which is undefined"),
        c(Diagnostic::zero_to_the_zero, "a literal 0^0", "Tz(0^0)", 55, "'0^0' is 0^0"),
        c(Diagnostic::vanishing_joint, "Rz(k*q) with k: 0", "Rz(k*q)", 55,
          "joint 'q' drops out of 'k*q' at the parameters' defaults: its coefficient is zero"),
        {Diagnostic::not_real, "Rz(q1 + sqrt(-1))", R"yaml(
kingen: 1
name: arm
joints:
  - { name: q1, type: revolute }
frames:
  - { name: link, parent: world, transform: "Rz(q1 + sqrt(-1))" }    # <-
)yaml", 6, 49, "'q1 + sqrt(-1)' is q1 + I at the parameters' defaults, not a real number"},
        {Diagnostic::not_real, "a point at sqrt(-1)", R"yaml(
kingen: 1
name: arm
joints: []
frames:
  - { name: link, parent: world }
points:
  - { name: tip, frame: link, at: [0, 0, "sqrt(-1)"] }    # <-
)yaml", 7, 43, "'sqrt(-1)' is I at the parameters' defaults, not a real number"},
        {Diagnostic::not_real, "limits [sqrt(-1), 1]", R"yaml(
kingen: 1
name: arm
joints:
  - { name: q, type: revolute, limits: [sqrt(-1), 1] }    # <-
frames:
  - { name: link, parent: world, transform: "Rz(q)" }
)yaml", 4, 41, "'sqrt(-1)' is I at the parameters' defaults, not a real number"},
        {Diagnostic::power_too_large, "a parameter 2^(2^64)", R"yaml(
kingen: 1
name: arm
parameters:
  a: 2^(2^64)    # <-
joints: []
)yaml", 4, 6, "'2^(2^64)' is too large to compute exactly"},
    };
}

// Every name becomes a C++ identifier in generated code; NAME is replaced by each bad name in turn.
std::vector<Case> name_cases() {
    struct Place {
        const char* what;  // how the message names it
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
        {"loop name", R"yaml(
kingen: 1
name: arm
joints:
  - { name: q, type: revolute }
frames:
  - { name: a, parent: world, transform: "Rz(q) Tx(1)" }
loops:
  - { name: NAME, frame: a, to: world, constrain: [x] }    # <-
)yaml", 8, 13},
    };
    std::vector<Case> out;
    for (const Place& p : places)
        for (const std::string name : {"2arm", "my-arm", "class", "_Arm", "my__arm"}) {
            const bool keyword = name == "class";
            out.push_back({keyword ? Diagnostic::keyword_identifier : Diagnostic::invalid_identifier,
                           std::string(p.what) + " " + name, replaced(p.yaml, "NAME", name), p.line, p.column,
                           std::string(p.what) + " '" + name + "' is not a valid C++ identifier" +
                               (keyword ? " (it is a C++ keyword)" : "")});
        }
    return out;
}

// Names a header emits unprefixed (the chain's, the parameters' as Params members) that C or its library reserves.
std::vector<Case> c_reserved_parameter_cases() {
    std::vector<Case> out;
    for (const char* name : {"NAN", "INFINITY", "EOF", "errno", "assert", "restrict", "M_PI", "EDOM", "INT_MAX"}) {
        const std::string n = name;
        out.push_back({Diagnostic::c_reserved_name, "'" + n + "' as a parameter",
                       "\nkingen: 1\nname: arm\nparameters:\n  " + n + ": 1.0    # <-\njoints: []\n", 4, 3,
                       "parameter '" + n + "' is reserved in C or C++"});
    }
    return out;
}

// A chain with a frame `link` (driven by q) and a point `tip` on it; OUTPUT is the output under test.
std::vector<Case> output_cases() {
    const std::string with = R"yaml(
kingen: 1
name: arm
joints:
  - { name: q, type: revolute }
frames:
  - { name: link, parent: world, transform: "Rz(q) Tx(1)" }
points:
  - { name: tip, frame: link, at: [1, 0, 0] }
outputs:
  - OUTPUT    # <-
)yaml";
    const auto output = [&](Diagnostic id, const char* o, int column, const char* message) {
        return Case{id, o, replaced(with, "OUTPUT", o), 10, column, message};
    };
    return {
        output(Diagnostic::output_kind, "{ jacobian: link, orientation: link, as: zyz }", 5,
               "an output names either 'jacobian: F' or 'orientation: F' (with 'as:')"),
        output(Diagnostic::output_kind, "{ as: zyz }", 5, "an output names either 'jacobian: F' or 'orientation: F'"),
        output(Diagnostic::orientation_without_as, "{ orientation: link }", 5,
               "an orientation output needs 'as' (e.g. as: zyz)"),
        output(Diagnostic::as_without_orientation, "{ jacobian: link, as: zyz }", 27, "'as' belongs to orientation outputs"),
        output(Diagnostic::orientation_of_unknown_frame, "{ orientation: hand, as: zyz }", 20,
               "orientation of unknown or fixed frame 'hand'"),
        output(Diagnostic::orientation_of_unknown_frame, "{ orientation: world, as: zyz }", 20,
               "orientation of unknown or fixed frame 'world'"),
        output(Diagnostic::unknown_orientation, "{ orientation: link, as: zyzz }", 30,
               "unknown orientation 'zyzz' (expected one of: "),
        output(Diagnostic::jacobian_of_world, "{ jacobian: world }", 17,
               "the Jacobian of 'world' is zero; name a moving frame"),
        output(Diagnostic::jacobian_of_unknown, "{ jacobian: hand }", 17, "Jacobian of unknown frame or point 'hand'"),
        output(Diagnostic::not_a_mapping, "link", 5, "an output must be a mapping of keys to values"),
        {Diagnostic::jacobian_without_joints, "a Jacobian of a chain without joints", R"yaml(
kingen: 1
name: arm
joints: []
frames:
  - { name: link, parent: world, transform: "Tx(1)" }
outputs:
  - { jacobian: link }    # <-
)yaml", 7, 17, "a Jacobian needs joints; this chain has none"},
    };
}

// A chain with frame `a` (driven by q) and point `tip` on it; LOOP is the loop under test.
std::vector<Case> loop_cases() {
    const std::string with = R"yaml(
kingen: 1
name: arm
joints:
  - { name: q, type: revolute }
frames:
  - { name: a, parent: world, transform: "Rz(q) Tx(1)" }
points:
  - { name: tip, frame: a, at: [1, 0, 0] }
loops:
  - LOOP    # <-
)yaml";
    const auto loop = [&](Diagnostic id, const char* l, int column, const char* message) {
        return Case{id, l, replaced(with, "LOOP", l), 10, column, message};
    };
    const std::string closed = replaced(with, "LOOP", "{ name: c, frame: a, to: world, constrain: [x] }");
    return {
        loop(Diagnostic::exactly_one_key, "{ name: c, to: world, constrain: [x] }", 5,
             "loop 'c' needs exactly one of 'frame' and 'point'"),
        loop(Diagnostic::exactly_one_key, "{ name: c, frame: a, point: tip, to: world, constrain: [x] }", 5,
             "loop 'c' needs exactly one of 'frame' and 'point'"),
        loop(Diagnostic::exactly_one_key, "{ name: c, frame: a, constrain: [x] }", 5,
             "loop 'c' needs exactly one of 'to' and 'to_point'"),
        loop(Diagnostic::missing_constrain, "{ name: c, frame: a, to: world }", 5,
             "loop 'c' needs 'constrain' (a list of x, y, z, rx, ry, rz)"),
        loop(Diagnostic::missing_key, "{ frame: a, to: world, constrain: [x] }", 5, "a loop needs 'name'"),
        {Diagnostic::loop_without_joints, "a loop of a chain without joints", R"yaml(
kingen: 1
name: arm
joints: []
frames:
  - { name: a, parent: world, transform: "Tx(1)" }
loops:
  - { name: c, frame: a, to: world, constrain: [x] }    # <-
)yaml", 7, 13, "a loop needs joints to close; this chain has none"},
        loop(Diagnostic::not_a_list, "{ name: c, frame: a, to: world, constrain: x }", 48,
             "'constrain' of loop 'c' must be a list"),
        loop(Diagnostic::loop_unknown_end, "{ name: c, point: nib, to: world, constrain: [x] }", 23,
             "loop 'c' names unknown point 'nib'"),
        loop(Diagnostic::loop_unknown_end, "{ name: c, frame: a, to: b, constrain: [x] }", 30,
             "loop 'c' names unknown frame 'b'"),
        loop(Diagnostic::loop_unknown_end, "{ name: c, frame: a, to_point: nib, constrain: [x] }", 36,
             "loop 'c' names unknown point 'nib'"),
        loop(Diagnostic::unknown_component, "{ name: c, frame: a, to: world, constrain: [w] }", 49,
             "unknown component 'w' (expected x, y, z, rx, ry or rz)"),
        loop(Diagnostic::orientation_component_needs_frames, "{ name: c, point: tip, to: world, constrain: [rz] }", 51,
             "orientation components need a frame on both ends (frame: and to:)"),
        loop(Diagnostic::component_twice, "{ name: c, frame: a, to: world, constrain: [x, x] }", 52,
             "component 'x' is constrained twice"),
        loop(Diagnostic::loop_constrains_nothing, "{ name: c, frame: a, to: world, constrain: [] }", 5,
             "loop 'c' constrains nothing"),
        {Diagnostic::duplicate_name, "two loops of one name", closed + "  - { name: c, frame: a, to: world, constrain: [y] }    # <-\n",
         11, 13, "duplicate loop name 'c' (already declared at line 10)"},
        {Diagnostic::independent_unknown_joint, "an unknown independent joint", closed + "independent: [r]    # <-\n",
         11, 15, "'independent' names unknown joint 'r'"},
        {Diagnostic::independent_twice, "an independent joint listed twice", closed + "independent: [q, q]    # <-\n",
         11, 18, "joint 'q' is listed twice in 'independent'"},
        {Diagnostic::not_a_list, "'independent' that is not a list", closed + "independent: q    # <-\n", 11, 14,
         "'independent' must be a list"},
        {Diagnostic::independent_without_loops, "'independent' without loops", R"yaml(
kingen: 1
name: arm
joints:
  - { name: q, type: revolute }
frames:
  - { name: a, parent: world, transform: "Rz(q) Tx(1)" }
independent: [q]    # <-
)yaml", 7, 15, "'independent' needs 'loops': without them every joint is independent"},
    };
}

// Two joints, one closure row x = 2 cos q1 that q2 does not move; INDEPENDENT names the actuated joints.
std::vector<Case> warning_cases() {
    const std::string with = R"yaml(
kingen: 1
name: arm
joints:
  - { name: q1, type: revolute }
  - { name: q2, type: revolute }
frames:
  - { name: a, parent: world, transform: "Rz(q1) Tx(1)" }
  - { name: b, parent: a, transform: "Tx(1) Rz(q2)" }
loops:
  - { name: c, frame: b, to: world, constrain: [x] }
independent: [INDEPENDENT]    # <-
)yaml";
    return {
        {Diagnostic::no_square_partition, "no dependent joint for one constraint", replaced(with, "INDEPENDENT", "q1, q2"),
         11, 15, "2 independent joints leave 0 dependent ones for 1 constraints; no square partition"},
        {Diagnostic::singular_partition, "a dependent joint that does not move the constraint",
         replaced(with, "INDEPENDENT", "q1"), 11, 15,
         "the independent joints make Phi_q of the dependent ones singular at a regular configuration"},
    };
}

// Robot descriptions: each error at the element it is about (the line marked <!-- <- -->).
std::vector<Case> urdf_cases() {
    const std::string joint_of_type = R"xml(
<robot name="r">
  <link name="a"/>
  <link name="b"/>
  <joint name="free" type="TYPE">    <!-- <- -->
    <parent link="a"/>
    <child link="b"/>
  </joint>
</robot>
)xml";
    const Through urdf = Through::urdf;
    return {
        {Diagnostic::malformed_xml, "an element left open", R"xml(
<robot name="r">
  <link name="a">
</robot>    <!-- <- -->
)xml", 3, 1, "malformed XML: Error reading end tag.", urdf},
        {Diagnostic::urdf_rejected, "a revolute joint without <limit>", replaced(joint_of_type, "TYPE", "revolute"), 4, 3,
         "urdfdom rejects the robot description: Joint [free] is of type REVOLUTE but it does not specify limits", urdf},
        {Diagnostic::urdf_rejected, "no <robot> element, at the file", R"xml(
<robt name="r"/>
)xml", 0, 0, "urdfdom rejects the robot description: Could not find the 'robot' element in the xml file", urdf},
        {Diagnostic::duplicate_name, "two links of one name", R"xml(
<robot name="r">
  <link name="a"/>
  <link name="a"/>    <!-- <- -->
</robot>
)xml", 3, 3, "duplicate link name 'a' (already declared at line 2)", urdf},
        {Diagnostic::urdf_unknown_link, "a joint's parent link does not exist", R"xml(
<robot name="r">
  <link name="a"/>
  <joint name="j" type="fixed">
    <parent link="nowhere"/>    <!-- <- -->
    <child link="a"/>
  </joint>
</robot>
)xml", 4, 5, "joint 'j' names unknown parent link 'nowhere'", urdf},
        {Diagnostic::urdf_two_parents, "a link that is the child of two joints", R"xml(
<robot name="r">
  <link name="a"/>
  <link name="b"/>
  <link name="c"/>
  <joint name="j1" type="fixed">
    <parent link="a"/>
    <child link="c"/>
  </joint>
  <joint name="j2" type="fixed">
    <parent link="b"/>
    <child link="c"/>    <!-- <- -->
  </joint>
</robot>
)xml", 11, 5, "link 'c' is the child of joint 'j1' (line 5) and of joint 'j2'; a URDF is a tree", urdf},
        {Diagnostic::urdf_cycle, "a cycle beside the tree", R"xml(
<robot name="r">
  <link name="a"/>
  <link name="b"/>
  <link name="c"/>
  <joint name="j1" type="fixed">
    <parent link="b"/>
    <child link="c"/>
  </joint>
  <joint name="j2" type="fixed">    <!-- <- -->
    <parent link="c"/>
    <child link="b"/>
  </joint>
</robot>
)xml", 9, 3, "joint 'j2' closes a cycle of links: b -> c -> b", urdf},
        {Diagnostic::urdf_two_roots, "two links without a parent", R"xml(
<robot name="r">
  <link name="a"/>
  <link name="b"/>    <!-- <- -->
</robot>
)xml", 3, 3, "links 'a' (line 2) and 'b' both have no parent joint; a URDF has one root link", urdf},
        {Diagnostic::urdf_mimic_unknown_joint, "a mimic of a joint that does not exist", R"xml(
<robot name="r">
  <link name="a"/>
  <link name="b"/>
  <joint name="j" type="continuous">
    <parent link="a"/>
    <child link="b"/>
    <mimic joint="ghost" multiplier="2"/>    <!-- <- -->
  </joint>
</robot>
)xml", 7, 5, "mimic joint 'j' follows unknown joint 'ghost'", urdf},
        {Diagnostic::urdf_mimic_not_free, "a mimic of a mimic", R"xml(
<robot name="r">
  <link name="a"/>
  <link name="b"/>
  <link name="c"/>
  <link name="d"/>
  <joint name="q" type="continuous">
    <parent link="a"/>
    <child link="b"/>
  </joint>
  <joint name="m1" type="continuous">
    <parent link="b"/>
    <child link="c"/>
    <mimic joint="q"/>
  </joint>
  <joint name="m2" type="continuous">
    <parent link="c"/>
    <child link="d"/>
    <mimic joint="m1"/>    <!-- <- -->
  </joint>
</robot>
)xml", 18, 5, "mimic joint 'm2' follows joint 'm1', which is a mimic joint itself", urdf},
        {Diagnostic::urdf_zero_axis, "a zero axis", R"xml(
<robot name="r">
  <link name="a"/>
  <link name="b"/>
  <joint name="j" type="continuous">
    <parent link="a"/>
    <child link="b"/>
    <axis xyz="0 0 0"/>    <!-- <- -->
  </joint>
</robot>
)xml", 7, 5, "joint 'j' has a zero axis", urdf},
        {Diagnostic::urdf_unsupported_joint, "a floating joint", replaced(joint_of_type, "TYPE", "floating"), 4, 3,
         "joint 'free' is floating; kingen reads revolute, continuous, prismatic and fixed joints", urdf},
        {Diagnostic::urdf_unsupported_joint, "a planar joint", replaced(joint_of_type, "TYPE", "planar"), 4, 3,
         "joint 'free' is planar; kingen reads revolute, continuous, prismatic and fixed joints", urdf},
        {Diagnostic::urdf_name_collision, "two link names that map to one identifier", R"xml(
<robot name="r">
  <link name="arm-1"/>
  <link name="arm_1"/>    <!-- <- -->
  <joint name="j" type="fixed">
    <parent link="arm-1"/>
    <child link="arm_1"/>
  </joint>
</robot>
)xml", 3, 3, "link names 'arm-1' (line 2) and 'arm_1' both map to the identifier 'arm_1'", urdf},
    };
}

// Every bad spec, by area.
const std::vector<Group>& corpus() {
    static const std::vector<Group> groups = {
        {"the file, its YAML and the format version", {
        {Diagnostic::cannot_open, "a file that does not exist", std::nullopt, 0, 0, "cannot open the spec file"},
        {Diagnostic::invalid_yaml, "a second ': ' in a plain value", R"yaml(
kingen: 1
name: arm: x
)yaml", 2, 10, "invalid YAML: illegal map value"},
        {Diagnostic::invalid_yaml, "an unclosed flow sequence", R"yaml(
kingen: 1
name: arm
joints: [ { name: q, type: revolute }
)yaml", 4, 1, "invalid YAML: end of sequence flow not found"},  // yaml-cpp notices at the end of the text
        {Diagnostic::second_document, "two documents in one file", R"yaml(
kingen: 1
name: arm
joints: []
---    # <-
kingen: 1
name: other
)yaml", 4, 1, "a second YAML document; a spec file holds one"},
        {Diagnostic::second_document, "an empty second document", "kingen: 1\nname: arm\njoints: []\n---\n", 4, 1,
         "a second YAML document"},
        {Diagnostic::tab_indentation, "a tab before a list entry", "kingen: 1\nname: arm\njoints:\n\t- { name: q, type: revolute }\n",
         4, 1, "tabs are not allowed for indentation in YAML; indent with spaces"},
        {Diagnostic::tab_indentation, "a tab after spaces before a key", "kingen: 1\nname: arm\nparameters:\n  a: 1\n \tb: 2\n",
         5, 2, "tabs are not allowed for indentation in YAML"},
        {Diagnostic::empty_spec, "an empty document", R"yaml(
# nothing here
)yaml", 1, 1, "the spec is empty"},
        {Diagnostic::not_a_mapping, "a list instead of a mapping", R"yaml(
- kingen: 1
)yaml", 1, 1, "the spec must be a mapping"},
        {Diagnostic::missing_key, "no 'kingen:'", R"yaml(
name: arm
joints: []
)yaml", 1, 1, "the spec needs 'kingen'"},
        {Diagnostic::unsupported_format, "format version 2", R"yaml(
kingen: 2
name: arm
joints: []
)yaml", 1, 9, "unsupported spec format 'kingen: 2' (this kingen reads format 1)"},
        {Diagnostic::missing_key, "no 'name:'", R"yaml(
kingen: 1
joints: []
)yaml", 1, 1, "the spec needs 'name'"},
        {Diagnostic::not_a_value, "a list as the name", R"yaml(
kingen: 1
name: [arm, leg]    # <-
joints: []
)yaml", 2, 7, "'name' of the spec must be a single value"},
        {Diagnostic::not_a_list, "a mapping as 'joints'", R"yaml(
kingen: 1
name: arm
joints: { name: q, type: revolute }    # <-
)yaml", 3, 9, "'joints' must be a list"},
        }},
        {"unknown keys are rejected where they are written", {
        {Diagnostic::unknown_key, "top level", R"yaml(
kingen: 1
name: arm
joint: []    # <-
)yaml", 3, 1, "unknown key 'joint' in the spec (expected one of: kingen, name, description"},
        {Diagnostic::unknown_key, "in a joint", R"yaml(
kingen: 1
name: arm
joints:
  - { name: q, type: revolute, limit: [0, 1] }    # <-
frames:
  - { name: link, parent: world, transform: "Rz(q)" }
)yaml", 4, 32, "unknown key 'limit' in a joint (expected one of: name, type, limits, velocity, urdf_name)"},
        {Diagnostic::unknown_key, "in a frame", R"yaml(
kingen: 1
name: arm
joints:
  - { name: q, type: revolute }
frames:
  - { name: link, parent: world, transfrom: "Rz(q)" }    # <-
)yaml", 6, 34, "unknown key 'transfrom' in a frame (expected one of: name, parent, transform, urdf_name)"},
        {Diagnostic::unknown_key, "in a DH table", R"yaml(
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
        {Diagnostic::unknown_key, "in a DH row", R"yaml(
kingen: 1
name: arm
joints:
  - { name: q, type: revolute }
dh:
  convention: standard
  rows:
    - { joint: q, frame: link, alfa: 0 }    # <-
)yaml", 8, 32, "unknown key 'alfa' in a DH row"},
        {Diagnostic::unknown_key, "in a point", R"yaml(
kingen: 1
name: arm
joints:
  - { name: q, type: revolute }
frames:
  - { name: link, parent: world, transform: "Rz(q)" }
points:
  - { name: tip, frame: link, pos: [0, 0, 1] }    # <-
)yaml", 8, 31, "unknown key 'pos' in a point (expected one of: name, frame, at)"},
        }},
        {"repeated keys in one mapping", {
        {Diagnostic::duplicate_key, "top level", R"yaml(
kingen: 1
name: arm
name: arm2    # <-
joints: []
)yaml", 3, 1, "duplicate key 'name' in the spec"},
        {Diagnostic::duplicate_key, "in a joint", R"yaml(
kingen: 1
name: arm
joints:
  - { name: q, type: revolute, name: r }    # <-
frames:
  - { name: link, parent: world, transform: "Rz(q)" }
)yaml", 4, 32, "duplicate key 'name' in a joint"},
        }},
        {"structural mistakes in parameters, joints, frames and points", {
        {Diagnostic::not_a_boolean, "'fixed' that is not true or false", R"yaml(
kingen: 1
name: arm
parameters:
  a: { value: 1, fixed: yes }    # <-
joints: []
)yaml", 4, 25, "'fixed' of parameter 'a' must be true or false"},
        {Diagnostic::missing_key, "a joint without a type", R"yaml(
kingen: 1
name: arm
joints:
  - { name: q }    # <-
)yaml", 4, 5, "joint 'q' needs 'type'"},
        {Diagnostic::unknown_joint_type, "an unknown joint type", R"yaml(
kingen: 1
name: arm
joints:
  - { name: q, type: rotary }    # <-
)yaml", 4, 22, "joint type must be 'revolute' or 'prismatic', not 'rotary'"},
        {Diagnostic::limits_not_a_pair, "limits that are not a pair", R"yaml(
kingen: 1
name: arm
joints:
  - { name: q, type: revolute, limits: [1] }    # <-
)yaml", 4, 40, "'limits' of joint 'q' must be a list [lower, upper]"},
        {Diagnostic::missing_key, "a frame without a parent", R"yaml(
kingen: 1
name: arm
joints: []
frames:
  - { name: link, transform: "Tz(1)" }    # <-
)yaml", 5, 5, "frame 'link' needs 'parent'"},
        {Diagnostic::missing_key, "a point without 'at'", R"yaml(
kingen: 1
name: arm
joints: []
frames:
  - { name: link, parent: world }
points:
  - { name: tip, frame: link }    # <-
)yaml", 7, 5, "point 'tip' needs 'at'"},
        {Diagnostic::at_not_a_triple, "'at' with two coordinates", R"yaml(
kingen: 1
name: arm
joints: []
frames:
  - { name: link, parent: world }
points:
  - { name: tip, frame: link, at: [0, 1] }    # <-
)yaml", 7, 35, "'at' of point 'tip' must be a list [x, y, z]"},
        }},
        {"duplicate names", {
        {Diagnostic::duplicate_name, "two joints", R"yaml(
kingen: 1
name: arm
joints:
  - { name: q, type: revolute }
  - { name: q, type: revolute }    # <-
frames:
  - { name: link, parent: world, transform: "Rz(q)" }
)yaml", 5, 13, "duplicate parameter or joint name 'q' (already declared at line 4)"},
        {Diagnostic::duplicate_name, "a joint named like a parameter", R"yaml(
kingen: 1
name: arm
parameters:
  q: 1.0
joints:
  - { name: q, type: revolute }    # <-
frames:
  - { name: link, parent: world, transform: "Rz(q)" }
)yaml", 6, 13, "duplicate parameter or joint name 'q' (already declared at line 4)"},
        {Diagnostic::duplicate_name, "two frames", R"yaml(
kingen: 1
name: arm
joints:
  - { name: q, type: revolute }
frames:
  - { name: link, parent: world, transform: "Rz(q)" }
  - { name: link, parent: world }    # <-
)yaml", 7, 13, "duplicate frame name 'link' (already declared at line 6)"},
        {Diagnostic::duplicate_name, "a frame named like a DH row's frame", R"yaml(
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
        {Diagnostic::duplicate_name, "two points", R"yaml(
kingen: 1
name: arm
joints: []
frames:
  - { name: link, parent: world }
points:
  - { name: tip, frame: link, at: [0, 0, 1] }
  - { name: tip, frame: link, at: [0, 0, 2] }    # <-
)yaml", 8, 13, "duplicate point name 'tip' (already declared at line 7)"},
        {Diagnostic::duplicate_name, "a point named like a frame", R"yaml(
kingen: 1
name: arm
joints: [{ name: q, type: revolute }]
frames:
  - { name: tip, parent: world, transform: "Rz(q)" }
points:
  - { name: tip, frame: tip, at: [1, 0, 0] }
)yaml", 7, 13, "duplicate frame or point name 'tip' (already declared at line 5)"},
        }},
        {"the frame tree: unknown parents and cycles", {
        {Diagnostic::unknown_parent, "an unknown parent", R"yaml(
kingen: 1
name: arm
joints:
  - { name: q, type: revolute }
frames:
  - { name: link, parent: base, transform: "Rz(q)" }    # <-
)yaml", 6, 27, "unknown parent frame 'base' of frame 'link'"},
        {Diagnostic::unknown_parent, "an unknown DH parent", R"yaml(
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
        {Diagnostic::parent_cycle, "a -> b -> a", R"yaml(
kingen: 1
name: arm
joints: []
frames:
  - { name: a, parent: b }    # <-
  - { name: b, parent: a }
)yaml", 5, 24, "frame 'a' is on a cycle of parents and never reaches 'world'"},
        {Diagnostic::parent_cycle, "a frame that is its own parent", R"yaml(
kingen: 1
name: arm
joints: []
frames:
  - { name: base, parent: world }
  - { name: a, parent: a }    # <-
)yaml", 6, 24, "frame 'a' is on a cycle of parents"},
        }},
        {"transform texts and expressions", transform_cases()},
        {"expressions outside transforms", {
        {Diagnostic::undefined_symbol, "a parameter defined by an unknown name", R"yaml(
kingen: 1
name: arm
parameters:
  a: 2 * b    # <-
joints: []
)yaml", 4, 10, "undefined symbol 'b'"},
        {Diagnostic::undefined_symbol, "a parameter defined by another parameter", R"yaml(
kingen: 1
name: arm
parameters:
  a: 1
  b: 2 * a    # <-
joints: []
)yaml", 5, 10, "undefined symbol 'a'"},
        {Diagnostic::function_as_value, "a function name used as a value", R"yaml(
kingen: 1
name: arm
parameters:
  a: sin    # <-
joints: []
)yaml", 4, 6, "'sin' is a function; write sin(x)"},
        {Diagnostic::undefined_symbol, "a limit naming a joint", R"yaml(
kingen: 1
name: arm
joints:
  - { name: q, type: revolute, limits: [0, q] }    # <-
frames:
  - { name: link, parent: world, transform: "Rz(q)" }
)yaml", 4, 44, "undefined symbol 'q'"},
        {Diagnostic::undefined_symbol, "a point coordinate naming an unknown symbol", R"yaml(
kingen: 1
name: arm
joints: []
frames:
  - { name: link, parent: world }
points:
  - { name: tip, frame: link, at: [0, 0, "2 * len"] }    # <-
)yaml", 7, 47, "undefined symbol 'len'"},
        // A block scalar's text starts on the line after its indicator.
        {Diagnostic::undefined_symbol, "in a YAML block scalar, on its own line", R"yaml(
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
)yaml", 10, 10, "undefined symbol 'len2'"},
        }},
        // Every expression is a finite real number at the parameters' defaults; otherwise `check` stops it there.
        {"values at the parameters' defaults", {
        {Diagnostic::not_real, "Tx(sqrt(k - 2)) with k: 1", R"yaml(
kingen: 1
name: arm
parameters:
  k: 1
joints:
  - { name: q, type: revolute }
frames:
  - { name: link, parent: world, transform: "Rz(q) Tx(sqrt(k - 2))" }    # <-
)yaml", 8, 55, "'sqrt(k - 2)' is I at the parameters' defaults, not a real number"},
        {Diagnostic::divides_by_zero, "Tx(1/l1) with l1: 0 fixed", R"yaml(
kingen: 1
name: arm
parameters:
  l1: { value: 0, fixed: true }
joints:
  - { name: q, type: revolute }
frames:
  - { name: link, parent: world, transform: "Rz(q) Tx(1/l1)" }    # <-
)yaml", 8, 55, "'1/l1' divides by zero at the parameters' defaults"},
        {Diagnostic::not_real, "a complex parameter", R"yaml(
kingen: 1
name: arm
parameters:
  a: sqrt(-1)    # <-
joints:
  - { name: q, type: revolute }
frames:
  - { name: link, parent: world, transform: "Rz(q) Tz(a)" }
)yaml", 4, 6, "'sqrt(-1)' is I at the parameters' defaults, not a real number"},
        {Diagnostic::divides_by_zero_literally, "a parameter 1/0", R"yaml(
kingen: 1
name: arm
parameters:
  a: 1/0    # <-
joints: []
)yaml", 4, 6, "'1/0' divides by zero"},
        {Diagnostic::too_large, "a parameter beyond double", R"yaml(
kingen: 1
name: arm
parameters:
  a: 1e400    # <-
joints: []
)yaml", 4, 6, "'1e400' is 1.0E400 at the parameters' defaults, too large for a double"},
        {Diagnostic::not_real, "a complex coefficient of a joint", R"yaml(
kingen: 1
name: arm
parameters:
  k: 1
joints:
  - { name: q, type: revolute }
frames:
  - { name: link, parent: world, transform: "Tz(1) Rz(q*sqrt(k - 2))" }    # <-
)yaml", 8, 55, "'q*sqrt(k - 2)' is I*q at the parameters' defaults, not a real number"},
        {Diagnostic::divides_by_zero, "next to a joint, after leading blanks", R"yaml(
kingen: 1
name: arm
parameters:
  k: 1
joints:
  - { name: q, type: revolute }
frames:
  - { name: link, parent: world, transform: "Rz(  q + 1/(k - 1))" }    # <-
)yaml", 8, 51, "'q + 1/(k - 1)' divides by zero at the parameters' defaults"},
        {Diagnostic::not_real, "a joint limit", R"yaml(
kingen: 1
name: arm
parameters:
  k: 1
joints:
  - { name: q, type: revolute, limits: [0, sqrt(k - 2)] }    # <-
frames:
  - { name: link, parent: world, transform: "Rz(q)" }
)yaml", 6, 44, "'sqrt(k - 2)' is I at the parameters' defaults, not a real number"},
        {Diagnostic::divides_by_zero, "a point coordinate", R"yaml(
kingen: 1
name: arm
parameters:
  k: 1
joints: []
frames:
  - { name: link, parent: world }
points:
  - { name: tip, frame: link, at: [0, 0, "1/(k - 1)"] }    # <-
)yaml", 9, 43, "'1/(k - 1)' divides by zero at the parameters' defaults"},
        {Diagnostic::divides_by_zero, "a DH value", R"yaml(
kingen: 1
name: arm
parameters:
  a1: 0
joints:
  - { name: q, type: revolute }
dh:
  convention: standard
  rows:
    - { joint: q, a: 1/a1 }    # <-
)yaml", 10, 22, "'1/a1' divides by zero at the parameters' defaults"},
        }},
        {"hostile expressions", hostile_expression_cases()},
        {"joint usage: declared, kind and affinity", {
        {Diagnostic::unused_joint, "a joint declared but unused", R"yaml(
kingen: 1
name: arm
joints:
  - { name: q, type: revolute }
  - { name: r, type: revolute }    # <-
frames:
  - { name: link, parent: world, transform: "Rz(q)" }
)yaml", 5, 13, "joint 'r' is declared but never used"},
        {Diagnostic::joint_against_type, "a revolute joint in a translation", R"yaml(
kingen: 1
name: arm
joints:
  - { name: q, type: revolute }
frames:
  - { name: link, parent: world, transform: "Rz(q) Tx(q)" }    # <-
)yaml", 6, 52, "revolute joint 'q' is used in a translation of frame 'link'"},
        {Diagnostic::joint_against_type, "a prismatic joint in a rotation", R"yaml(
kingen: 1
name: arm
joints:
  - { name: d, type: prismatic }
frames:
  - { name: link, parent: world, transform: "Tz(d) Rx(d)" }    # <-
)yaml", 6, 52, "prismatic joint 'd' is used in a rotation of frame 'link'"},
        {Diagnostic::nonaffine_joint, "sin(q)", R"yaml(
kingen: 1
name: arm
joints:
  - { name: q, type: revolute }
frames:
  - { name: link, parent: world, transform: "Tz(1) Rz(sin(q))" }    # <-
)yaml", 6, 52, "joint 'q' enters non-affinely in frame 'link' (as sin(q)); a joint may only appear as k*q + c"},
        {Diagnostic::nonaffine_joint, "q^2", R"yaml(
kingen: 1
name: arm
joints:
  - { name: q, type: revolute }
frames:
  - { name: link, parent: world, transform: "Rz(q^2)" }    # <-
)yaml", 6, 46, "joint 'q' enters non-affinely in frame 'link' (as q^2)"},
        {Diagnostic::nonaffine_joint, "q1*q2", R"yaml(
kingen: 1
name: arm
joints:
  - { name: q1, type: revolute }
  - { name: q2, type: revolute }
frames:
  - { name: link, parent: world, transform: "Rz(q2) Rz(q1*q2)" }    # <-
)yaml", 7, 53, "joint 'q1' enters non-affinely in frame 'link' (as q1*q2)"},
        {Diagnostic::nonaffine_joint, "1/q, which divides by zero only at q = 0", R"yaml(
kingen: 1
name: arm
joints:
  - { name: q, type: revolute }
frames:
  - { name: link, parent: world, transform: "Rz(q) Rz(1/q)" }    # <-
)yaml", 6, 52, "joint 'q' enters non-affinely in frame 'link' (as 1/q)"},
        {Diagnostic::joint_in_axis, "a joint in a rotation axis", R"yaml(
kingen: 1
name: arm
joints:
  - { name: q, type: revolute }
frames:
  - { name: link, parent: world, transform: "Rz(q) Rot(1, q, 0, 1)" }    # <-
)yaml", 6, 52, "joint 'q' may not appear in a rotation axis"},
        {Diagnostic::point_on_joint, "a joint in a point coordinate", R"yaml(
kingen: 1
name: arm
joints:
  - { name: q, type: revolute }
frames:
  - { name: link, parent: world, transform: "Rz(q)" }
points:
  - { name: tip, frame: link, at: [0, q, 0] }    # <-
)yaml", 8, 39, "a point's coordinates may not depend on joint 'q'; move the point with a frame instead"},
        {Diagnostic::point_in_unknown_frame, "a point in an unknown frame", R"yaml(
kingen: 1
name: arm
joints: []
frames:
  - { name: link, parent: world }
points:
  - { name: tip, frame: hand, at: [0, 0, 1] }    # <-
)yaml", 7, 25, "point 'tip' is in unknown frame 'hand'"},
        }},
        {"names that are not valid C++ identifiers", name_cases()},
        {"names C or its library reserves, as parameters", c_reserved_parameter_cases()},
        {"reserved names", {
        {Diagnostic::reserved_namespace, "the chain named std", R"yaml(
kingen: 1
name: std    # <-
joints: []
)yaml", 2, 7, "the chain name 'std' is a namespace the generated C++ header uses (std, Eigen, xsimd, detail); "
              "choose another name"},
        {Diagnostic::reserved_namespace, "the chain named detail", R"yaml(
kingen: 1
name: detail    # <-
joints: []
)yaml", 2, 7, "the chain name 'detail' is a namespace the generated C++ header uses"},
        {Diagnostic::world_frame_name, "'world' as a frame", R"yaml(
kingen: 1
name: arm
joints: []
frames:
  - { name: world, parent: world }    # <-
)yaml", 5, 13, "'world' is the implicit root frame; choose another name"},
        {Diagnostic::world_frame_name, "'world' as a DH frame", R"yaml(
kingen: 1
name: arm
joints:
  - { name: q, type: revolute }
dh:
  convention: standard
  rows:
    - { joint: q, frame: world }    # <-
)yaml", 8, 26, "'world' is the implicit root frame"},
        {Diagnostic::c_reserved_name, "the chain named main", R"yaml(
kingen: 1
name: main    # <-
joints: []
)yaml", 2, 7, "the chain name 'main' is reserved in C or C++ (a C keyword, main, or a name of the C library such as "
              "NAN or EOF)"},
        {Diagnostic::c_reserved_name, "the chain named stdout", R"yaml(
kingen: 1
name: stdout    # <-
joints: []
)yaml", 2, 7, "the chain name 'stdout' is reserved in C or C++"},
        {Diagnostic::reserved_name, "'pi' as a parameter", R"yaml(
kingen: 1
name: arm
parameters:
  pi: 3.14    # <-
joints: []
)yaml", 4, 3, "parameter 'pi' is a reserved name in expressions"},
        {Diagnostic::reserved_name, "'sin' as a joint", R"yaml(
kingen: 1
name: arm
joints:
  - { name: sin, type: revolute }    # <-
)yaml", 4, 13, "joint 'sin' is a reserved name in expressions"},
        {Diagnostic::reserved_name, "'deg' as a parameter", R"yaml(
kingen: 1
name: arm
parameters:
  deg: 1    # <-
joints: []
)yaml", 4, 3, "parameter 'deg' is a reserved name in expressions"},
        }},
        {"DH tables", {
        {Diagnostic::unknown_convention, "an unknown convention", R"yaml(
kingen: 1
name: arm
joints:
  - { name: q, type: revolute }
dh:
  convention: craig    # <-
  rows:
    - { joint: q, frame: link }
)yaml", 6, 15, "DH convention must be 'standard' or 'modified', not 'craig'"},
        {Diagnostic::missing_key, "no rows", R"yaml(
kingen: 1
name: arm
joints: []
dh:
  convention: standard    # <- the table's mapping starts here
)yaml", 5, 3, "'dh' needs 'rows'"},
        {Diagnostic::undeclared_joint, "a joint that is not declared", R"yaml(
kingen: 1
name: arm
joints:
  - { name: q, type: revolute }
dh:
  convention: standard
  rows:
    - { joint: q9, frame: link }    # <-
)yaml", 8, 16, "joint 'q9' is not declared in 'joints'"},
        {Diagnostic::driven_row_value, "'theta' in a revolute row", R"yaml(
kingen: 1
name: arm
joints:
  - { name: q, type: revolute }
dh:
  convention: standard
  rows:
    - { joint: q, frame: link, theta: 0.1 }    # <-
)yaml", 8, 39, "a revolute row's theta is its joint plus 'offset'; remove 'theta'"},
        {Diagnostic::driven_row_value, "'d' in a prismatic row", R"yaml(
kingen: 1
name: arm
joints:
  - { name: s, type: prismatic }
dh:
  convention: modified
  rows:
    - { joint: s, frame: link, d: 0.1 }    # <-
)yaml", 8, 35, "a prismatic row's d is its joint plus 'offset'; remove 'd'"},
        {Diagnostic::row_key_needs_joint, "'offset' without a joint", R"yaml(
kingen: 1
name: arm
joints: []
dh:
  convention: standard
  rows:
    - { frame: link, offset: 0.1 }    # <-
)yaml", 7, 30, "'offset' needs a 'joint' in the same row"},
        {Diagnostic::row_key_needs_joint, "'type' without a joint", R"yaml(
kingen: 1
name: arm
joints: []
dh:
  convention: standard
  rows:
    - { frame: link, type: revolute }    # <-
)yaml", 7, 28, "'type' needs a 'joint' in the same row"},
        {Diagnostic::contradicting_row_type, "a row type contradicting the joint", R"yaml(
kingen: 1
name: arm
joints:
  - { name: q, type: revolute }
dh:
  convention: standard
  rows:
    - { joint: q, type: prismatic, frame: link }    # <-
)yaml", 8, 25, "row type 'prismatic' contradicts joint 'q', declared revolute"},
        {Diagnostic::tool_with_parent, "a tool with a parent", R"yaml(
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
        {Diagnostic::undefined_symbol, "an undefined symbol in a row", R"yaml(
kingen: 1
name: arm
joints:
  - { name: q, type: revolute }
dh:
  convention: standard
  rows:
    - { joint: q, frame: link, a: "2 * l1" }    # <-
)yaml", 8, 40, "undefined symbol 'l1'"},
        }},
        {"joint limits", {
        {Diagnostic::reversed_limits, "lower > upper", R"yaml(
kingen: 1
name: arm
joints:
  - { name: q, type: revolute, limits: [1, -1] }    # <-
frames:
  - { name: link, parent: world, transform: "Rz(q)" }
)yaml", 4, 41, "the lower limit of joint 'q' exceeds its upper limit"},
        {Diagnostic::reversed_limits, "lower > upper through a parameter", R"yaml(
kingen: 1
name: arm
parameters:
  stroke: 0.5
joints:
  - { name: s, type: prismatic, limits: [stroke, 0.2] }    # <-
frames:
  - { name: link, parent: world, transform: "Tz(s)" }
)yaml", 6, 42, "the lower limit of joint 's' exceeds its upper limit"},
        {Diagnostic::nonpositive_velocity, "a velocity limit of zero", R"yaml(
kingen: 1
name: arm
joints:
  - { name: q, type: revolute, velocity: 0 }    # <-
frames:
  - { name: link, parent: world, transform: "Rz(q)" }
)yaml", 4, 42, "the velocity limit of joint 'q' must be positive"},
        }},
        {"mimic joints", {
        {Diagnostic::mimic_of_unknown_joint, "a mimic of a joint not declared", R"yaml(
kingen: 1
name: gripper
joints:
  - { name: left, type: prismatic }
mimic:
  - { name: right, joint: lft, multiplier: -1 }    # <-
frames:
  - { name: left_finger, parent: world, transform: "Ty(left)" }
  - { name: right_finger, parent: world, transform: "Ty(right)" }
)yaml", 6, 27, "mimic joint 'right' follows 'lft', which is not a joint declared in 'joints'"},
        {Diagnostic::mimic_of_unknown_joint, "a mimic of a mimic", R"yaml(
kingen: 1
name: gripper
joints:
  - { name: left, type: prismatic }
mimic:
  - { name: right, joint: left }
  - { name: third, joint: right }    # <-
frames:
  - { name: left_finger, parent: world, transform: "Ty(left)" }
  - { name: right_finger, parent: world, transform: "Ty(right + third)" }
)yaml", 7, 27, "mimic joint 'third' follows 'right', which is not a joint declared in 'joints'"},
        {Diagnostic::duplicate_name, "a mimic named like a joint", R"yaml(
kingen: 1
name: gripper
joints:
  - { name: left, type: prismatic }
mimic:
  - { name: left, joint: left }    # <-
frames:
  - { name: left_finger, parent: world, transform: "Ty(left)" }
)yaml", 6, 13, "duplicate parameter or joint name 'left' (already declared at line 4)"},
        }},
        {"names the generated header would declare twice", {
        {Diagnostic::name_collision, "a frame named like a table (C++)", R"yaml(
kingen: 1
name: arm
joints:
  - { name: q, type: revolute }
frames:
  - { name: kernels, parent: world, transform: "Rz(q) Tx(1)" }    # <-
)yaml", 6, 5, "frame 'kernels' would make pose_kernels, which is also the name of a table of the generated header; "
               "rename the frame", Through::generate},
        {Diagnostic::name_collision, "a frame named like a table (C)", R"yaml(
kingen: 1
name: arm
joints:
  - { name: q, type: revolute }
frames:
  - { name: kernels, parent: world, transform: "Rz(q) Tx(1)" }    # <-
)yaml", 6, 5, "frame 'kernels' would make arm_pose_kernels, which is also the name of a table of the generated header",
               Through::generate_c},
        {Diagnostic::name_collision, "a frame named like another frame's kernel", R"yaml(
kingen: 1
name: arm
joints:
  - { name: q, type: revolute }
frames:
  - { name: and_jacobian_tool, parent: world, transform: "Rz(q) Ty(1)" }    # <-
  - { name: tool, parent: world, transform: "Rz(q) Tx(1)" }
)yaml", 6, 5, "frame 'and_jacobian_tool' would make pose_and_jacobian_tool, which is also the name of the "
               "pose_and_jacobian kernel of frame 'tool'; rename the frame", Through::generate},
        {Diagnostic::name_collision, "a frame named like another frame's _batch function (--simd)", R"yaml(
kingen: 1
name: arm
joints:
  - { name: q, type: revolute }
frames:
  - { name: x, parent: world, transform: "Rz(q) Ty(1)" }
  - { name: x_batch, parent: world, transform: "Rz(q) Tx(1)" }    # <-
)yaml", 7, 5, "frame 'x_batch' would make pose_x_batch, which is also the name of the _batch function of the pose "
               "kernel of frame 'x'; rename the frame", Through::generate_simd},
        {Diagnostic::name_collision, "a frame named like a _batch table (--simd)", R"yaml(
kingen: 1
name: arm
joints:
  - { name: q, type: revolute }
frames:
  - { name: batch_kernels, parent: world, transform: "Rz(q) Tx(1)" }    # <-
)yaml", 6, 5, "frame 'batch_kernels' would make pose_batch_kernels, which is also the name of a table", Through::generate_simd},
        {Diagnostic::name_collision, "a point named like a C typedef: entry", R"yaml(
kingen: 1
name: arm
joints:
  - { name: q, type: revolute }
frames:
  - { name: link, parent: world, transform: "Rz(q) Tx(1)" }
points:
  - { name: entry, frame: link, at: [0, 0, 1] }    # <-
)yaml", 8, 13, "point 'entry' would make arm_position_entry, which is also the name of a type of the generated header; "
                "rename the point", Through::generate_c},
        {Diagnostic::name_collision, "a point named like a C typedef: function", R"yaml(
kingen: 1
name: arm
joints:
  - { name: q, type: revolute }
frames:
  - { name: link, parent: world, transform: "Rz(q) Tx(1)" }
points:
  - { name: function, frame: link, at: [0, 0, 1] }    # <-
)yaml", 8, 13, "point 'function' would make arm_position_function, which is also the name of a type", Through::generate_c},
        }},
        {"outputs", output_cases()},
        {"loops and independent joints", loop_cases()},
        {"warnings of kingen check", warning_cases()},
        {"robot descriptions (URDF)", urdf_cases()},
    };
    return groups;
}

}  // namespace

TEST_CASE("every case of the corpus fails with its diagnostic, message and line:column", "[spec][errors]") {
    for (const Group& g : corpus())
        DYNAMIC_SECTION(g.title) {
            for (const Case& c : g.cases)
                DYNAMIC_SECTION(c.what) { expect(c); }
        }
}

TEST_CASE("every diagnostic of kingen/diagnostics.hpp has a case in the corpus", "[spec][errors][registry]") {
    std::set<Diagnostic> covered;
    for (const Group& g : corpus())
        for (const Case& c : g.cases) covered.insert(c.id);
    REQUIRE(!all_diagnostics().empty());
    for (std::size_t i = 0; i < all_diagnostics().size(); ++i) {
        const DiagnosticInfo& d = all_diagnostics()[i];
        INFO("diagnostic '" << d.name << "': \"" << d.message << "\"");
        CHECK(static_cast<std::size_t>(d.id) == i);  // info() finds it
        CHECK(covered.count(d.id) == 1);
    }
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

TEST_CASE("descriptions and file names stay inside the banner's comments", "[spec][banner]") {
    const auto banner_of = [](const std::string& description, const std::string& path) {
        return emit::banner(model::build(spec::parse("kingen: 1\nname: arm\ndescription: \"" + description + "\"\njoints: []\n", path)));
    };
    const std::string version_line = "do not edit, regenerate instead.\n";
    CHECK(banner_of("a line\\n#error injected", file) ==
          "// Generated by kingen " + std::string(version) + " from test.yaml: " + version_line + "// a line\n// #error injected\n");
    CHECK_THAT(banner_of("carriage\\r#error after CR\\r\\nnext", file), Catch::EndsWith("// carriage\n// #error after CR\n// next\n"));
    CHECK_THAT(banner_of("ends in a backslash \\\\", file), Catch::EndsWith("// ends in a backslash \\ .\n"));
    CHECK_THAT(banner_of("a trigraph ?" "?/", file), Catch::EndsWith("// a trigraph ?" "?/ .\n"));
    CHECK_THAT(banner_of("a bell \\a and a NUL \\0", file), Catch::EndsWith("// a bell ? and a NUL ?\n"));
    CHECK_THAT(banner_of("x", "dir/name\n#error x.yaml"), Catch::StartsWith("// Generated by kingen " + std::string(version) +
                                                                            " from name\n// #error x.yaml: "));
}
