// Writes each shape as one TikZ path; groups only structure the SVG and are left out.
#include "kingen/draw/tikz_writer.hpp"

#include "kingen/emit/tex_text.hpp"

#include <fmt/format.h>

#include <cstdlib>

namespace kingen::draw {
namespace {

// "#d62728" as xcolor's {rgb,255:red,214;green,39;blue,40}.
std::string colour(const std::string& hex) {
    const auto channel = [&](std::size_t at) { return std::strtol(hex.substr(at, 2).c_str(), nullptr, 16); };
    return fmt::format("{{rgb,255:red,{};green,{};blue,{}}}", channel(1), channel(3), channel(5));
}

std::string point(const Vec2& p) { return "(" + coordinate(p.x()) + "," + coordinate(p.y()) + ")"; }

std::string path(const std::vector<Vec2>& points, bool closed) {
    std::string s;
    for (const Vec2& p : points) s += (s.empty() ? "" : " -- ") + point(p);
    return closed ? s + " -- cycle" : s;
}

std::string pen(const Pen& p, double unit) {
    return fmt::format("draw={}, line width={}pt{}", colour(p.colour), coordinate(p.width * unit), p.dashed ? ", dashed" : "");
}

}  // namespace

std::string to_tikz(const Canvas& canvas, double width) {
    // Line widths and font sizes in points, at the scale the picture takes on a 345 pt text width (A4, 2.5 cm margins).
    const double unit = width * 345 / canvas.width();
    std::string out = fmt::format("\\begin{{tikzpicture}}[x={}\\linewidth, y=-{}\\linewidth]\n", coordinate(width / canvas.width()),
                                  coordinate(width / canvas.width()));
    for (const Shape& s : canvas.shapes()) {
        switch (s.kind) {
            case Shape::Kind::line:
            case Shape::Kind::polyline: out += "\\draw[" + pen(s.pen, unit) + "] " + path(s.points, false) + ";\n"; break;
            case Shape::Kind::polygon: out += "\\fill[fill=" + colour(s.fill) + "] " + path(s.points, true) + ";\n"; break;
            case Shape::Kind::circle: {
                const std::string options = (s.fill.empty() ? "" : "fill=" + colour(s.fill)) +
                                            (s.pen.width > 0 && !s.pen.colour.empty() ? std::string(s.fill.empty() ? "" : ", ") + pen(s.pen, unit) : "");
                out += "\\path[" + options + "] " + point(s.points[0]) + " circle[radius=" + coordinate(s.radius) + "];\n";
                break;
            }
            case Shape::Kind::rect:
                out += "\\fill[fill=" + colour(s.fill) + "] " + point(s.points[0]) + " rectangle " + point(s.points[0] + s.points[1]) + ";\n";
                break;
            case Shape::Kind::text: {
                const char* anchor = s.anchor == Anchor::middle ? "base" : s.anchor == Anchor::end ? "base east" : "base west";
                out += fmt::format("\\node[anchor={}, inner sep=0pt, text={}, font=\\fontsize{{{}}}{{{}}}\\selectfont] at {} {{{}}};\n", anchor,
                                   colour(s.fill), coordinate(s.font_size * unit), coordinate(1.2 * s.font_size * unit),
                                   point(s.points[0]), emit::tex_text(s.text));
                break;
            }
            case Shape::Kind::begin_group:
            case Shape::Kind::end_group: break;
        }
    }
    return out + "\\end{tikzpicture}\n";
}

}  // namespace kingen::draw
