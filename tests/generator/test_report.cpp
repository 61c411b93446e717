// kingen report end to end: the HTML is well-formed XML, self-contained (no script, nothing fetched), and its MathML
// round-trips: read back and evaluated at random configurations, the poses, positions, Jacobians, determinants,
// Euler products and inversions equal the runtime, for the two-link arm and the UR5. The LaTeX twin is complete.
#include "cli_runner.hpp"
#include "mathml_evaluator.hpp"
#include "xml_support.hpp"

#include "kingen/model/build.hpp"
#include "kingen/model/to_runtime.hpp"
#include "kingen/spec/load.hpp"

#include <kingen/rt/euler_angles.hpp>
#include <kingen/rt/forward_kinematics.hpp>
#include <kingen/rt/jacobian.hpp>

#include <catch2/catch.hpp>

#include <Eigen/LU>

#include <random>

namespace {

using kingen::test::attribute;
using kingen::test::by_tag;
using kingen::test::descendants;
using kingen::test::MathmlEvaluator;
using kingen::test::parse_xml;
using kingen::test::read_file;
using kingen::test::Run;
using kingen::test::run_kingen;
using kingen::test::TempDir;

const std::string specs = KINGEN_SPECS_DIR;
constexpr double tolerance = 1e-12;

struct Chain {
    kingen::model::Model model;
    kingen::rt::Model runtime;
    std::map<std::string, double> parameters;  // name -> value
};

Chain chain(const std::string& path) {
    Chain c{kingen::model::build(kingen::spec::load(path)), {}, {}};
    const GiNaC::exmap values = kingen::model::parameter_values(c.model);
    c.runtime = kingen::model::to_runtime(c.model, values);
    for (const kingen::model::Parameter& p : c.model.parameters)
        c.parameters[p.name] = GiNaC::ex_to<GiNaC::numeric>(p.value.subs(values).evalf()).to_double();
    return c;
}

// Symbol values: the parameters, the joints at q, and more (R11 ..., angles).
MathmlEvaluator evaluator(const Chain& c, const Eigen::VectorXd& q, std::map<std::string, double> more = {}) {
    std::map<std::string, double> values = c.parameters;
    for (int i = 0; i < c.model.dof(); ++i) values[c.model.joints[i].name] = q[i];
    values.insert(more.begin(), more.end());
    return MathmlEvaluator(values);
}

double difference(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
    REQUIRE(a.rows() == b.rows());
    REQUIRE(a.cols() == b.cols());
    return (a - b).cwiseAbs().maxCoeff();
}

// The determinant kingen takes: of J when square, else of the rows of J_v that are not zero (at a random q, the
// rows not identically zero).
double determinant(const kingen::rt::Jacobian& J) {
    if (J.rows() == J.cols()) return J.determinant();
    std::vector<int> rows;
    for (int r = 0; r < 3; ++r)
        if (J.row(r).norm() > 0) rows.push_back(r);
    Eigen::MatrixXd block(rows.size(), J.cols());
    for (std::size_t i = 0; i < rows.size(); ++i) block.row(static_cast<Eigen::Index>(i)) = J.row(rows[i]);
    return block.determinant();
}

// Checks every formula of the report of `spec` at `samples` random configurations; returns how many of each kind.
std::map<std::string, int> check_report(const std::string& spec, int samples) {
    const TempDir dir;
    const Run run = run_kingen({"report", spec, "-o", dir / "report.html"});
    REQUIRE(run.exit_code == 0);
    const std::string html = read_file(dir / "report.html");
    const auto doc = parse_xml(html);
    const TiXmlElement& root = *doc->RootElement();
    REQUIRE(root.ValueStr() == "html");
    // Self-contained: no script, no external resource.
    CHECK(by_tag(root, "script").empty());
    CHECK(descendants(root, [](const TiXmlElement& e) { return e.Attribute("src") || e.Attribute("href"); }).empty());

    const Chain c = chain(spec);
    std::mt19937 rng(14);
    std::uniform_real_distribution<double> angle(-3.0, 3.0);
    std::map<std::string, int> kinds;
    const std::vector<const TiXmlElement*> formulas = by_tag(root, "math");
    REQUIRE(!formulas.empty());
    for (int s = 0; s < samples; ++s) {
        Eigen::VectorXd q(c.model.dof());
        for (int i = 0; i < q.size(); ++i) q[i] = angle(rng);
        const MathmlEvaluator eval = evaluator(c, q);
        for (const TiXmlElement* math : formulas) {
            const std::string kind = attribute(*math, "class");
            INFO("formula " << kind << " " << attribute(*math, "data-frame") << attribute(*math, "data-target")
                            << attribute(*math, "data-point") << attribute(*math, "data-component") << " at sample " << s);
            if (kind == "pose") {
                const int frame = c.runtime.frame_index(attribute(*math, "data-frame"));
                CHECK(difference(eval.formula(*math), kingen::rt::pose(c.runtime, q, frame)) < tolerance);
            } else if (kind == "position") {
                const int point = c.runtime.point_index(attribute(*math, "data-point"));
                CHECK(difference(eval.formula(*math), kingen::rt::position(c.runtime, q, point)) < tolerance);
            } else if (kind == "jacobian" || kind == "determinant") {
                const std::string target = attribute(*math, "data-target");
                const int frame = c.runtime.frame_index(target);
                const kingen::rt::Jacobian J = frame >= 0 ? kingen::rt::jacobian(c.runtime, q, frame)
                                                          : kingen::rt::point_jacobian(c.runtime, q, c.runtime.point_index(target));
                if (kind == "jacobian") CHECK(difference(eval.formula(*math), J) < tolerance);
                else CHECK(eval.formula(*math)(0, 0) == Approx(determinant(J)).margin(tolerance));
            } else if (kind == "inverse" || kind == "rotation") {
                const auto sequence = kingen::rt::euler_sequence(attribute(*math, "data-as"));
                REQUIRE(sequence);
                const Eigen::Matrix3d R = kingen::rt::pose(c.runtime, q, c.runtime.frame_index(attribute(*math, "data-frame"))).topLeftCorner<3, 3>();
                const Eigen::Vector3d angles = kingen::rt::euler_angles(R, *sequence).angles;
                std::map<std::string, double> more = {{"phi", angles[0]}, {"theta", angles[1]}, {"psi", angles[2]}};
                for (int i = 0; i < 3; ++i)
                    for (int j = 0; j < 3; ++j) more["R" + std::to_string(i + 1) + std::to_string(j + 1)] = R(i, j);
                const MathmlEvaluator with_rotation = evaluator(c, q, more);
                if (kind == "rotation") {
                    CHECK(difference(with_rotation.formula(*math), R) < tolerance);
                } else {
                    const std::string component = attribute(*math, "data-component");
                    const int index = component == "phi" ? 0 : component == "theta" ? 1 : 2;
                    CHECK(with_rotation.formula(*math)(0, 0) == Approx(angles[index]).margin(tolerance));
                }
            } else {
                continue;
            }
            ++kinds[kind];
        }
    }
    return kinds;
}

}  // namespace

TEST_CASE("report: the two-link arm's MathML round-trips against the runtime", "[cli][report]") {
    const std::map<std::string, int> kinds = check_report(specs + "/two_link_arm.yaml", 20);
    CHECK(kinds.at("pose") == 3 * 20);
    CHECK(kinds.at("position") == 2 * 20);
    CHECK(kinds.at("jacobian") == 3 * 20);  // tip, com1, com2
    CHECK(kinds.at("determinant") == 3 * 20);
}

TEST_CASE("report: the UR5's MathML round-trips against the runtime, Euler inversion included", "[cli][report]") {
    const std::map<std::string, int> kinds = check_report(specs + "/ur5.yaml", 10);
    CHECK(kinds.at("pose") == 6 * 10);
    CHECK(kinds.at("jacobian") == 10);
    CHECK(kinds.at("determinant") == 10);
    CHECK(kinds.at("rotation") == 10);
    CHECK(kinds.at("inverse") == 3 * 10);
}

TEST_CASE("report: the singular set of the two-link arm is sin(phi2) = 0", "[cli][report]") {
    const TempDir dir;
    REQUIRE(run_kingen({"report", specs + "/two_link_arm.yaml", "-o", dir / "report.html"}).exit_code == 0);
    const auto doc = parse_xml(read_file(dir / "report.html"));
    std::vector<const TiXmlElement*> tip_factors;
    for (const TiXmlElement* math : by_tag(*doc->RootElement(), "math"))
        if (attribute(*math, "class") == "singular-factor" && attribute(*math, "data-target") == "tip") tip_factors.push_back(math);
    REQUIRE(tip_factors.size() == 1);
    // "sin(φ2) = 0": the factor is the left-hand side.
    const std::vector<const TiXmlElement*> parts = kingen::test::children(*kingen::test::children(*tip_factors[0])[0]);
    REQUIRE(parts.size() == 3);
    const Chain c = chain(specs + "/two_link_arm.yaml");
    const Eigen::Vector2d q(0.4, 1.3);
    CHECK(evaluator(c, q)(*parts[0]) == Approx(std::sin(1.3)).margin(tolerance));
}

TEST_CASE("report -o report.tex writes the same as a LaTeX document", "[cli][report]") {
    const TempDir dir;
    REQUIRE(run_kingen({"report", specs + "/ur5.yaml", "-o", dir / "report.tex"}).exit_code == 0);
    const std::string tex = read_file(dir / "report.tex");
    CHECK_THAT(tex, Catch::StartsWith("\\documentclass") && Catch::EndsWith("\\end{document}\n"));
    CHECK_THAT(tex, Catch::Contains("H_{\\mathrm{world}}^{\\mathrm{tool0}} = \\begin{bmatrix}"));
    CHECK_THAT(tex, Catch::Contains("\\begin{tikzpicture}") && Catch::Contains("Generated kernels"));
    int depth = 0;  // braces balance, escaped ones aside
    for (std::size_t i = 0; i < tex.size(); ++i) {
        if (tex[i] == '\\') ++i;
        else if (tex[i] == '{') ++depth;
        else if (tex[i] == '}') CHECK(--depth >= 0);
    }
    CHECK(depth == 0);
}

TEST_CASE("report refuses an output that is neither .html nor .tex, and writes nothing", "[cli][report][errors]") {
    const TempDir dir;
    const Run run = run_kingen({"report", specs + "/ur5.yaml", "-o", dir / "report.pdf"});
    CHECK(run.exit_code == 1);
    CHECK_THAT(run.err, Catch::Contains("written as .html or .tex"));
    CHECK(std::filesystem::is_empty(dir.path()));
}
