// Draws the scale bar.
#include "kingen/draw/scale_bar.hpp"

#include "kingen/symbolic/print_text.hpp"

namespace kingen::draw {

void scale_bar(Canvas& canvas, const Layout& layout, const Vec2& start, double longest) {
    const double metres = round_down(longest / layout.scale(), {1, 2, 5});
    const std::string length = symbolic::shortest(metres);
    const Vec2 end = start + Vec2(metres * layout.scale(), 0);
    const Pen pen{"#000000", 1.5, false};
    canvas.begin_group({{"class", "scale-bar"}, {"data-length", length}});
    canvas.line(start, end, pen);
    for (const Vec2& p : {start, end}) canvas.line(p - Vec2(0, 4), p + Vec2(0, 4), pen);
    canvas.text(0.5 * (start + end) - Vec2(0, 7), length + " m", 11, "#000000", Anchor::middle);
    canvas.end_group();
}

}  // namespace kingen::draw
