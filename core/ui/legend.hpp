// A key in the canvas's lower-left corner on a translucent card, placed in
// screen space and drawn through the Canvas's world-coordinate helpers so SVG
// export records it.
#pragma once

#include <string>
#include <vector>

#include "canvas.hpp"

namespace splinelab::ui {

struct LegendRow {
    std::string text;
    ImU32 color;
    bool dot;  // a point swatch, else a line
};

// Draws nothing for no rows.
void draw_legend(Canvas& canvas, const std::vector<LegendRow>& rows);

}  // namespace splinelab::ui
