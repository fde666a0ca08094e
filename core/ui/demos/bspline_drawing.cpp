#include "bspline_drawing.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <imgui.h>

#include "i18n/translate.hpp"
#include "math/bspline_refine.hpp"
#include "ui/handles.hpp"

namespace splinelab::ui {

using Curve = BSpline<glm::dvec2>;

std::vector<double> bezier_plan(const Curve& curve) {
    std::vector<double> breaks = curve.knots().interior_breakpoints();
    breaks.insert(breaks.begin(), curve.domain_begin());
    breaks.push_back(curve.domain_end());
    std::vector<double> plan;
    for (double b : breaks)
        for (int r = curve.knots().multiplicity(b); r < curve.degree(); ++r) plan.push_back(b);
    return plan;
}

void draw_bezier_conversion(Canvas& canvas, const Curve& curve, int step_count) {
    const Theme& th = canvas.theme();
    const float s = canvas.ui_scale();
    const auto plan = bezier_plan(curve);
    const auto step = static_cast<std::size_t>(std::clamp(step_count, 0, static_cast<int>(plan.size())));
    if (step == plan.size()) {
        // The end: each span's p+1 points are its Bezier polygon.
        const auto pieces = to_bezier_segments(curve);
        for (std::size_t k = 0; k < pieces.size(); ++k) {
            const ImU32 c = th.series_color(static_cast<int>(k));
            canvas.polyline(pieces[k].curve.control(), c, 2.0f * s);
            for (const auto& q : pieces[k].curve.control()) canvas.point(q, 3.5f * s, c, th.point_outline);
        }
        return;
    }
    Curve refined = curve;
    for (std::size_t k = 0; k < step; ++k)
        if (auto next = insert_knot(refined, plan[k])) refined = std::move(next).value();
    canvas.polyline(refined.control(), th.series_color(1), 2.0f * s);
    for (const auto& q : refined.control()) canvas.point(q, 3.5f * s, th.series_color(1), th.point_outline);
}

LocalityCount draw_locality(Canvas& canvas, const Curve& curve, const PiecewisePolynomial<glm::dvec2>& poly,
                            const PiecewisePolynomial<glm::dvec2>& base, const std::vector<SpanSamples>& spans,
                            const glm::dvec2* dragged) {
    const Theme& th = canvas.theme();
    const float s = canvas.ui_scale();
    if (base.piece_count() != poly.piece_count() || base.breaks() != poly.breaks()) return {};
    // How far each segment moved since the drag began.
    std::vector<double> change(poly.piece_count(), 0.0);
    double largest = 0.0;
    const double tiny = 1e-9 * (1.0 + glm::length(curve.control_bounds().max - curve.control_bounds().min));
    LocalityCount count{0, static_cast<int>(change.size())};
    for (std::size_t k = 0; k < change.size(); ++k) {
        const double b0 = poly.breaks()[k], b1 = poly.breaks()[k + 1];
        for (int j = 0; j <= 6; ++j) {
            const double x = b0 + (b1 - b0) * j / 6.0;
            change[k] = std::max(change[k], glm::length(poly.evaluate(x) - base.evaluate(x)));
        }
        largest = std::max(largest, change[k]);
        if (change[k] > tiny) ++count.changed;
    }
    for (const auto& sp : spans) {
        std::vector<glm::dvec2> before;
        for (std::size_t j = 0; j < sp.points.size(); ++j) {
            const double b0 = poly.breaks()[sp.piece], b1 = poly.breaks()[sp.piece + 1];
            before.push_back(base.evaluate(b0 + (b1 - b0) * double(j) / double(sp.points.size() - 1)));
        }
        canvas.dashed_polyline(before, th.muted_text, 1.0f * s, 4.0f * s);
        if (change[sp.piece] <= tiny) continue;
        const int alpha = 70 + static_cast<int>(150.0 * change[sp.piece] / largest);
        const ImU32 c = (th.marker & ~IM_COL32_A_MASK) | (static_cast<ImU32>(alpha) << IM_COL32_A_SHIFT);
        canvas.polyline(sp.points, c, 9.0f * s);
    }
    if (dragged) {
        const std::string text = i18n::format(
            i18n::trn("{changed} of {count} segment changed", "{changed} of {count} segments changed",
                      static_cast<unsigned long long>(count.total)),
            {{"changed", count.changed}, {"count", count.total}});
        canvas.label(*dragged, text, th.marker, {14, 28});
    }
    return count;
}

std::vector<glm::dvec2> long_curve(std::size_t n) {
    std::vector<glm::dvec2> pts;
    for (std::size_t i = 0; i < n; ++i) {
        const double s = double(i) / double(n - 1);
        pts.push_back({-4.0 + 8.0 * s, 1.5 * std::sin(40.0 * s) + 0.6 * std::sin(173.0 * s)});
    }
    return pts;
}

float crowded_point_radius(const Canvas& canvas, const std::vector<glm::dvec2>& points) {
    double len = 0;
    for (std::size_t i = 1; i < points.size(); ++i) len += glm::length(points[i] - points[i - 1]);
    const double spacing =
        len * canvas.view().pixels_per_unit() / double(std::max<std::size_t>(1, points.size() - 1));
    return std::clamp(static_cast<float>(0.3 * spacing), 1.0f * canvas.ui_scale(), canvas.handle_radius());
}

void draw_bspline_points(Canvas& canvas, const std::vector<glm::dvec2>& pts, const PointEditor& editor) {
    const Theme& th = canvas.theme();
    const glm::dvec2 v0 = canvas.view().viewport_origin(), v1 = v0 + canvas.view().viewport_size();
    const bool labels = pts.size() <= 60;
    const auto names = labels ? point_names(canvas.view(), pts) : std::vector<std::string>{};
    const float radius = crowded_point_radius(canvas, pts);
    const bool crowded = radius < 2.5f * canvas.ui_scale();
    for (std::size_t i = 0; i < pts.size(); ++i) {
        const glm::dvec2 sp = canvas.view().to_screen(pts[i]);
        if (sp.x < v0.x - 20 || sp.x > v1.x + 20 || sp.y < v0.y - 20 || sp.y > v1.y + 20) continue;
        const HandleState state = handle_state(editor, static_cast<int>(i));
        if (crowded && state == HandleState::idle) continue;  // zoom in to see them; they stay pickable
        const float r = (state != HandleState::idle ? 1.35f : 1.0f) * radius;
        canvas.point(pts[i], r, handle_fill(th, state), th.point_outline);
        if (labels && !names[i].empty()) point_label(canvas, pts[i], names[i], th.text, r);
    }
}

}  // namespace splinelab::ui
