#include "interpolating_spline.hpp"

#include <imgui.h>

#include "ui/tessellate.hpp"

namespace splinelab::ui {

BuiltSpline built_spline(Result<HermiteSpline2> spline) {
    BuiltSpline built{std::move(spline), {}};
    if (built.spline) built.bezier = built.spline->to_bezier_segments();
    return built;
}

void draw_spline_segments(Canvas& canvas, const BuiltSpline& built,
                          const std::function<SegmentStyle(std::size_t)>& style) {
    if (!built.spline) return;
    const float s = canvas.ui_scale();
    for (std::size_t i = 0; i < built.bezier.size(); ++i) {
        const CubicHermite<glm::dvec2> seg = built.spline->segment(i);
        const auto& b = built.bezier[i];
        const int n = samples_for_polygon(canvas.view(), {b.begin(), b.end()}, 3.0, 4, 2048);
        const SegmentStyle look = style ? style(i) : SegmentStyle{canvas.theme().curve, 2.5f};
        canvas.polyline(sample_curve([&](double t) { return seg.evaluate(t); }, 0.0, 1.0, n), look.colour,
                        look.width * s);
    }
}

void spline_summary(std::size_t points, const BuiltSpline& built) {
    if (!built.spline) return;
    ImGui::Text("%d points, %d segments", static_cast<int>(points), static_cast<int>(built.spline->segment_count()));
}

std::string no_curve_notice(const Error& error, const std::string& coincident, const char* noun) {
    if (error.code == ErrorCode::coincident_points) return coincident;
    return std::string("This configuration has no ") + noun + ": " + error.message + ".";
}

}  // namespace splinelab::ui
