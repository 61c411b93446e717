// The shapes a drawing is made of, collected in order.
#include "kingen/draw/canvas.hpp"

#include <fmt/format.h>

namespace kingen::draw {

std::string coordinate(double value) {
    std::string s = fmt::format("{:.6f}", value);
    while (s.back() == '0') s.pop_back();
    if (s.back() == '.') s.pop_back();
    return s == "-0" ? "0" : s;
}

Shape& Canvas::add(Shape::Kind kind, std::vector<Vec2> points) {
    Shape& s = shapes_.emplace_back();
    s.kind = kind;
    s.points = std::move(points);
    return s;
}

void Canvas::line(const Vec2& a, const Vec2& b, const Pen& pen) { add(Shape::Kind::line, {a, b}).pen = pen; }

void Canvas::polyline(std::vector<Vec2> points, const Pen& pen) { add(Shape::Kind::polyline, std::move(points)).pen = pen; }

void Canvas::polygon(std::vector<Vec2> points, const std::string& fill) {
    Shape& s = add(Shape::Kind::polygon, std::move(points));
    s.pen.width = 0;
    s.fill = fill;
}

void Canvas::circle(const Vec2& centre, double radius, const std::string& fill, const Pen& outline) {
    Shape& s = add(Shape::Kind::circle, {centre});
    s.radius = radius;
    s.fill = fill;
    s.pen = outline;
}

void Canvas::rect(const Vec2& corner, const Vec2& size, const std::string& fill) {
    Shape& s = add(Shape::Kind::rect, {corner, size});
    s.pen.width = 0;
    s.fill = fill;
}

void Canvas::text(const Vec2& at, std::string text, double font_size, const std::string& colour, Anchor anchor) {
    Shape& s = add(Shape::Kind::text, {at});
    s.text = std::move(text);
    s.font_size = font_size;
    s.fill = colour;
    s.anchor = anchor;
}

void Canvas::begin_group(std::vector<std::pair<std::string, std::string>> attributes) {
    add(Shape::Kind::begin_group, {}).attributes = std::move(attributes);
}

void Canvas::end_group() { add(Shape::Kind::end_group, {}); }

}  // namespace kingen::draw
