#include "curve_marks.hpp"

namespace splinelab::ui {

void draw_curve_point(Canvas& canvas, glm::dvec2 at, const std::string& name, glm::dvec2 label_offset) {
    const Theme& th = canvas.theme();
    canvas.point(at, 5.0f * canvas.ui_scale(), th.marker, th.point_outline);
    canvas.label(at, name, th.marker, label_offset);
}

void draw_construction_levels(Canvas& canvas, const std::vector<std::vector<glm::dvec2>>& levels) {
    const Theme& th = canvas.theme();
    const float s = canvas.ui_scale();
    for (std::size_t k = 1; k < levels.size(); ++k) {
        const ImU32 c = th.series_color(static_cast<int>(k) - 1);
        canvas.polyline(levels[k], c, 1.5f * s);
        for (const auto& p : levels[k]) canvas.point(p, 3.5f * s, c, th.point_outline);
    }
}

}  // namespace splinelab::ui
