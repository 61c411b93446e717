// kingen draw end to end: the SVG parses as XML, has one triad per frame and configuration, each at the runtime's
// position projected on the view (to 1e-6 drawing units) with its axes pointing the frame's way; overlays, views,
// URDF input, determinism and bad input.
#include "cli_runner.hpp"
#include "xml_support.hpp"

#include "kingen/model/build.hpp"
#include "kingen/model/to_runtime.hpp"
#include "kingen/spec/load.hpp"
#include "kingen/urdf/read.hpp"

#include <kingen/rt/data.hpp>
#include <kingen/rt/forward_kinematics.hpp>

#include <catch2/catch.hpp>

#include <filesystem>
#include <map>
#include <random>

namespace {

using kingen::test::by_class;
using kingen::test::children;
using kingen::test::line_end;
using kingen::test::line_start;
using kingen::test::number_attribute;
using kingen::test::parse_xml;
using kingen::test::read_file;
using kingen::test::Run;
using kingen::test::run_kingen;
using kingen::test::TempDir;

const std::string specs = KINGEN_SPECS_DIR;
constexpr double tolerance = 1e-6;  // drawing units
constexpr double triad_length = 28;

// The views as the documentation states them: the page's right and up in world coordinates.
struct ViewAxes {
    Eigen::Vector3d right, up;
};
const std::map<std::string, ViewAxes> views = {
    {"front", {Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(0, 0, 1)}},
    {"side", {Eigen::Vector3d(0, 1, 0), Eigen::Vector3d(0, 0, 1)}},
    {"top", {Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(0, 1, 0)}},
    {"iso", {Eigen::Vector3d(-1, 1, 0).normalized(), Eigen::Vector3d(-1, -1, 2).normalized()}},
};

std::string joined(const Eigen::VectorXd& q) {
    std::string s;
    for (Eigen::Index i = 0; i < q.size(); ++i) s += (i ? "," : "") + fmt::format("{}", q[i]);
    return s;
}

kingen::model::Model model_of(const std::string& path) {
    return kingen::model::build(kingen::urdf::is_urdf(path) ? kingen::urdf::load(path, {}) : kingen::spec::load(path));
}

// Draws `path` at the configurations (none: kingen's default, q = 0) in `view` and checks every triad against the
// runtime.
void check_drawing(const std::string& path, std::vector<Eigen::VectorXd> qs, const std::string& view) {
    INFO(path << ", view " << view);
    const TempDir dir;
    std::vector<std::string> arguments = {"draw", path, "--view", view, "-o", dir / "chain.svg"};
    for (const Eigen::VectorXd& q : qs) arguments.insert(arguments.end(), {"--q", joined(q)});
    const kingen::model::Model m = model_of(path);
    if (qs.empty()) qs.push_back(Eigen::VectorXd::Zero(m.dof()));
    const Run run = run_kingen(arguments);
    REQUIRE(run.exit_code == 0);
    const auto doc = parse_xml(read_file(dir / "chain.svg"));
    const TiXmlElement& svg = *doc->RootElement();
    REQUIRE(svg.ValueStr() == "svg");
    CHECK(by_class(svg, "view").front()->Attribute("data-view") == view);

    const kingen::rt::Model runtime = kingen::model::to_runtime(m, kingen::model::parameter_values(m));
    const std::vector<const TiXmlElement*> triads = by_class(svg, "triad");
    REQUIRE(triads.size() == runtime.frames.size() * qs.size());
    REQUIRE(by_class(svg, "configuration").size() == qs.size());

    // The scale from the scale bar, the page's world origin from the world triad; then every triad must sit at
    // origin + scale * (right·p, -up·p).
    const TiXmlElement& bar = *by_class(svg, "scale-bar").front();
    const TiXmlElement& bar_line = *children(bar, "line").front();
    const double scale = (line_end(bar_line) - line_start(bar_line)).norm() / number_attribute(bar, "data-length");
    const TiXmlElement* world = nullptr;
    for (const TiXmlElement* t : triads)
        if (t->Attribute("data-frame") == std::string("world") && t->Attribute("data-configuration") == std::string("0")) world = t;
    REQUIRE(world != nullptr);
    const Eigen::Vector2d origin = line_start(*children(*world, "line").front());
    const ViewAxes& axes = views.at(view);
    const auto project = [&](const Eigen::Vector3d& v) { return Eigen::Vector2d(axes.right.dot(v), -axes.up.dot(v)); };

    for (std::size_t k = 0; k < qs.size(); ++k) {
        kingen::rt::Data data(runtime);
        kingen::rt::forward_kinematics_checked(runtime, data, qs[k]);
        for (std::size_t f = 0; f < runtime.frames.size(); ++f) {
            const std::string& frame = runtime.frames[f].name;
            INFO("configuration " << k << ", frame " << frame);
            std::vector<const TiXmlElement*> mine;
            for (const TiXmlElement* t : triads)
                if (t->Attribute("data-frame") == frame && t->Attribute("data-configuration") == std::to_string(k)) mine.push_back(t);
            REQUIRE(mine.size() == 1);
            const std::vector<const TiXmlElement*> lines = children(*mine.front(), "line");
            REQUIRE(lines.size() == 3);
            const Eigen::Vector2d expected = origin + scale * project(data.poses[f].block<3, 1>(0, 3));
            const std::array<const char*, 3> colours = {"#d62728", "#2ca02c", "#1f77b4"};  // x red, y green, z blue
            for (int a = 0; a < 3; ++a) {
                CHECK((line_start(*lines[a]) - expected).norm() < tolerance);
                const Eigen::Vector2d axis = triad_length * project(data.poses[f].block<3, 1>(0, a));
                CHECK((line_end(*lines[a]) - (expected + axis)).norm() < tolerance);
                CHECK(lines[a]->Attribute("stroke") == std::string(colours[a]));
            }
        }
    }
}

std::vector<Eigen::VectorXd> random_configurations(int dof, int count, std::mt19937& rng) {
    std::uniform_real_distribution<double> angle(-2.0, 2.0);
    std::vector<Eigen::VectorXd> qs;
    for (int k = 0; k < count; ++k) {
        Eigen::VectorXd q(dof);
        for (int i = 0; i < dof; ++i) q[i] = angle(rng);
        qs.push_back(q);
    }
    return qs;
}

std::vector<std::string> all_specs() {
    std::vector<std::string> out;
    for (const auto& entry : std::filesystem::directory_iterator(specs))
        if (entry.path().extension() == ".yaml") out.push_back(entry.path().string());
    std::sort(out.begin(), out.end());
    return out;
}

}  // namespace

TEST_CASE("draw: every spec's triads sit at the runtime's frames, at q = 0 and overlaid at two random q", "[cli][draw]") {
    std::mt19937 rng(14);
    for (const std::string& spec : all_specs()) {
        const int dof = model_of(spec).dof();
        check_drawing(spec, {}, "iso");
        check_drawing(spec, random_configurations(dof, 2, rng), "iso");
    }
}

TEST_CASE("draw: each view projects along its own axes", "[cli][draw]") {
    std::mt19937 rng(15);
    for (const std::string& view : {"front", "side", "top", "iso"}) {
        check_drawing(specs + "/ur5.yaml", random_configurations(6, 3, rng), view);
        check_drawing(specs + "/tower_crane.yaml", random_configurations(5, 1, rng), view);
    }
}

TEST_CASE("draw reads a URDF like every subcommand", "[cli][draw][urdf]") {
    std::mt19937 rng(16);
    const std::string ur5 = std::string(KINGEN_TEST_DATA_DIR) + "/robots/ur5.urdf";
    check_drawing(ur5, random_configurations(6, 1, rng), "front");
}

TEST_CASE("draw: joints, points and loop closures are drawn; the output is the same text every run", "[cli][draw]") {
    const TempDir dir;
    const std::string five_bar = specs + "/five_bar.yaml";
    REQUIRE(run_kingen({"draw", five_bar, "--q=0.3,2.1,1,-1", "-o", dir / "a.svg"}).exit_code == 0);
    REQUIRE(run_kingen({"draw", five_bar, "--q=0.3,2.1,1,-1", "-o", dir / "b.svg"}).exit_code == 0);
    const std::string svg = read_file(dir / "a.svg");
    CHECK(svg == read_file(dir / "b.svg"));
    const auto doc = parse_xml(svg);
    const TiXmlElement& root = *doc->RootElement();
    CHECK(by_class(root, "joint").size() == 4);
    CHECK(by_class(root, "revolute").size() == 4);
    CHECK(by_class(root, "point").size() == 2);
    const std::vector<const TiXmlElement*> closures = by_class(root, "closure");
    REQUIRE(closures.size() == 1);
    CHECK(children(*closures.front(), "line").front()->Attribute("stroke-dasharray") != nullptr);

    REQUIRE(run_kingen({"draw", specs + "/tower_crane.yaml", "-o", dir / "crane.svg"}).exit_code == 0);
    const auto crane = parse_xml(read_file(dir / "crane.svg"));
    CHECK(by_class(*crane->RootElement(), "prismatic").size() == 2);
    CHECK(by_class(*crane->RootElement(), "revolute").size() == 3);
}

TEST_CASE("draw: a wrong number of joint values or an unknown view fails and writes nothing", "[cli][draw][errors]") {
    const TempDir dir;
    const Run short_q = run_kingen({"draw", specs + "/ur5.yaml", "--q=0,0", "-o", dir / "a.svg"});
    CHECK(short_q.exit_code == 1);
    CHECK_THAT(short_q.err, Catch::Contains("chain 'ur5' has 6 joints, --q gave 2 values"));
    const Run view = run_kingen({"draw", specs + "/ur5.yaml", "--view", "back", "-o", dir / "a.svg"});
    CHECK(view.exit_code != 0);
    CHECK_THAT(view.err, Catch::Contains("--view"));
    CHECK(run_kingen({"draw", specs + "/ur5.yaml"}).exit_code != 0);  // -o is required
    CHECK(std::filesystem::is_empty(dir.path()));
}
