// The kingen command line end to end: the real binary's output, JSON shape, numbers, diagnostics and written files.
#include "cli_runner.hpp"

#include <catch2/catch.hpp>

#include <array>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace {

using kingen::test::read_file;
using kingen::test::Run;
using kingen::test::run_kingen;
using kingen::test::TempDir;
using kingen::test::write_file;

const std::string specs = KINGEN_SPECS_DIR;
const std::string tower_crane = specs + "/tower_crane.yaml";
const std::string two_link_arm = specs + "/two_link_arm.yaml";
const std::string chained_pose = specs + "/chained_pose.yaml";

constexpr double pi = 3.141592653589793238462643383279502884;
constexpr double tolerance = 1e-12;

// Within 1e-12 absolutely; Approx's default relative epsilon (about 1e-5) is switched off.
Approx near(double expected) { return Approx(expected).epsilon(0).margin(tolerance); }

// ---- A strict reader for the little JSON that `kingen eval --json` prints ----

struct Json {
    enum class Type { null, boolean, number, string, array, object };
    Type type = Type::null;
    bool boolean = false;
    double number = 0;
    std::string string;
    std::vector<Json> array;
    std::vector<std::pair<std::string, Json>> object;  // in document order

    const Json& at(const std::string& key) const {
        for (const auto& [k, v] : object)
            if (k == key) return v;
        throw std::runtime_error("no key '" + key + "'");
    }
    std::vector<std::string> keys() const {
        std::vector<std::string> out;
        for (const auto& entry : object) out.push_back(entry.first);
        return out;
    }
};

class JsonReader {
public:
    explicit JsonReader(const std::string& text) : t_(text) {}

    Json document() {
        Json v = value();
        skip();
        if (i_ != t_.size()) fail("text after the value");
        return v;
    }

private:
    [[noreturn]] void fail(const std::string& what) const {
        throw std::runtime_error("invalid JSON at offset " + std::to_string(i_) + ": " + what);
    }
    void skip() {
        while (i_ < t_.size() && std::isspace(static_cast<unsigned char>(t_[i_]))) ++i_;
    }
    bool eat(char c) {
        skip();
        if (i_ < t_.size() && t_[i_] == c) return ++i_, true;
        return false;
    }
    void expect(char c) {
        if (!eat(c)) fail(std::string("expected '") + c + "'");
    }
    bool digits() {
        const std::size_t start = i_;
        while (i_ < t_.size() && std::isdigit(static_cast<unsigned char>(t_[i_]))) ++i_;
        return i_ > start;
    }

    std::string string() {
        expect('"');
        std::string out;
        while (true) {
            if (i_ == t_.size()) fail("unterminated string");
            const char c = t_[i_++];
            if (c == '"') return out;
            if (static_cast<unsigned char>(c) < 0x20) fail("control character in a string");
            if (c != '\\') { out += c; continue; }
            if (i_ == t_.size()) fail("unterminated escape");
            const char e = t_[i_++];
            if (e == 'n') out += '\n';
            else if (e == 't') out += '\t';
            else if (e == '"' || e == '\\' || e == '/') out += e;
            else fail("unsupported escape");
        }
    }

    // JSON's grammar exactly: -?(0|[1-9][0-9]*)(.[0-9]+)?([eE][+-]?[0-9]+)?  (no nan, inf or leading '+')
    double number() {
        const std::size_t start = i_;
        if (t_[i_] == '-') ++i_;
        if (i_ < t_.size() && t_[i_] == '0') ++i_;
        else if (!digits()) fail("expected a value");
        if (i_ < t_.size() && t_[i_] == '.' && (++i_, !digits())) fail("expected digits after '.'");
        if (i_ < t_.size() && (t_[i_] == 'e' || t_[i_] == 'E')) {
            ++i_;
            if (i_ < t_.size() && (t_[i_] == '+' || t_[i_] == '-')) ++i_;
            if (!digits()) fail("expected an exponent");
        }
        return std::stod(t_.substr(start, i_ - start));
    }

    Json value() {
        skip();
        if (i_ == t_.size()) fail("unexpected end");
        Json v;
        const char c = t_[i_];
        if (c == '{') {
            ++i_;
            v.type = Json::Type::object;
            if (!eat('}')) {
                do {
                    skip();
                    std::string key = string();
                    expect(':');
                    v.object.emplace_back(std::move(key), value());
                } while (eat(','));
                expect('}');
            }
        } else if (c == '[') {
            ++i_;
            v.type = Json::Type::array;
            if (!eat(']')) {
                do v.array.push_back(value());
                while (eat(','));
                expect(']');
            }
        } else if (c == '"') {
            v.type = Json::Type::string;
            v.string = string();
        } else if (t_.compare(i_, 4, "true") == 0 || t_.compare(i_, 5, "false") == 0) {
            v.type = Json::Type::boolean;
            v.boolean = t_[i_] == 't';
            i_ += v.boolean ? 4 : 5;
        } else if (t_.compare(i_, 4, "null") == 0) {
            i_ += 4;
        } else {
            v.type = Json::Type::number;
            v.number = number();
        }
        return v;
    }

    const std::string& t_;
    std::size_t i_ = 0;
};

std::vector<double> numbers(const Json& array, std::size_t size) {
    REQUIRE(array.type == Json::Type::array);
    REQUIRE(array.array.size() == size);
    std::vector<double> out;
    for (const Json& x : array.array) {
        REQUIRE(x.type == Json::Type::number);
        out.push_back(x.number);
    }
    return out;
}

// ---- The tower crane in closed form (lecture, Aufgabe 2.6), independent of kingen ----

using Mat3 = std::array<std::array<double, 3>, 3>;
using Vec3 = std::array<double, 3>;

Mat3 operator*(const Mat3& a, const Mat3& b) {
    Mat3 c{};
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
            for (int k = 0; k < 3; ++k) c[i][j] += a[i][k] * b[k][j];
    return c;
}
Mat3 rot_x(double a) { return {{{1, 0, 0}, {0, std::cos(a), -std::sin(a)}, {0, std::sin(a), std::cos(a)}}}; }
Mat3 rot_z(double a) { return {{{std::cos(a), -std::sin(a), 0}, {std::sin(a), std::cos(a), 0}, {0, 0, 1}}}; }

struct Crane {
    double phi1, l1, phi2, phi3, l2;
    double h = 12.0;

    std::string q() const {
        char text[160];
        std::snprintf(text, sizeof text, "%.17g,%.17g,%.17g,%.17g,%.17g", phi1, l1, phi2, phi3, l2);
        return text;
    }
    // p_load = [-s1(l1 + c3 l2 s2) - c1 l2 s3,  c1(l1 + c3 l2 s2) - l2 s1 s3,  h - c2 c3 l2]
    Vec3 load_position() const {
        const double s1 = std::sin(phi1), c1 = std::cos(phi1), s2 = std::sin(phi2), c2 = std::cos(phi2);
        const double s3 = std::sin(phi3), c3 = std::cos(phi3);
        return {-s1 * (l1 + c3 * l2 * s2) - c1 * l2 * s3, c1 * (l1 + c3 * l2 * s2) - l2 * s1 * s3, h - c2 * c3 * l2};
    }
    Mat3 load_rotation() const { return rot_z(phi1) * rot_x(phi2 - pi / 2) * rot_z(phi3); }
    // The hook hangs 0.5 further down the rope (at: [0, 0.5, 0] in 'load', whose y axis is the rope).
    Vec3 hook_position() const {
        Crane longer = *this;
        longer.l2 += 0.5;
        return longer.load_position();
    }
};

const Crane crane_poses[] = {
    {0, 0, 0, 0, 0},
    {0.1, 2, 0.3, 0.4, 5},
    {-2.5, 7.25, 1.2, -0.7, 3},
    {4.0, 29.5, -3.0, 2.2, 0.125},
};

// ---- Small helpers over the runs ----

// A run that must succeed and print nothing on stderr.
Run ok(const std::vector<std::string>& arguments) {
    const Run run = run_kingen(arguments);
    INFO("stderr: " << run.err);
    REQUIRE(run.exit_code == 0);
    CHECK(run.err.empty());
    return run;
}

Json json(const Run& run) {
    INFO("stdout: " << run.out);
    try {
        return JsonReader(run.out).document();
    } catch (const std::exception& e) {
        FAIL(e.what());
    }
    return {};
}

std::set<std::string> listing(const std::filesystem::path& dir) {
    std::set<std::string> names;
    for (const auto& entry : std::filesystem::directory_iterator(dir)) names.insert(entry.path().filename().string());
    return names;
}

// The rows "[ a  b  c ]" of a matrix printed as text, as numbers.
std::vector<std::vector<double>> text_matrix(const std::string& out) {
    std::vector<std::vector<double>> rows;
    std::istringstream lines(out);
    for (std::string line; std::getline(lines, line);) {
        const std::size_t open = line.find('['), close = line.rfind(']');
        if (open == std::string::npos || close == std::string::npos) continue;
        std::istringstream cells(line.substr(open + 1, close - open - 1));
        std::vector<double> row;
        for (std::string cell; cells >> cell;) row.push_back(std::stod(cell));
        rows.push_back(row);
    }
    return rows;
}

bool has_line(const std::string& text, const std::string& wanted) {
    std::istringstream lines(text);
    for (std::string line; std::getline(lines, line);) {
        const std::size_t first = line.find_first_not_of(' ');
        if (first != std::string::npos && line.substr(first) == wanted) return true;
    }
    return false;
}

// A spec with an error at a known place: 'h' is not declared (line 6, column 50, inside the quotes).
const std::string broken_crane = R"yaml(kingen: 1
name: tower_crane
joints:
  - { name: phi1, type: revolute }
frames:
  - { name: tower, parent: world, transform: "Tz(h) Rz(phi1)" }
)yaml";

// One revolute joint q and one frame 'link' moved by `transform` (line 8, from column 46); `parameter` is 1.
std::string one_link(const std::string& parameter, const std::string& transform) {
    return "kingen: 1\nname: arm\nparameters:\n  " + parameter + ": 1\njoints:\n  - { name: q, type: revolute }\n"
           "frames:\n  - { name: link, parent: world, transform: \"" + transform + "\" }\n";
}

}  // namespace

TEST_CASE("check summarises the tower crane", "[cli]") {
    const Run run = ok({"check", tower_crane});
    CHECK_THAT(run.out, Catch::StartsWith(tower_crane + ": ok\n"));
    CHECK_THAT(run.out, Catch::Contains("chain 'tower_crane'"));
    CHECK_THAT(run.out, Catch::Contains("dof: 5 — phi1 (revolute), l1 (prismatic), phi2 (revolute), phi3 (revolute), "
                                        "l2 (prismatic)\n"));
    CHECK_THAT(run.out, Catch::Contains("frames: 4 besides world (1 leaf)\n"));
    CHECK_THAT(run.out, Catch::Contains("points: 1\n"));
    CHECK_THAT(run.out, Catch::Contains("parameters: 1\n"));
}

TEST_CASE("eval --frame --json: the tower crane's load pose equals the closed form", "[cli][eval]") {
    for (const Crane& c : crane_poses)
        DYNAMIC_SECTION("q = " << c.q()) {
            const Json doc = json(ok({"eval", tower_crane, "--frame", "load", "--q", c.q(), "--json"}));
            REQUIRE(doc.type == Json::Type::object);
            CHECK(doc.keys() == std::vector<std::string>{"frame", "pose"});
            REQUIRE(doc.at("frame").type == Json::Type::string);
            CHECK(doc.at("frame").string == "load");
            const Json& pose = doc.at("pose");
            REQUIRE(pose.type == Json::Type::array);
            REQUIRE(pose.array.size() == 4);
            std::vector<std::vector<double>> H;
            for (const Json& row : pose.array) H.push_back(numbers(row, 4));

            const Vec3 p = c.load_position();
            const Mat3 R = c.load_rotation();
            for (int i = 0; i < 3; ++i) {
                CHECK(H[i][3] == near(p[i]));
                for (int j = 0; j < 3; ++j) CHECK(H[i][j] == near(R[i][j]));
            }
            CHECK(H[3] == std::vector<double>{0, 0, 0, 1});
        }
}

TEST_CASE("eval --point --json: the hook's position, and --param h=20 raises it by 8", "[cli][eval]") {
    for (const Crane& c : crane_poses)
        DYNAMIC_SECTION("q = " << c.q()) {
            const Json doc = json(ok({"eval", tower_crane, "--point", "hook", "--q", c.q(), "--json"}));
            REQUIRE(doc.type == Json::Type::object);
            CHECK(doc.keys() == std::vector<std::string>{"point", "position"});
            REQUIRE(doc.at("point").type == Json::Type::string);
            CHECK(doc.at("point").string == "hook");
            const std::vector<double> x = numbers(doc.at("position"), 3);
            const Vec3 expected = c.hook_position();
            for (int i = 0; i < 3; ++i) CHECK(x[i] == near(expected[i]));

            const Json raised =
                json(ok({"eval", tower_crane, "--point", "hook", "--q", c.q(), "--param", "h=20", "--json"}));
            Crane higher = c;
            higher.h = 20;
            const std::vector<double> y = numbers(raised.at("position"), 3);
            const Vec3 expected_higher = higher.hook_position();
            for (int i = 0; i < 3; ++i) CHECK(y[i] == near(expected_higher[i]));
            CHECK(y[0] == x[0]);
            CHECK(y[1] == x[1]);
            CHECK(y[2] - x[2] == near(8));
        }
}

TEST_CASE("eval without --q for a chain without joints", "[cli][eval]") {
    // H_0^2 = T(3, 3, 0) Rz(90°) T(-5, -5, 0) Rz(-180°) = Rz(-90°) with origin (8, -2, 0).
    const Json doc = json(ok({"eval", chained_pose, "--frame", "H2", "--json"}));
    CHECK(doc.at("frame").string == "H2");
    REQUIRE(doc.at("pose").array.size() == 4);
    const double expected[4][4] = {{0, 1, 0, 8}, {-1, 0, 0, -2}, {0, 0, 1, 0}, {0, 0, 0, 1}};
    for (int i = 0; i < 4; ++i) {
        const std::vector<double> row = numbers(doc.at("pose").array[i], 4);
        for (int j = 0; j < 4; ++j) CHECK(row[j] == near(expected[i][j]));
    }

    const Run text = ok({"eval", chained_pose, "--frame", "H1"});
    CHECK_THAT(text.out, Catch::StartsWith("H_world^H1 =\n"));
}

TEST_CASE("command-line mistakes fail with exit code 1 and a clear message", "[cli][errors]") {
    const std::string q = "0,0,0,0,0";
    struct Case {
        const char* what;
        std::vector<std::string> arguments;
        std::string message;
    };
    const std::vector<Case> cases = {
        {"unknown frame", {"eval", tower_crane, "--frame", "hand", "--q", q}, "error: unknown frame 'hand' in chain 'tower_crane'"},
        {"unknown point", {"eval", tower_crane, "--point", "tip", "--q", q}, "error: unknown point 'tip' in chain 'tower_crane'"},
        {"too few joint values", {"eval", tower_crane, "--frame", "load", "--q", "1,2"},
         "error: chain 'tower_crane' has 5 joints, --q gave 2 values"},
        {"too many joint values", {"eval", tower_crane, "--frame", "load", "--q", "0,0,0,0,0,0"},
         "error: chain 'tower_crane' has 5 joints, --q gave 6 values"},
        {"--q missing", {"eval", tower_crane, "--frame", "load"}, "error: chain 'tower_crane' has 5 joints, --q gave 0 values"},
        {"non-numeric joint value", {"eval", tower_crane, "--frame", "load", "--q", "0,x,0,0,0"},
         "error: joint value 'x' is not a finite number"},
        {"an empty joint value", {"eval", tower_crane, "--frame", "load", "--q", "0,0,,0,0"},
         "error: joint value '' is not a finite number"},
        {"unknown parameter", {"eval", tower_crane, "--frame", "load", "--q", q, "--param", "height=3"},
         "error: unknown parameter 'height'"},
        {"non-numeric parameter", {"eval", tower_crane, "--frame", "load", "--q", q, "--param", "h=tall"},
         "error: parameter value 'tall' is not a finite number"},
        {"parameter without '='", {"eval", tower_crane, "--frame", "load", "--q", q, "--param", "h"},
         "error: --param takes name=value, not 'h'"},
        {"both --frame and --point", {"eval", tower_crane, "--frame", "load", "--point", "hook", "--q", q},
         "error: give exactly one of --frame and --point"},
        {"print: unknown frame", {"print", two_link_arm, "--frame", "hand"}, "error: unknown frame 'hand' in chain 'two_link_arm'"},
        {"print: unknown --from", {"print", chained_pose, "--from", "H9", "--frame", "H2"},
         "error: unknown frame 'H9' in chain 'chained_pose'"},
        {"a spec file that does not exist", {"check", specs + "/no_such_spec.yaml"},
         specs + "/no_such_spec.yaml: error: cannot open the spec file"},
    };
    for (const Case& c : cases)
        DYNAMIC_SECTION(c.what) {
            const Run run = run_kingen(c.arguments);
            INFO("stderr: " << run.err);
            CHECK(run.exit_code == 1);
            CHECK(run.out.empty());
            CHECK_THAT(run.err, Catch::StartsWith("kingen: ") && Catch::EndsWith("\n"));
            CHECK_THAT(run.err, Catch::Contains(c.message));
        }
}

TEST_CASE("a spec with an error is reported as file:line:column by every subcommand", "[cli][errors]") {
    const TempDir dir;
    const std::string spec = dir / "broken.yaml";
    write_file(spec, broken_crane);
    const std::string expected = "kingen: " + spec + ":6:50: error: undefined symbol 'h'\n";
    const std::string out = dir / "out";
    const std::vector<std::vector<std::string>> commands = {
        {"check", spec}, {"print", spec}, {"generate", spec, "-o", out}, {"eval", spec, "--frame", "tower", "--q", "0"}};
    for (const std::vector<std::string>& command : commands)
        DYNAMIC_SECTION(command[0]) {
            const Run run = run_kingen(command);
            CHECK(run.exit_code == 1);
            CHECK(run.out.empty());
            CHECK(run.err == expected);
        }
    CHECK(!std::filesystem::exists(out));
}

TEST_CASE("a value that only fails when evaluated is reported at its place, before eval", "[cli][errors]") {
    const TempDir dir;
    const std::string spec = dir / "complex.yaml";
    write_file(spec, one_link("k", "Rz(q) Tx(sqrt(k - 2))"));
    const std::string expected = "kingen: " + spec + ":8:55: error: 'sqrt(k - 2)' is I at the parameters' defaults, not a real number\n";
    for (const std::vector<std::string>& command : {std::vector<std::string>{"check", spec},
                                                    std::vector<std::string>{"eval", spec, "--frame", "link", "--q", "0"}})
        DYNAMIC_SECTION(command[0]) {
            const Run run = run_kingen(command);
            CHECK(run.exit_code == 1);
            CHECK(run.out.empty());
            CHECK(run.err == expected);
        }
}

TEST_CASE("eval --param with a value that makes an expression complex fails", "[cli][errors]") {
    const TempDir dir;
    const std::string spec = dir / "root.yaml";
    write_file(spec, one_link("h", "Rz(q) Tz(sqrt(h))"));
    ok({"eval", spec, "--frame", "link", "--q", "0", "--param", "h=4"});
    const Run run = run_kingen({"eval", spec, "--frame", "link", "--q", "0", "--param", "h=-1"});
    CHECK(run.exit_code == 1);
    CHECK(run.out.empty());
    CHECK(run.err == "kingen: error: with the given parameter values, the spec expression sqrt(h) is not a finite real number\n");
}

TEST_CASE("check: the loop specs summarise without warnings", "[cli][loops]") {
    for (const char* name : {"four_bar", "five_bar", "delta", "parallelogram"})
        DYNAMIC_SECTION(name) {
            const Run run = ok({"check", specs + "/" + name + ".yaml"});
            CHECK_THAT(run.out, Catch::Contains("; mobility "));
            CHECK_THAT(run.out, !Catch::Contains("warning"));
        }
}

TEST_CASE("check: warnings go to stderr with their place, the summary to stdout, and the exit code stays 0",
          "[cli][loops][errors]") {
    const TempDir dir;
    const std::string spec = dir / "parallelogram.yaml";
    const std::string original = read_file(specs + "/parallelogram.yaml");
    const std::string all = "independent: [phi1, phi3]";
    REQUIRE(original.find(all) != std::string::npos);
    write_file(spec, original.substr(0, original.find(all)) + "independent: [phi1]" + original.substr(original.find(all) + all.size()));
    const Run run = run_kingen({"check", spec});
    CHECK(run.exit_code == 0);
    CHECK_THAT(run.out, Catch::StartsWith(spec + ": ok\n"));
    CHECK_THAT(run.out, Catch::Contains("loops: 1 with 2 constraints; mobility 2 (dof 4 - rank 2 of Phi_q)\n"));
    CHECK_THAT(run.out, !Catch::Contains("warning"));
    CHECK(run.err == "kingen: " + spec +
                         ":19:15: warning: 1 independent joints leave 3 dependent ones for 2 constraints; no square partition\n");
}

TEST_CASE("usage errors from the option parser exit non-zero", "[cli][errors]") {
    const Run bad_format = run_kingen({"print", two_link_arm, "--format", "html"});
    CHECK(bad_format.exit_code != 0);
    CHECK(bad_format.out.empty());
    CHECK_THAT(bad_format.err, Catch::Contains("html"));

    const Run no_subcommand = run_kingen({});
    CHECK(no_subcommand.exit_code != 0);
    CHECK_THAT(no_subcommand.err, Catch::Contains("subcommand"));

    const TempDir dir;
    const Run bad_name = run_kingen({"generate", two_link_arm, "-o", dir.path().string(), "--name", "two-link"});
    CHECK(bad_name.exit_code != 0);
    CHECK_THAT(bad_name.err, Catch::Contains("'two-link' is not a valid C++ identifier"));
    CHECK(listing(dir.path()).empty());
}

TEST_CASE("print: compact trigonometry for the two-link arm", "[cli][print]") {
    const Run run = ok({"print", two_link_arm});
    CHECK_THAT(run.out, Catch::Contains("H_world^tip"));
    CHECK_THAT(run.out, Catch::Contains("cos(phi1 + phi2)"));
    CHECK_THAT(run.out, Catch::Contains("sin(phi1 + phi2)"));
    CHECK_THAT(run.out, Catch::Contains("l1*cos(phi1) + l2*cos(phi1 + phi2)"));
    CHECK_THAT(run.out, Catch::Contains("l1*sin(phi1) + lc2*sin(phi1 + phi2)"));
    for (const char* expanded : {"cos(phi1)*cos(phi2)", "sin(phi1)*sin(phi2)", "cos(phi2)*cos(phi1)",
                                 "cos(phi1)*sin(phi2)", "sin(phi1)*cos(phi2)"})
        CHECK_THAT(run.out, !Catch::Contains(expanded));
}

TEST_CASE("print --abbrev: c_phi12 and its legend", "[cli][print]") {
    const Run run = ok({"print", two_link_arm, "--abbrev"});
    CHECK_THAT(run.out, Catch::Contains("c_phi12"));
    CHECK_THAT(run.out, Catch::Contains("s_phi12"));
    CHECK(has_line(run.out, "where"));
    CHECK(has_line(run.out, "c_phi12 = cos(phi1 + phi2)"));
    CHECK(has_line(run.out, "s_phi12 = sin(phi1 + phi2)"));
    CHECK(has_line(run.out, "c_phi1 = cos(phi1)"));
    // Above the legend, only abbreviations.
    const std::string matrices = run.out.substr(0, run.out.find("\nwhere\n"));
    CHECK_THAT(matrices, !Catch::Contains("cos("));
    CHECK_THAT(matrices, !Catch::Contains("sin("));
}

TEST_CASE("print --format latex", "[cli][print]") {
    const Run run = ok({"print", two_link_arm, "--format", "latex"});
    CHECK_THAT(run.out, Catch::Contains("\\begin{bmatrix}"));
    CHECK_THAT(run.out, Catch::Contains("\\end{bmatrix}"));
    CHECK_THAT(run.out, Catch::Contains("\\varphi_{1}"));
    CHECK_THAT(run.out, Catch::Contains("\\cos(\\varphi_{1} + \\varphi_{2})"));
    CHECK_THAT(run.out, !Catch::Contains("phi1"));
}

TEST_CASE("print --from H1 --frame H2: H_1^2 of the chained pose", "[cli][print]") {
    // H_1^2 = T(-5, -5, 0) Rz(-180°), exactly.
    const Run run = ok({"print", chained_pose, "--from", "H1", "--frame", "H2"});
    CHECK_THAT(run.out, Catch::StartsWith("H_H1^H2 =\n"));
    const std::vector<std::vector<double>> expected = {{-1, 0, 0, -5}, {0, -1, 0, -5}, {0, 0, 1, 0}, {0, 0, 0, 1}};
    CHECK(text_matrix(run.out) == expected);
}

TEST_CASE("generate writes <name>.hpp and nothing else", "[cli][generate]") {
    const TempDir dir;
    const Run run = ok({"generate", tower_crane, "-o", dir.path().string()});
    CHECK_THAT(run.out, Catch::Contains("wrote " + (dir / "tower_crane.hpp")));
    CHECK(listing(dir.path()) == std::set<std::string>{"tower_crane.hpp"});
    const std::string header = read_file(dir / "tower_crane.hpp");
    CHECK_THAT(header, Catch::Contains("#pragma once"));
    CHECK_THAT(header, Catch::Contains("namespace tower_crane"));
}

TEST_CASE("generate --name renames header and namespace; --simd adds SinCos and _batch functions", "[cli][generate]") {
    const TempDir dir;
    const Run run = ok({"generate", two_link_arm, "-o", dir.path().string(), "--name", "arm_simd", "--simd"});
    CHECK_THAT(run.out, Catch::Contains("wrote " + (dir / "arm_simd.hpp")));
    CHECK(listing(dir.path()) == std::set<std::string>{"arm_simd.hpp"});
    const std::string header = read_file(dir / "arm_simd.hpp");
    CHECK_THAT(header, Catch::Contains("namespace arm_simd {") && Catch::Contains("#include <sleef.h>"));
    CHECK_THAT(header, Catch::Contains("const detail::SinCos<S, 2> trig({q[0], q[0] + q[1]});"));
    CHECK_THAT(header, Catch::Contains("inline void pose_tip_batch(const Eigen::Matrix<double, dof, 1>* q,"));

    const TempDir plain;
    ok({"generate", two_link_arm, "-o", plain.path().string()});
    const std::string scalar = read_file(plain / "two_link_arm.hpp");
    CHECK_THAT(scalar, !Catch::Contains("SinCos") && !Catch::Contains("_batch") && !Catch::Contains("sleef"));
}

TEST_CASE("generate creates a missing output directory", "[cli][generate]") {
    const TempDir dir;
    ok({"generate", two_link_arm, "-o", dir / "a/b"});
    CHECK(listing(dir / "a/b") == std::set<std::string>{"two_link_arm.hpp"});
}

TEST_CASE("generate is deterministic: twice gives byte-identical files", "[cli][generate]") {
    for (const char* name : {"tower_crane", "two_link_arm", "chained_pose", "ur5", "panda"})
        DYNAMIC_SECTION(name) {
            const TempDir first, second;
            const std::string spec = specs + "/" + name + ".yaml", file = std::string(name) + ".hpp";
            ok({"generate", spec, "-o", first.path().string()});
            const std::string once = read_file(first / file);
            REQUIRE(!once.empty());
            ok({"generate", spec, "-o", first.path().string()});  // over the existing file
            ok({"generate", spec, "-o", second.path().string()});
            CHECK(read_file(first / file) == once);
            CHECK(read_file(second / file) == once);
            CHECK(listing(first.path()) == std::set<std::string>{file});
        }
}

TEST_CASE("generate with a bad spec leaves the output directory untouched", "[cli][generate][errors][write]") {
    const TempDir dir, sources;
    ok({"generate", tower_crane, "-o", dir.path().string()});
    write_file(dir / "notes.txt", "keep me\n");
    const std::string before = read_file(dir / "tower_crane.hpp");

    const std::string spec = sources / "tower_crane.yaml";  // same chain name, so the same target file
    SECTION("an error in the spec, found while reading it") {
        write_file(spec, broken_crane);
        const Run run = run_kingen({"generate", spec, "-o", dir.path().string()});
        CHECK(run.exit_code == 1);
        CHECK(run.out.empty());
        CHECK(run.err == "kingen: " + spec + ":6:50: error: undefined symbol 'h'\n");
    }
    SECTION("an error found once the kernels are built, just before writing") {
        write_file(spec, "kingen: 1\nname: tower_crane\njoints:\n  - { name: q, type: revolute }\nframes:\n"
                         "  - { name: kernels, parent: world, transform: \"Rz(q) Tx(1)\" }\n");
        const Run run = run_kingen({"generate", spec, "-o", dir.path().string()});
        CHECK(run.exit_code == 1);
        CHECK(run.out.empty());
        CHECK_THAT(run.err, Catch::StartsWith("kingen: " + spec + ":6:5: error: frame 'kernels' would make pose_kernels"));
    }
    CHECK(listing(dir.path()) == std::set<std::string>{"notes.txt", "tower_crane.hpp"});
    CHECK(read_file(dir / "tower_crane.hpp") == before);
    CHECK(read_file(dir / "notes.txt") == "keep me\n");
}

TEST_CASE("generate that cannot write its file leaves no temporary behind", "[cli][generate][errors]") {
    SECTION("the target path is a directory") {
        const TempDir dir;
        std::filesystem::create_directory(dir / "tower_crane.hpp");
        const Run run = run_kingen({"generate", tower_crane, "-o", dir.path().string()});
        INFO("stderr: " << run.err);
        CHECK(run.exit_code == 1);
        CHECK_THAT(run.err, Catch::StartsWith("kingen: ") && Catch::Contains("tower_crane.hpp: error: cannot write the output file"));
        CHECK(listing(dir.path()) == std::set<std::string>{"tower_crane.hpp"});
        CHECK(std::filesystem::is_empty(dir / "tower_crane.hpp"));
    }
    SECTION("the output directory is below a regular file") {
        const TempDir dir;
        write_file(dir / "plain", "x");
        const Run run = run_kingen({"generate", tower_crane, "-o", dir / "plain/out"});
        CHECK(run.exit_code == 1);
        CHECK_THAT(run.err, Catch::Contains("plain/out: error: cannot write output: Not a directory"));
        CHECK(listing(dir.path()) == std::set<std::string>{"plain"});
    }
}

// ---- generate --list-outputs: the files generate would write, for build systems ----

TEST_CASE("generate --list-outputs prints the paths generate writes and writes nothing", "[cli][generate][list-outputs]") {
    const TempDir dir;
    const std::string out = dir / "out";
    const std::vector<std::vector<std::string>> options = {{}, {"--name", "arm_simd", "--simd"}};
    for (const std::vector<std::string>& extra : options)
        DYNAMIC_SECTION((extra.empty() ? "the spec's name" : "--name arm_simd --simd")) {
            std::vector<std::string> arguments = {"generate", two_link_arm, "-o", out};
            arguments.insert(arguments.end(), extra.begin(), extra.end());
            std::vector<std::string> listing_arguments = arguments;
            listing_arguments.push_back("--list-outputs");
            const std::string file = std::string(extra.empty() ? "two_link_arm" : "arm_simd") + ".hpp";
            const std::string expected = out + "/" + file;

            const Run listed = ok(listing_arguments);
            CHECK(listed.out == expected + "\n");
            CHECK(!std::filesystem::exists(out));

            const Run generated = ok(arguments);
            CHECK_THAT(generated.out, Catch::StartsWith("wrote " + expected + " ("));
            CHECK(listing(out) == std::set<std::string>{file});
        }
}

TEST_CASE("generate --list-outputs without -o prints paths relative to the output directory", "[cli][generate][list-outputs]") {
    CHECK(ok({"generate", tower_crane, "--list-outputs"}).out == "tower_crane.hpp\n");
    CHECK(ok({"generate", tower_crane, "--list-outputs", "--name", "crane"}).out == "crane.hpp\n");
}

TEST_CASE("generate without -o and without --list-outputs is a usage error", "[cli][generate][list-outputs][errors]") {
    const Run run = run_kingen({"generate", tower_crane});
    CHECK(run.exit_code == 1);
    CHECK(run.out.empty());
    CHECK(run.err == "kingen: error: --output is required\nrun 'kingen --help' for usage\n");
}

TEST_CASE("generate --list-outputs fails on a bad spec as generate does", "[cli][generate][list-outputs][errors]") {
    const TempDir dir;
    const std::string spec = dir / "broken.yaml";
    write_file(spec, broken_crane);
    const Run run = run_kingen({"generate", spec, "-o", dir / "out", "--list-outputs"});
    CHECK(run.exit_code == 1);
    CHECK(run.out.empty());
    CHECK(run.err == "kingen: " + spec + ":6:50: error: undefined symbol 'h'\n");
    CHECK(!std::filesystem::exists(dir / "out"));
}

// ---- generate --check: whether the files on disk are what generate writes, for CI ----

TEST_CASE("generate --check passes when the header on disk is what generate writes, and writes nothing", "[cli][generate][check]") {
    const TempDir dir;
    for (const std::vector<std::string>& options : {std::vector<std::string>{}, {"--simd"}, {"--lang", "c"}}) {
        std::vector<std::string> arguments = {"generate", two_link_arm, "-o", dir.path().string()};
        arguments.insert(arguments.end(), options.begin(), options.end());
        ok(arguments);
    }
    const std::set<std::string> files = listing(dir.path());
    REQUIRE(files == std::set<std::string>{"two_link_arm.h", "two_link_arm.hpp"});  // the C++ one --simd's
    const auto written = std::filesystem::last_write_time(dir / "two_link_arm.hpp");

    CHECK(ok({"generate", two_link_arm, "-o", dir.path().string(), "--simd", "--check"}).out ==
          (dir / "two_link_arm.hpp") + " is up to date\n");
    CHECK(ok({"generate", two_link_arm, "-o", dir.path().string(), "--lang", "c", "--check"}).out ==
          (dir / "two_link_arm.h") + " is up to date\n");
    CHECK(listing(dir.path()) == files);
    CHECK(std::filesystem::last_write_time(dir / "two_link_arm.hpp") == written);
}

TEST_CASE("generate --check fails naming a missing or out-of-date header, and writes nothing", "[cli][generate][check][errors]") {
    const TempDir dir;
    const std::string out = dir / "out", header = dir / "out/two_link_arm.hpp";
    const std::vector<std::string> check = {"generate", two_link_arm, "-o", out, "--check"};
    SECTION("no output directory") {
        const Run run = run_kingen(check);
        CHECK(run.exit_code == 1);
        CHECK(run.out.empty());
        CHECK(run.err == "kingen: " + header + ": error: missing; run generate without --check to write it\n");
        CHECK(!std::filesystem::exists(out));
    }
    SECTION("a header that differs") {
        ok({"generate", two_link_arm, "-o", out, "--simd"});  // another header under the same name
        const std::string simd = read_file(header);
        const Run run = run_kingen(check);
        CHECK(run.exit_code == 1);
        CHECK(run.out.empty());
        CHECK(run.err == "kingen: " + header + ": error: out of date: it differs from what generate would write; "
                         "run generate without --check to write it\n");
        CHECK(read_file(header) == simd);
        CHECK(listing(out) == std::set<std::string>{"two_link_arm.hpp"});
    }
    SECTION("a header one byte longer") {
        ok({"generate", two_link_arm, "-o", out});
        write_file(header, read_file(header) + "\n");
        CHECK(run_kingen(check).exit_code == 1);
        ok({"generate", two_link_arm, "-o", out});
        ok(check);
    }
    SECTION("a directory where the header should be") {
        std::filesystem::create_directories(header);
        const Run run = run_kingen(check);
        CHECK(run.exit_code == 1);
        CHECK_THAT(run.err, Catch::StartsWith("kingen: " + header + ": error: missing;"));
    }
}

TEST_CASE("generate --check fails on a bad spec as generate does, and cannot be combined with --list-outputs", "[cli][generate][check][errors]") {
    const TempDir dir;
    const std::string spec = dir / "broken.yaml";
    write_file(spec, broken_crane);
    const Run broken = run_kingen({"generate", spec, "-o", dir / "out", "--check"});
    CHECK(broken.exit_code == 1);
    CHECK(broken.err == "kingen: " + spec + ":6:50: error: undefined symbol 'h'\n");
    const Run both = run_kingen({"generate", two_link_arm, "-o", dir / "out", "--check", "--list-outputs"});
    CHECK(both.exit_code == 1);
    CHECK(both.out.empty());
    CHECK(both.err == "kingen: error: --list-outputs excludes --check\nrun 'kingen --help' for usage\n");
    CHECK(!std::filesystem::exists(dir / "out"));
}

// kingen_add_kinematics names a header after its spec file unless given NAME, and passes that as --name; the
// tests/ CMake files name their targets so too. Without --name, every spec's header is named after its file.
TEST_CASE("every spec in specs/ is named after its file", "[cli][generate][list-outputs]") {
    int count = 0;
    for (const auto& entry : std::filesystem::directory_iterator(specs)) {
        if (entry.path().extension() != ".yaml") continue;
        ++count;
        DYNAMIC_SECTION(entry.path().filename().string()) {
            CHECK(ok({"generate", entry.path().string(), "--list-outputs"}).out == entry.path().stem().string() + ".hpp\n");
        }
    }
    CHECK(count > 0);
}

// ---- generate --lang c: a C99 header ----

TEST_CASE("generate --lang c writes <name>.h, and --list-outputs names it", "[cli][generate][c]") {
    const TempDir dir;
    CHECK(ok({"generate", two_link_arm, "--lang", "c", "--list-outputs"}).out == "two_link_arm.h\n");
    const Run run = ok({"generate", two_link_arm, "-o", dir.path().string(), "--lang", "c"});
    CHECK_THAT(run.out, Catch::StartsWith("wrote " + (dir / "two_link_arm.h") + " ("));
    CHECK(listing(dir.path()) == std::set<std::string>{"two_link_arm.h"});
    const std::string header = read_file(dir / "two_link_arm.h");
    CHECK_THAT(header, Catch::Contains("static inline void two_link_arm_pose_and_jacobian_tip(const double q[2],\n"
                                       "                                                      double H[16],\n"
                                       "                                                      double J[12],\n"));
    CHECK_THAT(header, Catch::Contains("#define TWO_LINK_ARM_KINGEN_GENERATED_FORMAT"));
    CHECK_THAT(header, !Catch::Contains("#include <Eigen") && !Catch::Contains("template <"));
}

TEST_CASE("generate --lang c refuses --simd and unknown languages", "[cli][generate][c][errors]") {
    const TempDir dir;
    const Run simd = run_kingen({"generate", two_link_arm, "-o", dir.path().string(), "--lang", "c", "--simd"});
    CHECK(simd.exit_code == 1);
    CHECK(simd.err == "kingen: error: --simd writes C++: it cannot be combined with --lang c\n");
    CHECK(std::filesystem::is_empty(dir.path()));
    const Run unknown = run_kingen({"generate", two_link_arm, "-o", dir.path().string(), "--lang", "rust"});
    CHECK(unknown.exit_code == 1);
    CHECK_THAT(unknown.err, Catch::Contains("--lang"));
}

// ---- generate --lang python: the C++ header, a pybind11 module over it and its stub ----

TEST_CASE("generate --lang python writes <name>.hpp, <name>_py.cpp and <name>.pyi, and --list-outputs names them",
          "[cli][generate][python]") {
    const TempDir dir, cpp;
    CHECK(ok({"generate", two_link_arm, "--lang", "python", "--list-outputs"}).out ==
          "two_link_arm.hpp\ntwo_link_arm_py.cpp\ntwo_link_arm.pyi\n");
    const Run run = ok({"generate", two_link_arm, "-o", dir.path().string(), "--lang", "python"});
    CHECK_THAT(run.out, Catch::StartsWith("wrote " + (dir / "two_link_arm.hpp") + ", " + (dir / "two_link_arm_py.cpp") +
                                          ", " + (dir / "two_link_arm.pyi") + " ("));
    CHECK(listing(dir.path()) == std::set<std::string>{"two_link_arm.hpp", "two_link_arm_py.cpp", "two_link_arm.pyi"});
    ok({"generate", two_link_arm, "-o", cpp.path().string()});
    CHECK(read_file(dir / "two_link_arm.hpp") == read_file(cpp / "two_link_arm.hpp"));
    const std::string module = read_file(dir / "two_link_arm_py.cpp");
    CHECK_THAT(module, Catch::Contains("#include \"two_link_arm.hpp\"") && Catch::Contains("PYBIND11_MODULE(two_link_arm, m) {"));
    CHECK_THAT(module, Catch::Contains("{\"l1\", [](kp::Params& p) -> double& { return p.l1; }},"));
    CHECK_THAT(module, Catch::Contains("&kp::evaluate::pose_and_jacobian_tip, nullptr, nullptr,") &&
                           !Catch::Contains("&kp::batch::"));
    const std::string stub = read_file(dir / "two_link_arm.pyi");
    CHECK_THAT(stub, Catch::StartsWith("# Generated by kingen "));
    CHECK_THAT(stub, Catch::Contains("    def __init__(self, *, l1: float = 1.0, l2: float = 0.8, lc1: float = 0.5, "
                                     "lc2: float = 0.4) -> None: ...\n"));
    CHECK_THAT(stub, Catch::Contains("def pose_and_jacobian_tip(q: npt.ArrayLike, p: Optional[Params] = None) -> "
                                     "Tuple[npt.NDArray[np.float64], npt.NDArray[np.float64]]:\n"));
    // The spec's `- { ik: tip }`: bound for one pose H, room for every solution (tests/python/test_ik.py).
    CHECK_THAT(module, Catch::Contains("IkSolutions<chain::ik_tip_max_solutions>::make();") &&
                           Catch::Contains("        {\"ik_tip\", \"tip\", {}, kp::chain::ik_tip_branches,"));
    CHECK_THAT(stub, Catch::Contains("def ik_tip(H: npt.ArrayLike, p: Optional[Params] = None) -> "
                                     "Tuple[npt.NDArray[np.float64], npt.NDArray[np.bool_]]:\n"));
    const Run check = ok({"generate", two_link_arm, "-o", dir.path().string(), "--lang", "python", "--check"});
    CHECK(check.out == (dir / "two_link_arm.hpp") + " is up to date\n" + (dir / "two_link_arm_py.cpp") + " is up to date\n" +
                           (dir / "two_link_arm.pyi") + " is up to date\n");
}

TEST_CASE("generate --lang python --simd evaluates N configurations as the _batch functions do", "[cli][generate][python]") {
    const TempDir dir;
    ok({"generate", two_link_arm, "-o", dir.path().string(), "--lang", "python", "--simd"});
    CHECK_THAT(read_file(dir / "two_link_arm.hpp"), Catch::Contains("inline void pose_tip_batch("));
    const std::string module = read_file(dir / "two_link_arm_py.cpp");
    CHECK_THAT(module, Catch::Contains("&kp::evaluate::pose_tip, &kp::batch::pose_tip, \"pose_tip_batch\","));
    CHECK_THAT(module, Catch::Contains("        scatter_rows(chain::pose_tip<Batch>(x, p), out[0], i, n);\n"));
    CHECK_THAT(read_file(dir / "two_link_arm.pyi"), Catch::Contains("computed SIMD across configurations as\n"
                                                                      "    pose_tip_batch computes them, without the GIL."));
}

TEST_CASE("generate --lang python refuses a module Python cannot import, and renames keyword parameters",
          "[cli][generate][python][errors]") {
    const TempDir dir;
    const Run keyword = run_kingen({"generate", two_link_arm, "-o", dir / "out", "--lang", "python", "--name", "lambda"});
    CHECK(keyword.exit_code == 1);
    CHECK(keyword.err == "kingen: error: --lang python: the module would be named 'lambda', a Python keyword, which no "
                         "import statement can name; name it otherwise with --name\n");
    const Run binding = run_kingen({"generate", two_link_arm, "-o", dir / "out", "--lang", "python", "--name", "pybind11"});
    CHECK(binding.exit_code == 1);
    CHECK_THAT(binding.err, Catch::Contains("'pybind11' is a namespace the Python binding uses"));
    CHECK(!std::filesystem::exists(dir / "out"));
    // As C++ both names are fine.
    ok({"generate", two_link_arm, "-o", dir / "cpp", "--name", "lambda"});
    write_file(dir / "kw.yaml", "kingen: 1\nname: kw\nparameters:\n  lambda: 0.5\n  self: 2\njoints:\n"
                                "  - { name: q, type: revolute }\nframes:\n"
                                "  - { name: a, parent: world, transform: \"Rz(q) Tx(lambda*self)\" }\n");
    ok({"generate", dir / "kw.yaml", "-o", dir / "kw", "--lang", "python"});
    CHECK_THAT(read_file(dir / "kw/kw_py.cpp"), Catch::Contains("{\"lambda_\", [](kp::Params& p) -> double& { return p.lambda; }}") &&
                                                   Catch::Contains("{\"self_\", [](kp::Params& p) -> double& { return p.self; }}"));
    CHECK_THAT(read_file(dir / "kw/kw.pyi"),
               Catch::Contains("    def __init__(self, *, lambda_: float = 0.5, self_: float = 2.0) -> None: ...\n"));
    write_file(dir / "twice.yaml", "kingen: 1\nname: twice\nparameters:\n  lambda: 0.5\n  lambda_: 1\njoints:\n"
                                   "  - { name: q, type: revolute }\nframes:\n"
                                   "  - { name: a, parent: world, transform: \"Rz(q) Tx(lambda + lambda_)\" }\n");
    const Run twice = run_kingen({"generate", dir / "twice.yaml", "-o", dir / "twice", "--lang", "python"});
    CHECK(twice.exit_code == 1);
    CHECK(twice.err == "kingen: error: --lang python: the parameters 'lambda' and 'lambda_' would both be Params.lambda_\n");
}

// ---- generate: no name declared twice ----

TEST_CASE("every spec in specs/ generates as C++, C++ --simd, C and Python", "[cli][generate][names]") {
    const std::vector<std::vector<std::string>> variants = {{}, {"--simd"}, {"--lang", "c"}, {"--lang", "python", "--simd"}};
    int count = 0;
    for (const auto& entry : std::filesystem::directory_iterator(specs)) {
        if (entry.path().extension() != ".yaml") continue;
        ++count;
        for (const std::vector<std::string>& variant : variants)
            DYNAMIC_SECTION(entry.path().filename().string() << (variant.empty() ? "" : " " + variant.front())) {
                const TempDir dir;
                std::vector<std::string> arguments{"generate", entry.path().string(), "-o", dir.path().string()};
                arguments.insert(arguments.end(), variant.begin(), variant.end());
                ok(arguments);
                const bool python = variant.size() > 1 && variant[1] == "python";  // the header, module and stub
                CHECK(listing(dir.path()).size() == (python ? 3 : 1));
            }
    }
    CHECK(count == 17);
}

TEST_CASE("generate rejects a frame whose kernel would be named like a table, and writes nothing", "[cli][generate][names][errors]") {
    const TempDir dir;
    write_file(dir / "arm.yaml", "kingen: 1\nname: arm\njoints:\n  - { name: q, type: revolute }\nframes:\n"
                                 "  - { name: kernels, parent: world, transform: \"Rz(q) Tx(1)\" }\n");
    const Run run = run_kingen({"generate", dir / "arm.yaml", "-o", dir / "out"});
    CHECK(run.exit_code == 1);
    CHECK(run.err == "kingen: " + (dir / "arm.yaml") + ":6:5: error: frame 'kernels' would make pose_kernels, which is also the name "
                     "of a table of the generated header; rename the frame\n");
    CHECK(!std::filesystem::exists(dir / "out"));
    // Listing names the file without building the kernels: the collision is not looked for.
    CHECK(ok({"generate", dir / "arm.yaml", "--list-outputs"}).out == "arm.hpp\n");
}

TEST_CASE("generate --name refuses a namespace the header uses", "[cli][generate][errors]") {
    const TempDir dir;
    const Run run = run_kingen({"generate", two_link_arm, "-o", dir.path().string(), "--name", "Eigen"});
    CHECK(run.exit_code == 1);
    CHECK_THAT(run.err, Catch::Contains("--name: 'Eigen' is a namespace the generated C++ header uses"));
    CHECK(std::filesystem::is_empty(dir.path()));
}

// ---- generate's writes: each run has a temporary of its own, and an interrupted run leaves none behind ----

namespace {

using kingen::test::Process;

// The names in `dir` that are generate's temporaries: `.<file>.kingen-<pid>-<random>.tmp`.
std::vector<std::string> temporaries(const std::filesystem::path& dir) {
    std::vector<std::string> names;
    for (const std::string& name : listing(dir))
        if (name.front() == '.' && name.find(".kingen-") != std::string::npos) names.push_back(name);
    return names;
}

// The one temporary a run has created in `dir`, once it has, or "" after 20 s.
std::string await_temporary(const std::filesystem::path& dir, Process& run) {
    for (int tick = 0; tick < 2000 && run.running(); ++tick) {
        const std::vector<std::string> names = temporaries(dir);
        if (!names.empty()) return names.front();
        ::usleep(10000);
    }
    return "";
}

// kingen with `arguments` under strace with `options`. LeakSanitizer cannot run under ptrace, so a kingen built
// with it (scripts/test_sanitizers.sh) runs traced without leak checks, its other checks kept.
std::vector<std::string> traced_kingen(const std::vector<std::string>& options,
                                       const std::vector<std::string>& arguments) {
    const char* asan = std::getenv("ASAN_OPTIONS");
    const std::string without_leak_checks = (asan ? std::string(asan) + ":" : "") + "detect_leaks=0";
    std::vector<std::string> command = {"strace", "-f", "-qq", "-E", "ASAN_OPTIONS=" + without_leak_checks};
    command.insert(command.end(), options.begin(), options.end());
    command.push_back(KINGEN_EXECUTABLE);
    command.insert(command.end(), arguments.begin(), arguments.end());
    return command;
}

// kingen under strace, its first fsync (the generated file's, before the rename) held for 3 s: the temporary
// exists, open, that long. Not its first write: the sanitizers' runtime writes to a pipe of its own.
std::vector<std::string> slowed_kingen(const std::vector<std::string>& arguments) {
    return traced_kingen({"-o", "/dev/null", "-e", "trace=fsync", "-e", "inject=fsync:delay_enter=3000000:when=1"},
                         arguments);
}

// The pid in a temporary's name.
pid_t writer_of(const std::string& temporary) {
    const std::size_t at = temporary.find(".kingen-") + std::string(".kingen-").size();
    return static_cast<pid_t>(std::stol(temporary.substr(at)));
}

// A pid no process has: a child's, once it has exited and been reaped.
pid_t dead_pid() {
    const pid_t child = ::fork();
    if (child == 0) ::_exit(0);
    ::waitpid(child, nullptr, 0);
    return child;
}

}  // namespace

TEST_CASE("generate: two runs writing the same header at once leave one run's complete output", "[cli][generate][write]") {
    const TempDir references, dir;
    ok({"generate", two_link_arm, "-o", references.path().string(), "--simd"});
    const std::string simd = read_file(references / "two_link_arm.hpp");
    REQUIRE(!simd.empty());

    Process first(slowed_kingen({"generate", two_link_arm, "-o", dir.path().string(), "--simd"}));
    const std::string held = await_temporary(dir.path(), first);
    INFO("stderr of the first run: " << first.err());
    REQUIRE(!held.empty());
    ok({"generate", two_link_arm, "-o", dir.path().string()});  // a different header to the same file, meanwhile
    REQUIRE(first.running());  // so the second run really wrote while the first had its temporary open
    CHECK(temporaries(dir.path()) == std::vector<std::string>{held});
    const int status = first.wait();
    REQUIRE(WIFEXITED(status));
    CHECK(WEXITSTATUS(status) == 0);
    CHECK(read_file(dir / "two_link_arm.hpp") == simd);  // the first, renamed last, whole
    CHECK(listing(dir.path()) == std::set<std::string>{"two_link_arm.hpp"});
}

TEST_CASE("generate: 20 runs of two specs writing one header at once leave one complete header and no temporary", "[cli][generate][write]") {
    const std::vector<std::string> sources = {two_link_arm, tower_crane};
    std::set<std::string> outputs;  // what each spec's run writes as x.hpp
    for (const std::string& spec : sources) {
        const TempDir one;
        ok({"generate", spec, "-o", one.path().string(), "--name", "x"});
        outputs.insert(read_file(one / "x.hpp"));
    }
    REQUIRE(outputs.size() == 2);
    for (int round = 0; round < 3; ++round)
        DYNAMIC_SECTION("round " << round) {
            const TempDir dir;
            std::vector<std::unique_ptr<Process>> runs;
            for (int i = 0; i < 20; ++i)
                runs.push_back(std::make_unique<Process>(std::vector<std::string>{
                    KINGEN_EXECUTABLE, "generate", sources[i % 2], "-o", dir.path().string(), "--name", "x"}));
            for (const std::unique_ptr<Process>& run : runs) {
                const int status = run->wait();
                INFO("stderr: " << run->err());
                REQUIRE(WIFEXITED(status));
                CHECK(WEXITSTATUS(status) == 0);
            }
            CHECK(listing(dir.path()) == std::set<std::string>{"x.hpp"});
            CHECK(outputs.count(read_file(dir / "x.hpp")) == 1);
        }
}

TEST_CASE("generate never writes through a symbolic link planted at a temporary's name", "[cli][generate][write]") {
    const TempDir dir, elsewhere, log;
    write_file(elsewhere / "victim", "keep me\n");
    // The fixed name earlier versions used, and the pattern's name without a pid or random part.
    const std::vector<std::string> planted = {"tower_crane.hpp.kingen-tmp", ".tower_crane.hpp.kingen-tmp",
                                              ".tower_crane.hpp.kingen-.tmp"};
    for (const std::string& name : planted) std::filesystem::create_symlink(elsewhere / "victim", dir / name);

    Process traced(traced_kingen({"-o", log / "openat", "-e", "trace=openat"},
                                 {"generate", tower_crane, "-o", dir.path().string()}));
    const int status = traced.wait();
    INFO("stderr: " << traced.err());
    REQUIRE(WIFEXITED(status));
    REQUIRE(WEXITSTATUS(status) == 0);
    CHECK(read_file(elsewhere / "victim") == "keep me\n");
    for (const std::string& name : planted) CHECK(std::filesystem::is_symlink(dir / name));
    CHECK(listing(dir.path()).size() == planted.size() + 1);
    CHECK_THAT(read_file(dir / "tower_crane.hpp"), Catch::Contains("namespace tower_crane"));

    // The temporary it did use was created exclusively, refusing a link, so nothing planted there is ever followed.
    std::istringstream calls(read_file(log / "openat"));
    std::vector<std::string> opened;
    for (std::string line; std::getline(calls, line);)
        if (line.find("/.tower_crane.hpp.kingen-") != std::string::npos) opened.push_back(line);
    REQUIRE(opened.size() == 1);
    CHECK_THAT(opened.front(), Catch::Contains("O_CREAT") && Catch::Contains("O_EXCL") && Catch::Contains("O_NOFOLLOW"));
}

TEST_CASE("generate ended by SIGTERM or SIGINT while writing leaves no temporary and no file", "[cli][generate][write]") {
    for (const int signal_number : {SIGTERM, SIGINT})
        DYNAMIC_SECTION("signal " << signal_number) {
            const TempDir dir;
            Process run(slowed_kingen({"generate", tower_crane, "-o", dir.path().string()}));
            const std::string held = await_temporary(dir.path(), run);
            INFO("stderr: " << run.err());
            REQUIRE(!held.empty());
            REQUIRE(::kill(writer_of(held), signal_number) == 0);
            const int status = run.wait();
            // strace ends as its tracee did: by the signal, not by finishing the write.
            REQUIRE(WIFSIGNALED(status));
            CHECK(WTERMSIG(status) == signal_number);
            CHECK(listing(dir.path()).empty());
        }
}

TEST_CASE("generate removes the temporaries of its file that runs no longer alive left behind", "[cli][generate][write]") {
    const TempDir dir;
    const std::string dead = std::to_string(dead_pid()), alive = std::to_string(::getpid());
    const std::string stale = ".tower_crane.hpp.kingen-" + dead + "-00c0ffee00c0ffee.tmp";
    const std::string live = ".tower_crane.hpp.kingen-" + alive + "-00c0ffee00c0ffee.tmp";  // a writer still running
    const std::string other = ".two_link_arm.hpp.kingen-" + dead + "-00c0ffee00c0ffee.tmp";  // another file's
    for (const std::string& name : {stale, live, other}) write_file(dir / name, "half a hea");

    ok({"generate", tower_crane, "-o", dir.path().string()});
    CHECK(listing(dir.path()) == std::set<std::string>{"tower_crane.hpp", live, other});
}

TEST_CASE("generate removes the temporary a run killed by SIGKILL left behind", "[cli][generate][write]") {
    const TempDir dir;
    Process killed(slowed_kingen({"generate", tower_crane, "-o", dir.path().string()}));
    const std::string held = await_temporary(dir.path(), killed);
    REQUIRE(!held.empty());
    REQUIRE(::kill(writer_of(held), SIGKILL) == 0);
    killed.wait();
    REQUIRE(temporaries(dir.path()) == std::vector<std::string>{held});  // SIGKILL cannot be handled

    ok({"generate", tower_crane, "-o", dir.path().string()});
    CHECK(listing(dir.path()) == std::set<std::string>{"tower_crane.hpp"});
}
