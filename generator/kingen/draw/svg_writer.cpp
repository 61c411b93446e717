// Writes each shape as one SVG element, groups as <g> with their attributes.
#include "kingen/draw/svg_writer.hpp"

#include "kingen/emit/xml_text.hpp"

#include <fmt/format.h>

namespace kingen::draw {
namespace {

using emit::xml_text;

std::string points(const std::vector<Vec2>& ps) {
    std::string s;
    for (const Vec2& p : ps) s += (s.empty() ? "" : " ") + coordinate(p.x()) + "," + coordinate(p.y());
    return s;
}

std::string stroke(const Pen& pen) {
    if (pen.width <= 0 || pen.colour.empty()) return "";
    return fmt::format(R"( stroke="{}" stroke-width="{}"{})", pen.colour, coordinate(pen.width),
                       pen.dashed ? R"( stroke-dasharray="6 4")" : "");
}

std::string fill(const std::string& colour) { return fmt::format(R"( fill="{}")", colour.empty() ? "none" : colour); }

const char* anchor(Anchor a) {
    switch (a) {
        case Anchor::middle: return "middle";
        case Anchor::end: return "end";
        case Anchor::start: break;
    }
    return "start";
}

std::string element(const Shape& s) {
    const auto x = [&](std::size_t i) { return coordinate(s.points[i].x()); };
    const auto y = [&](std::size_t i) { return coordinate(s.points[i].y()); };
    switch (s.kind) {
        case Shape::Kind::line:
            return fmt::format(R"(<line x1="{}" y1="{}" x2="{}" y2="{}"{} stroke-linecap="round"/>)", x(0), y(0), x(1), y(1),
                               stroke(s.pen));
        case Shape::Kind::polyline:
            return fmt::format(R"(<polyline points="{}" fill="none"{} stroke-linejoin="round"/>)", points(s.points), stroke(s.pen));
        case Shape::Kind::polygon: return fmt::format(R"(<polygon points="{}"{}/>)", points(s.points), fill(s.fill));
        case Shape::Kind::circle:
            return fmt::format(R"(<circle cx="{}" cy="{}" r="{}"{}{}/>)", x(0), y(0), coordinate(s.radius), fill(s.fill),
                               stroke(s.pen));
        case Shape::Kind::rect:
            return fmt::format(R"(<rect x="{}" y="{}" width="{}" height="{}"{}/>)", x(0), y(0), x(1), y(1), fill(s.fill));
        case Shape::Kind::text:
            return fmt::format(R"(<text x="{}" y="{}" font-size="{}" text-anchor="{}"{}>{}</text>)", x(0), y(0),
                               coordinate(s.font_size), anchor(s.anchor), fill(s.fill), xml_text(s.text));
        case Shape::Kind::begin_group: {
            std::string g = "<g";
            for (const auto& [name, value] : s.attributes) g += fmt::format(R"( {}="{}")", name, xml_text(value));
            return g + ">";
        }
        case Shape::Kind::end_group: break;
    }
    return "</g>";
}

}  // namespace

std::string to_svg(const Canvas& canvas, const std::string& title) {
    const std::string w = coordinate(canvas.width()), h = coordinate(canvas.height());
    std::string out = fmt::format(R"(<svg xmlns="http://www.w3.org/2000/svg" width="{}" height="{}" viewBox="0 0 {} {}" )"
                                  R"(font-family="sans-serif">)" "\n",
                                  w, h, w, h);
    out += "<title>" + xml_text(title) + "</title>\n";
    out += fmt::format(R"(<rect x="0" y="0" width="{}" height="{}" fill="#ffffff"/>)" "\n", w, h);
    for (const Shape& s : canvas.shapes()) out += element(s) + "\n";
    return out + "</svg>\n";
}

}  // namespace kingen::draw
