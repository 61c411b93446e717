// `kingen print` of closed forms too large to print (cli/print.cpp, derive::BoundedClosedForms): decimal angles
// print deep frames as the parent's pose times their own, which evaluate to the runtime's poses; specs print in full.
#include "cli_runner.hpp"

#include <catch2/catch.hpp>
#include <ginac/ginac.h>

#include <array>
#include <filesystem>
#include <map>
#include <random>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

namespace {

using kingen::test::Run;
using kingen::test::run_kingen;
using kingen::test::TempDir;
using kingen::test::write_file;

using Matrix = std::vector<std::vector<double>>;

const std::string robots = std::string(KINGEN_TEST_DATA_DIR) + "/robots";

// Seven revolute joints, each after Rx(1.5708): 1.5708 is not pi/2, so nothing folds and the closed form grows
// several-fold per joint.
const std::string decimal_chain = R"yaml(kingen: 1
name: decimal_chain
joints:
  - { name: q1, type: revolute }
  - { name: q2, type: revolute }
  - { name: q3, type: revolute }
  - { name: q4, type: revolute }
  - { name: q5, type: revolute }
  - { name: q6, type: revolute }
  - { name: q7, type: revolute }
frames:
  - { name: l1, parent: world, transform: "Rz(q1)" }
  - { name: l2, parent: l1, transform: "Tz(0.1) Rx(1.5708) Rz(q2)" }
  - { name: l3, parent: l2, transform: "Tz(0.1) Rx(1.5708) Rz(q3)" }
  - { name: l4, parent: l3, transform: "Tz(0.1) Rx(1.5708) Rz(q4)" }
  - { name: l5, parent: l4, transform: "Tz(0.1) Rx(1.5708) Rz(q5)" }
  - { name: l6, parent: l5, transform: "Tz(0.1) Rx(1.5708) Rz(q6)" }
  - { name: l7, parent: l6, transform: "Tz(0.1) Rx(1.5708) Rz(q7)" }
points:
  - { name: tip, frame: l7, at: [0, 0.02, 0.05] }
)yaml";

const std::vector<std::string> chain_frames = {"l1", "l2", "l3", "l4", "l5", "l6", "l7"};

std::vector<std::string> lines_of(const std::string& text) {
    std::vector<std::string> out;
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);) out.push_back(line);
    return out;
}

// What `print` wrote, in text format: the matrices by title, and each product line `A = B · C   (...)` as A -> (B, C).
struct Printed {
    std::map<std::string, std::vector<std::vector<std::string>>> matrices;
    std::map<std::string, std::pair<std::string, std::string>> products;
};

Printed parse(const std::string& text) {
    static const std::regex product(R"(^(\S+) = (\S+) · (\S+)   \(its closed form exceeds \d+ expression nodes\)$)");
    static const std::regex entry(R"(^  \((\d+),(\d+)\) = (.*)$)");
    static const std::regex column_gap(" {2,}");
    Printed p;
    std::string title;
    for (const std::string& line : lines_of(text)) {
        std::smatch m;
        if (std::regex_match(line, m, product)) {
            p.products[m[1]] = {m[2], m[3]};
        } else if (std::regex_match(line, m, entry)) {  // an entry list: (i,j) = e
            auto& rows = p.matrices[title];
            const std::size_t i = std::stoul(m[1]) - 1, j = std::stoul(m[2]) - 1;
            rows.resize(std::max(rows.size(), i + 1));
            rows[i].resize(std::max(rows[i].size(), j + 1));
            rows[i][j] = m[3];
        } else if (line.rfind("  [ ", 0) == 0) {  // a grid row: [ a  b  c ]
            const std::string inner = line.substr(4, line.rfind(']') - 4);
            std::vector<std::string> row;
            for (std::sregex_token_iterator it(inner.begin(), inner.end(), column_gap, -1), end; it != end; ++it)
                if (it->length() > 0) row.push_back(*it);
            p.matrices[title].push_back(row);
        } else if (line.size() > 2 && (line.substr(line.size() - 2) == " =" || line.back() == ':')) {
            title = line.substr(0, line.size() - (line.back() == ':' ? 1 : 2));
        }
    }
    return p;
}

// Evaluates printed poses and positions at one configuration, multiplying out the products.
class Evaluator {
public:
    Evaluator(const Printed& printed, const std::vector<double>& q) : printed_(printed) {
        for (std::size_t i = 0; i < q.size(); ++i) values_[symbol("q" + std::to_string(i + 1))] = q[i];
    }

    Matrix operator()(const std::string& title) {
        if (const auto product = printed_.products.find(title); product != printed_.products.end())
            return multiply((*this)(product->second.first), (*this)(product->second.second));
        const auto found = printed_.matrices.find(title);
        if (found == printed_.matrices.end()) FAIL("nothing printed as " << title);
        Matrix out;
        for (const auto& row : found->second) {
            out.emplace_back();
            for (const std::string& e : row)
                out.back().push_back(GiNaC::ex_to<GiNaC::numeric>(reader_(e).subs(values_).evalf()).to_double());
        }
        return out;
    }

private:
    GiNaC::ex symbol(const std::string& name) { return reader_(name); }

    // A pose times a pose or a point (3 × 1, homogeneous coordinates implied).
    static Matrix multiply(const Matrix& a, const Matrix& b) {
        const bool point = b.size() == 3;
        Matrix out(point ? 3 : 4, std::vector<double>(b[0].size(), 0));
        for (std::size_t i = 0; i < out.size(); ++i)
            for (std::size_t j = 0; j < b[0].size(); ++j) {
                for (std::size_t k = 0; k < b.size(); ++k) out[i][j] += a[i][k] * b[k][j];
                if (point) out[i][j] += a[i][3];
            }
        return out;
    }

    const Printed& printed_;
    GiNaC::parser reader_;  // one symbol table: q1 in every entry is the same symbol
    GiNaC::exmap values_;
};

// The numbers of `kingen eval --json` after `key`, row by row as they appear.
std::vector<double> eval_numbers(const std::vector<std::string>& arguments, const std::string& key) {
    const Run run = run_kingen(arguments);
    REQUIRE(run.exit_code == 0);
    const std::string tail = run.out.substr(run.out.find("\"" + key + "\""));
    static const std::regex number(R"(-?\d+(\.\d+)?([eE][-+]?\d+)?)");
    std::vector<double> out;
    for (std::sregex_iterator it(tail.begin(), tail.end(), number), end; it != end; ++it) out.push_back(std::stod(it->str()));
    return out;
}

std::string joined(const std::vector<double>& q) {
    std::ostringstream s;
    s.precision(17);
    for (std::size_t i = 0; i < q.size(); ++i) s << (i ? "," : "") << q[i];
    return s.str();
}

Matrix inverse_pose(const Matrix& H) {
    Matrix inv(4, std::vector<double>(4, 0));
    for (int i = 0; i < 3; ++i) {
        for (int j = 0; j < 3; ++j) {
            inv[i][j] = H[j][i];
            inv[i][3] -= H[j][i] * H[j][3];
        }
    }
    inv[3][3] = 1;
    return inv;
}

void check_near(const Matrix& printed, const std::vector<double>& expected, const std::string& what) {
    INFO(what);
    REQUIRE(printed.size() * printed[0].size() == expected.size());
    for (std::size_t i = 0; i < printed.size(); ++i)
        for (std::size_t j = 0; j < printed[i].size(); ++j)
            CHECK(printed[i][j] == Approx(expected[i * printed[i].size() + j]).epsilon(0).margin(1e-9));
}

// The titles of the poses a print shows, H_world^F, in order.
std::vector<std::string> frames_printed(const std::string& out) {
    std::vector<std::string> frames;
    static const std::regex title(R"(^H_world\^(\S+?)( =|:))");
    for (const std::string& line : lines_of(out)) {
        std::smatch m;
        if (std::regex_search(line, m, title)) frames.push_back(m[1]);
    }
    return frames;
}

}  // namespace

TEST_CASE("print: decimal angles print the deep frames as H_world^parent · H_parent^F, which is the runtime's pose",
          "[cli][print][closed_form]") {
    const TempDir dir;
    const std::string spec = dir / "decimal_chain.yaml";
    write_file(spec, decimal_chain);
    const Run run = run_kingen({"print", spec});
    REQUIRE(run.exit_code == 0);
    const Printed printed = parse(run.out);
    for (const char* shallow : {"H_world^l1", "H_world^l2", "H_world^l3"}) {
        CHECK(printed.matrices.count(shallow) == 1);
        CHECK(printed.products.count(shallow) == 0);
    }
    // Once a frame falls back, every frame below it does, with its own transform in closed form.
    bool fell_back = false;
    for (const std::string& f : chain_frames) {
        const bool product = printed.products.count("H_world^" + f) == 1;
        CHECK(product == !printed.matrices.count("H_world^" + f));
        CHECK((!fell_back || product));
        fell_back = fell_back || product;
    }
    REQUIRE(printed.products.count("H_world^l7") == 1);
    CHECK(printed.products.at("H_world^l7") == std::pair<std::string, std::string>{"H_world^l6", "H_l6^l7"});
    REQUIRE(printed.products.count("p_world^tip") == 1);
    CHECK(printed.products.at("p_world^tip") == std::pair<std::string, std::string>{"H_world^l7", "p_l7^tip"});

    std::mt19937 random(12);
    std::uniform_real_distribution<double> angle(-3.14, 3.14);
    for (int sample = 0; sample < 3; ++sample) {
        std::vector<double> q(7);
        for (double& v : q) v = angle(random);
        Evaluator value(printed, q);
        for (const std::string& f : chain_frames)
            check_near(value("H_world^" + f), eval_numbers({"eval", spec, "--frame", f, "--q", joined(q), "--json"}, "pose"), f);
        check_near(value("p_world^tip"), eval_numbers({"eval", spec, "--point", "tip", "--q", joined(q), "--json"}, "position"), "tip");
    }
}

TEST_CASE("print --frame, --from, --format latex and --abbrev fall back alike", "[cli][print][closed_form]") {
    const TempDir dir;
    const std::string spec = dir / "decimal_chain.yaml";
    write_file(spec, decimal_chain);
    const Run all = run_kingen({"print", spec});
    REQUIRE(all.exit_code == 0);

    SECTION("--frame l7 alone prints the block of the whole print") {
        const Run one = run_kingen({"print", spec, "--frame", "l7"});
        REQUIRE(one.exit_code == 0);
        CHECK_THAT(one.out, Catch::StartsWith("H_world^l7 = H_world^l6 · H_l6^l7   (its closed form exceeds"));
        CHECK_THAT(all.out, Catch::Contains(one.out));
    }
    SECTION("--from l1: H_l1^F = H_l1^parent · H_parent^F, which is (H_world^l1)^-1 H_world^F") {
        const Run from = run_kingen({"print", spec, "--from", "l1"});
        REQUIRE(from.exit_code == 0);
        const Printed printed = parse(from.out);
        REQUIRE(printed.products.count("H_l1^l7") == 1);
        CHECK(printed.products.at("H_l1^l7") == std::pair<std::string, std::string>{"H_l1^l6", "H_l6^l7"});
        CHECK(printed.matrices.count("H_l1^l2") == 1);
        const std::vector<double> q = {0.3, -1.2, 2.1, 0.7, -2.5, 1.9, -0.4};
        Evaluator value(printed, q);
        const std::vector<double> l1 = eval_numbers({"eval", spec, "--frame", "l1", "--q", joined(q), "--json"}, "pose");
        const Matrix world_l1 = {{l1[0], l1[1], l1[2], l1[3]}, {l1[4], l1[5], l1[6], l1[7]},
                                 {l1[8], l1[9], l1[10], l1[11]}, {l1[12], l1[13], l1[14], l1[15]}};
        for (const std::string& f : chain_frames) {
            const std::vector<double> world_f = eval_numbers({"eval", spec, "--frame", f, "--q", joined(q), "--json"}, "pose");
            const Matrix l1_f = value("H_l1^" + f);
            std::vector<double> expected;  // (H_world^l1)^-1 H_world^F, row-major
            const Matrix inv = inverse_pose(world_l1);
            for (int i = 0; i < 4; ++i)
                for (int j = 0; j < 4; ++j) {
                    double sum = 0;
                    for (int k = 0; k < 4; ++k) sum += inv[i][k] * world_f[k * 4 + j];
                    expected.push_back(sum);
                }
            check_near(l1_f, expected, f);
        }
    }
    SECTION("--format latex writes the product with \\cdot") {
        const Run tex = run_kingen({"print", spec, "--format", "latex", "--frame", "l7"});
        REQUIRE(tex.exit_code == 0);
        CHECK_THAT(tex.out, Catch::StartsWith("H_{\\mathrm{world}}^{\\mathrm{l7}} = H_{\\mathrm{world}}^{\\mathrm{l6}} \\cdot "
                                              "H_{\\mathrm{l6}}^{\\mathrm{l7}} \\quad \\text{(its closed form exceeds"));
        CHECK_THAT(tex.out, Catch::Contains("\nH_{\\mathrm{l6}}^{\\mathrm{l7}} = \\begin{bmatrix}\n"));
    }
    SECTION("--abbrev abbreviates the printed factors too") {
        const Run abbrev = run_kingen({"print", spec, "--abbrev"});
        REQUIRE(abbrev.exit_code == 0);
        CHECK_THAT(abbrev.out, Catch::Contains("\nH_world^l7 = H_world^l6 · H_l6^l7   (its closed form exceeds"));
        CHECK_THAT(abbrev.out, Catch::Contains("\nH_l6^l7 =\n  [ c_q7 ") && Catch::Contains("\nwhere\n  c_q1 = cos(q1)\n"));
    }
}

TEST_CASE("every spec in specs/ prints in full closed form, from world and from each of its frames", "[cli][print][closed_form]") {
    for (const auto& entry : std::filesystem::directory_iterator(KINGEN_SPECS_DIR)) {
        if (entry.path().extension() != ".yaml") continue;
        if (entry.path().stem() == "snake") continue;  // 20 joints in space on purpose: see the next case
        const std::string spec = entry.path().string();
        INFO(spec);
        const Run all = run_kingen({"print", spec});
        REQUIRE(all.exit_code == 0);
        CHECK_THAT(all.out, !Catch::Contains("exceeds"));
        for (const std::string& from : frames_printed(all.out)) {
            INFO("--from " << from);
            const Run relative = run_kingen({"print", spec, "--from", from});
            REQUIRE(relative.exit_code == 0);
            CHECK_THAT(relative.out, !Catch::Contains("exceeds"));
        }
    }
}

TEST_CASE("the snake prints its first seven frames in full and the deeper ones as products", "[cli][print][closed_form]") {
    const Run all = run_kingen({"print", std::string(KINGEN_SPECS_DIR) + "/snake.yaml"});
    REQUIRE(all.exit_code == 0);
    CHECK_THAT(all.out, Catch::StartsWith("H_world^m1 =\n"));
    CHECK_THAT(all.out, Catch::Contains("\nH_world^m7:\n"));  // wide: entry by entry
    CHECK_THAT(all.out, Catch::Contains("\nH_world^m8 = H_world^m7 · H_m7^m8   (its closed form exceeds"));
    CHECK_THAT(all.out, Catch::Contains("\nH_world^m20 = H_world^m19 · H_m19^m20   (its closed form exceeds"));
}

TEST_CASE("every vendored URDF prints; those whose angles snap to multiples of pi/12 in full", "[cli][print][urdf]") {
    // Their angles are exact (0, pi/2, pi/4, ...), so they print like the specs; xarm (1.5708) and nao (0.707106)
    // do not, and fall back below some link.
    const std::map<std::string, bool> full = {{"double_pendulum.urdf", true}, {"kuka_iiwa.urdf", true},
                                              {"nao.urdf", false},            {"panda.urdf", true},
                                              {"ur10.urdf", true},            {"ur5.urdf", true},
                                              {"vision60.urdf", true},        {"xarm6_with_gripper.urdf", false}};
    std::size_t known = 0;
    for (const auto& entry : std::filesystem::directory_iterator(robots)) {
        if (entry.path().extension() != ".urdf") continue;
        const std::string name = entry.path().filename().string();
        INFO(name);
        const Run run = run_kingen({"print", entry.path().string()});
        REQUIRE(run.exit_code == 0);
        CHECK_THAT(run.out, Catch::StartsWith("H_world^"));
        if (const auto expected = full.find(name); expected != full.end()) {
            ++known;
            const bool in_full = run.out.find("exceeds") == std::string::npos;
            CHECK(in_full == expected->second);
        }
    }
    CHECK(known == full.size());
}
