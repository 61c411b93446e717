// Label placement: first free slot below the preferred one, by an estimate of the text's size.
#include "kingen/draw/labels.hpp"

namespace kingen::draw {

void Labels::place(Canvas& canvas, const Vec2& mark, const std::string& text, const std::string& colour) {
    const double width = 0.6 * font_size_ * static_cast<double>(text.size()), height = 1.2 * font_size_;
    Vec2 at = mark + Vec2(6, -6);  // the text's baseline start
    const auto overlaps = [&](const Box& b) {
        return at.x() < b.high.x() && b.low.x() < at.x() + width && at.y() - height < b.high.y() && b.low.y() < at.y();
    };
    for (bool moved = true; moved;) {
        moved = false;
        for (const Box& b : placed_)
            if (overlaps(b)) {
                at.y() = b.high.y() + height + 1;  // a unit apart, so that rounding cannot keep them overlapping
                moved = true;
            }
    }
    placed_.push_back({at - Vec2(0, height), at + Vec2(width, 0)});
    canvas.text(at, text, font_size_, colour);
}

}  // namespace kingen::draw
