// Labels beside marks on the page, each moved down until it overlaps no label placed before it.
#pragma once

#include "kingen/draw/canvas.hpp"

#include <string>
#include <vector>

namespace kingen::draw {

class Labels {
public:
    explicit Labels(double font_size) : font_size_(font_size) {}

    // Writes `text` just right of and above `mark`, or lower where earlier labels are in the way.
    void place(Canvas& canvas, const Vec2& mark, const std::string& text, const std::string& colour = "#000000");

private:
    struct Box {
        Vec2 low, high;
    };
    double font_size_;
    std::vector<Box> placed_;
};

}  // namespace kingen::draw
