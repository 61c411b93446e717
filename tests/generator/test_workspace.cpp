// kingen draw --workspace end to end: the two-link arm's map is its annulus |l1 - l2| <= r <= l1 + l2, no cell outside
// it and every sector of it covered; the map is the same text every run, and bad options fail.
#include "cli_runner.hpp"
#include "xml_support.hpp"

#include <catch2/catch.hpp>

#include <Eigen/Core>

#include <cmath>
#include <filesystem>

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
const std::string two_link_arm = specs + "/two_link_arm.yaml";
constexpr double l1 = 1.0, l2 = 0.8;  // specs/two_link_arm.yaml
constexpr double pi = 3.141592653589793;

}  // namespace

TEST_CASE("draw --workspace: the two-link arm reaches exactly its annulus, every sector of it", "[cli][draw][workspace]") {
    const TempDir dir;
    // Side view: y right, z up, the arm's plane.
    const Run run = run_kingen({"draw", two_link_arm, "--workspace", "--view", "side", "-o", dir / "ws.svg"});
    REQUIRE(run.exit_code == 0);
    const auto doc = parse_xml(read_file(dir / "ws.svg"));
    const TiXmlElement& svg = *doc->RootElement();

    const TiXmlElement& bar = *by_class(svg, "scale-bar").front();
    const TiXmlElement& bar_line = *children(bar, "line").front();
    const double scale = (line_end(bar_line) - line_start(bar_line)).norm() / number_attribute(bar, "data-length");
    const std::vector<const TiXmlElement*> cross = children(*by_class(svg, "origin").front(), "line");
    const Eigen::Vector2d centre = 0.5 * (line_start(*cross[0]) + line_end(*cross[0]));
    const double inner = std::abs(l1 - l2) * scale, outer = (l1 + l2) * scale;

    const TiXmlElement& map = *by_class(svg, "workspace").front();
    const double cell = number_attribute(map, "data-cell");
    constexpr int sectors = 16, rings = 2;
    std::vector<int> covered(sectors * rings, 0);
    int cells = 0;
    for (const TiXmlElement* rect : children(map, "rect")) {
        const double x = number_attribute(*rect, "x"), y = number_attribute(*rect, "y");
        const double width = number_attribute(*rect, "width");
        CHECK(number_attribute(*rect, "height") == cell);
        // A run of cells in one row, each of which holds samples: each must meet the annulus.
        for (double left = x; left < x + width - 1e-9; left += cell, ++cells) {
            const Eigen::Vector2d low(left, y), high(left + cell, y + cell);
            const Eigen::Vector2d nearest = centre.cwiseMax(low).cwiseMin(high);
            const Eigen::Vector2d farthest((centre.x() - low.x() > high.x() - centre.x()) ? low.x() : high.x(),
                                           (centre.y() - low.y() > high.y() - centre.y()) ? low.y() : high.y());
            CHECK((nearest - centre).norm() <= outer + 1e-9);
            CHECK((farthest - centre).norm() >= inner - 1e-9);
            const Eigen::Vector2d middle = 0.5 * (low + high) - centre;
            const double r = middle.norm();
            if (r < inner || r > outer) continue;
            const int ring = std::min(rings - 1, static_cast<int>((r - inner) / (outer - inner) * rings));
            const int sector = std::min(sectors - 1, static_cast<int>((std::atan2(middle.y(), middle.x()) + pi) / (2 * pi) * sectors));
            ++covered[ring * sectors + sector];
        }
    }
    CHECK(cells > 1000);
    for (int s = 0; s < sectors * rings; ++s) {
        INFO("ring " << s / sectors << ", sector " << s % sectors);
        CHECK(covered[s] > 0);
    }
}

TEST_CASE("draw --workspace is the same text every run and keeps to a few hundred kB", "[cli][draw][workspace]") {
    const TempDir dir;
    REQUIRE(run_kingen({"draw", specs + "/ur5.yaml", "--workspace", "-o", dir / "a.svg"}).exit_code == 0);
    REQUIRE(run_kingen({"draw", specs + "/ur5.yaml", "--workspace", "-o", dir / "b.svg"}).exit_code == 0);
    const std::string svg = read_file(dir / "a.svg");
    CHECK(svg == read_file(dir / "b.svg"));
    CHECK(svg.size() < 400000);
    CHECK(by_class(*parse_xml(svg)->RootElement(), "colour-bar").size() == 1);
}

TEST_CASE("draw --workspace refuses --q, a prismatic joint without limits and an unknown tool", "[cli][draw][workspace][errors]") {
    const TempDir dir;
    const Run with_q = run_kingen({"draw", two_link_arm, "--workspace", "--q", "0,0", "-o", dir / "a.svg"});
    CHECK(with_q.exit_code == 1);
    CHECK_THAT(with_q.err, Catch::Contains("takes no --q"));
    const Run crane = run_kingen({"draw", specs + "/tower_crane.yaml", "--workspace", "-o", dir / "a.svg"});
    CHECK(crane.exit_code == 1);
    CHECK_THAT(crane.err, Catch::Contains("prismatic joint 'l2' has none"));
    const Run tool = run_kingen({"draw", two_link_arm, "--workspace", "--tool", "elbow", "-o", dir / "a.svg"});
    CHECK(tool.exit_code == 1);
    CHECK_THAT(tool.err, Catch::Contains("'elbow'"));
    CHECK(std::filesystem::is_empty(dir.path()));
    // A point as the tool.
    CHECK(run_kingen({"draw", two_link_arm, "--workspace", "--tool", "com2", "--samples", "1000", "-o", dir / "a.svg"}).exit_code == 0);
}
