// Colours and sizes for lecture use: a light and a dark high-contrast theme,
// and a UI scale from 1x to 3x for projectors.
#pragma once

#include <array>
#include <cstddef>
#include <initializer_list>

#include <imgui.h>

namespace splinelab::ui {

struct Theme {
    bool dark = false;
    ImU32 background, grid, axis, text, muted_text;
    ImU32 curve, polygon, hull_fill, hull_edge;
    ImU32 point, point_outline, point_hover, point_active;
    ImU32 tangent, marker, notice_fill, notice_text;
    ImU32 focus_ring;  // the keyboard's selected point: unlike every other colour here
    // De Casteljau levels, basis functions, segments: distinguishable in both
    // themes and for the common colour-vision deficiencies (Okabe-Ito based).
    std::array<ImU32, 8> series;

    ImU32 series_color(int i) const { return series[static_cast<std::size_t>(i) % series.size()]; }
};

Theme make_theme(bool dark);

// The colour with its alpha scaled by `alpha` (clamped to 0..1).
ImU32 with_alpha(ImU32 c, float alpha);
// The i-th series colour among those not close to any of `avoid` (so a
// coloured segment never looks like the tangent arrows or the marker).
ImU32 series_colour_avoiding(const Theme& theme, std::size_t i, std::initializer_list<ImU32> avoid);

// Rebuilds ImGui's style for the theme at the given UI scale.
void apply_imgui_style(const Theme& theme, float ui_scale);

}  // namespace splinelab::ui
