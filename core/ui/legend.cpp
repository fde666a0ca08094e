#include "legend.hpp"

#include <algorithm>

namespace splinelab::ui {

void draw_legend(Canvas& canvas, const std::vector<LegendRow>& rows) {
    if (rows.empty()) return;
    const Theme& th = canvas.theme();
    const double s = canvas.ui_scale();
    const View2D& v = canvas.view();
    const double line = ImGui::GetTextLineHeightWithSpacing() + 2.0 * s;
    double width = 0.0;
    for (const auto& r : rows) width = std::max(width, double(ImGui::CalcTextSize(r.text.c_str()).x));
    const glm::dvec2 corner = v.viewport_origin() + glm::dvec2(10.0 * s, v.viewport_size().y - 10.0 * s);
    const glm::dvec2 size(width + 50.0 * s, line * double(rows.size()) + 8.0 * s);
    // Clockwise on screen, as ImGui's anti-aliased fill expects.
    canvas.filled_convex({v.to_world(corner), v.to_world(corner - glm::dvec2(0, size.y)),
                          v.to_world(corner + glm::dvec2(size.x, -size.y)), v.to_world(corner + glm::dvec2(size.x, 0))},
                         with_alpha(th.background, 0.85f));
    glm::dvec2 at = corner + glm::dvec2(8.0 * s, 4.0 * s - size.y + 0.5 * line);
    for (const auto& r : rows) {
        const glm::dvec2 a = v.to_world(at), b = v.to_world(at + glm::dvec2(22.0 * s, 0));
        if (r.dot) canvas.point(v.to_world(at + glm::dvec2(11.0 * s, 0)), 4.0f * canvas.ui_scale(), r.color, th.background);
        else canvas.polyline({a, b}, r.color, 3.0f * canvas.ui_scale());
        canvas.label(b, r.text, th.text, {6, ImGui::GetFontSize() * 0.5 / s});
        at.y += line;
    }
}

}  // namespace splinelab::ui
