// A drawing as a list of shapes in page coordinates (x right, y down, in drawing units), in groups that carry
// attributes; svg_writer (and tikz_writer) turn it into text.
#pragma once

#include <Eigen/Core>

#include <string>
#include <utility>
#include <vector>

namespace kingen::draw {

using Vec2 = Eigen::Vector2d;

struct Pen {
    std::string colour = "#000000";
    double width = 1;
    bool dashed = false;
};

enum class Anchor { start, middle, end };

struct Shape {
    enum class Kind { line, polyline, polygon, circle, rect, text, begin_group, end_group };
    Kind kind = Kind::line;
    std::vector<Vec2> points;  // line: 2 ends; polyline, polygon: vertices; circle: centre; rect: corner, size; text: anchor
    double radius = 0;         // circle
    Pen pen;                   // outline (none for a filled shape without outline: width 0)
    std::string fill;          // polygon, circle, rect, text colour; empty: none
    std::string text;          // text
    double font_size = 12;
    Anchor anchor = Anchor::start;
    std::vector<std::pair<std::string, std::string>> attributes;  // begin_group: class, data-*, opacity
};

// A page coordinate or length as every writer prints it: at most 6 decimals, trailing zeros dropped, never "-0",
// so that drawings are the same text in every run and positions hold to 1e-6 drawing units.
std::string coordinate(double value);

class Canvas {
public:
    Canvas(double width, double height) : width_(width), height_(height) {}

    void line(const Vec2& a, const Vec2& b, const Pen& pen);
    void polyline(std::vector<Vec2> points, const Pen& pen);
    void polygon(std::vector<Vec2> points, const std::string& fill);
    void circle(const Vec2& centre, double radius, const std::string& fill, const Pen& outline = {"", 0, false});
    void rect(const Vec2& corner, const Vec2& size, const std::string& fill);
    void text(const Vec2& at, std::string text, double font_size, const std::string& colour = "#000000",
              Anchor anchor = Anchor::start);
    // Shapes until the matching end_group belong to a group with these attributes (name, value).
    void begin_group(std::vector<std::pair<std::string, std::string>> attributes);
    void end_group();

    double width() const { return width_; }
    double height() const { return height_; }
    const std::vector<Shape>& shapes() const { return shapes_; }

private:
    Shape& add(Shape::Kind kind, std::vector<Vec2> points);

    double width_, height_;
    std::vector<Shape> shapes_;
};

}  // namespace kingen::draw
