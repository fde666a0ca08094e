// A key on a translucent card in a corner of the canvas, placed in screen
// space and drawn through the Canvas's world-coordinate helpers so SVG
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

// Screen rectangles, top-left and size.
struct ScreenRect {
    glm::dvec2 min{0.0};
    glm::dvec2 size{0.0};
};

// The corner of `viewport` for a card of `size`, `margin` in from its edges,
// that overlaps the fewest of `keep_clear` (the handles and their labels):
// lower left, upper right, upper left, lower right, the first on a tie (the
// panel's collapse button sits in the upper left, an embed's compact
// language switch over the lower right). A legend over a control point hides
// the point it explains.
ScreenRect place_card(const ScreenRect& viewport, glm::dvec2 size, double margin,
                      const std::vector<ScreenRect>& keep_clear);

// Draws nothing for no rows. `handles` are the points (in world coordinates)
// the card keeps clear of, with their labels.
void draw_legend(Canvas& canvas, const std::vector<LegendRow>& rows, const std::vector<glm::dvec2>& handles = {});

}  // namespace splinelab::ui
