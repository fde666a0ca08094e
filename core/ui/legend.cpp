#include "legend.hpp"

#include <algorithm>
#include <array>

namespace splinelab::ui {
namespace {

bool overlaps(const ScreenRect& a, const ScreenRect& b) {
    return a.min.x < b.min.x + b.size.x && b.min.x < a.min.x + a.size.x && a.min.y < b.min.y + b.size.y &&
           b.min.y < a.min.y + a.size.y;
}

}  // namespace

ScreenRect place_card(const ScreenRect& viewport, glm::dvec2 size, double margin,
                      const std::vector<ScreenRect>& keep_clear) {
    const glm::dvec2 lo = viewport.min + glm::dvec2(margin);
    const glm::dvec2 hi = viewport.min + viewport.size - size - glm::dvec2(margin);
    const std::array<glm::dvec2, 4> corners = {glm::dvec2(lo.x, hi.y), glm::dvec2(hi.x, lo.y), lo, hi};
    ScreenRect best{corners[0], size};
    std::size_t fewest = keep_clear.size() + 1;
    for (const glm::dvec2& at : corners) {
        const ScreenRect card{at, size};
        const auto covered = std::size_t(
            std::count_if(keep_clear.begin(), keep_clear.end(), [&](const ScreenRect& r) { return overlaps(card, r); }));
        if (covered < fewest) {
            fewest = covered;
            best = card;
        }
        if (covered == 0) break;
    }
    return best;
}

void draw_legend(Canvas& canvas, const std::vector<LegendRow>& rows, const std::vector<glm::dvec2>& handles) {
    if (rows.empty()) return;
    const Theme& th = canvas.theme();
    const double s = canvas.ui_scale();
    const View2D& v = canvas.view();
    const double line = ImGui::GetTextLineHeightWithSpacing() + 2.0 * s;
    double width = 0.0;
    for (const auto& r : rows) width = std::max(width, double(ImGui::CalcTextSize(r.text.c_str()).x));
    // A handle's disc, and its label up and to the right of it ("P12").
    const double radius = double(canvas.handle_radius()) + 2.0 * s;
    const glm::dvec2 label(8.0 * s + double(ImGui::CalcTextSize("P00").x), 8.0 * s + double(ImGui::GetFontSize()));
    std::vector<ScreenRect> keep_clear;
    keep_clear.reserve(handles.size());
    for (const glm::dvec2& p : handles) {
        const glm::dvec2 at = v.to_screen(p);
        keep_clear.push_back({at - glm::dvec2(radius, radius + label.y), glm::dvec2(2.0 * radius + label.x, 2.0 * radius + label.y)});
    }
    const glm::dvec2 size(width + 50.0 * s, line * double(rows.size()) + 8.0 * s);
    const ScreenRect card = place_card({v.viewport_origin(), v.viewport_size()}, size, 10.0 * s, keep_clear);
    const glm::dvec2 top = card.min, bottom = card.min + glm::dvec2(0.0, size.y);
    // Clockwise on screen, as ImGui's anti-aliased fill expects.
    canvas.filled_convex({v.to_world(bottom), v.to_world(top), v.to_world(top + glm::dvec2(size.x, 0)),
                          v.to_world(bottom + glm::dvec2(size.x, 0))},
                         with_alpha(th.background, 0.85f));
    glm::dvec2 at = top + glm::dvec2(8.0 * s, 4.0 * s + 0.5 * line);
    for (const auto& r : rows) {
        const glm::dvec2 a = v.to_world(at), b = v.to_world(at + glm::dvec2(22.0 * s, 0));
        if (r.dot) canvas.point(v.to_world(at + glm::dvec2(11.0 * s, 0)), 4.0f * canvas.ui_scale(), r.color, th.background);
        else canvas.polyline({a, b}, r.color, 3.0f * canvas.ui_scale());
        canvas.label(b, r.text, th.text, {6, ImGui::GetFontSize() * 0.5 / s});
        at.y += line;
    }
}

}  // namespace splinelab::ui
