// Draws joint glyphs: circles about the axis are ellipses on the page, drawn as polylines.
#include "kingen/draw/joint_glyph.hpp"

#include <Eigen/Geometry>

#include <cmath>

namespace kingen::draw {
namespace {

constexpr double pi = 3.141592653589793;
const std::string glyph_colour = "#444444";
constexpr double radius = 11, half_axis = 18, head = 6;  // drawing units

// A filled arrowhead whose tip is at `tip`, pointing along `direction` (on the page).
void arrowhead(Canvas& canvas, const Vec2& tip, const Vec2& direction) {
    if (direction.norm() < 1e-9) return;
    const Vec2 d = direction.normalized(), n(-d.y(), d.x());
    canvas.polygon({tip, tip - head * d + 0.5 * head * n, tip - head * d - 0.5 * head * n}, glyph_colour);
}

// A unit vector perpendicular to the unit `axis`, the same for the same axis in every run.
Eigen::Vector3d perpendicular(const Eigen::Vector3d& axis) {
    const Eigen::Vector3d other = std::abs(axis.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
    return axis.cross(other).normalized();
}

}  // namespace

void joint_glyph(Canvas& canvas, const Layout& layout, const JointAxis& joint) {
    const bool revolute = joint.kind == rt::Motion::Kind::rotation;
    canvas.begin_group({{"class", revolute ? "joint revolute" : "joint prismatic"}});
    const Vec2 c = layout.at(joint.origin), a = layout.direction(joint.axis);
    const Pen thin{glyph_colour, 1, false};
    if (revolute) {
        canvas.line(c - half_axis * a, c + half_axis * a, thin);
        // u, w, axis right-handed: the arc runs from u towards w, the sense of a positive rotation.
        const Eigen::Vector3d u3 = perpendicular(joint.axis);
        const Vec2 u = layout.direction(u3), w = layout.direction(joint.axis.cross(u3));
        constexpr int segments = 28;
        constexpr double sweep = 1.6 * pi;
        std::vector<Vec2> arc;
        for (int i = 0; i <= segments; ++i) {
            const double t = sweep * i / segments;
            arc.push_back(c + radius * (std::cos(t) * u + std::sin(t) * w));
        }
        canvas.polyline(arc, {glyph_colour, 1.5, false});
        arrowhead(canvas, arc.back(), -std::sin(sweep) * u + std::cos(sweep) * w);
    } else if (a.norm() > 0.2) {
        const Vec2 from = c - half_axis * a, to = c + half_axis * a;
        canvas.line(from, to, {glyph_colour, 1.5, false});
        arrowhead(canvas, to, a);
        arrowhead(canvas, from, -a);
    } else {  // along the line of sight: an arrow seen head on (a dot, pointing at the viewer) or from behind (a cross)
        canvas.circle(c, 0.5 * radius, "", thin);
        const double r = 0.35 * radius;
        if (layout.toward_viewer(joint.axis) > 0) {
            canvas.circle(c, 1.5, glyph_colour);
        } else {
            canvas.line(c + Vec2(-r, -r), c + Vec2(r, r), thin);
            canvas.line(c + Vec2(-r, r), c + Vec2(r, -r), thin);
        }
    }
    canvas.end_group();
}

}  // namespace kingen::draw
