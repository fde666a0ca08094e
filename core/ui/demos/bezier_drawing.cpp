#include "bezier_drawing.hpp"

#include <algorithm>

#include "i18n/translate.hpp"
#include "ui/curve_marks.hpp"
#include "ui/function_plot.hpp"

namespace splinelab::ui {

void bernstein_plot(const Canvas& canvas, std::string title, int n, double t, int highlight) {
    PlotSpec spec;
    spec.title = std::move(title);
    spec.function_count = n + 1;
    spec.marker = t;
    spec.highlight = highlight;
    function_plot(spec, [n](int i, double x) { return bernstein(n, i, x); }, canvas.theme(), canvas.ui_scale(),
                  150.0f * canvas.ui_scale());
}

void degenerate_curve_notice(Canvas& canvas, const std::vector<glm::dvec2>& points) {
    if (points.size() == 1)
        canvas.notice(i18n::tr("One control point: a Bezier curve of degree 0 is just that point. Double-click to add more."));
    else if (std::all_of(points.begin(), points.end(), [&](glm::dvec2 p) { return p == points[0]; }))
        canvas.notice(
            i18n::tr("All control points are in the same place, so the curve is a single point. Drag one away."));
}

void draw_bezier_figure(Canvas& canvas, const BezierCurve<glm::dvec2>& curve, double t, const std::string& label,
                    BezierFigure shown) {
    const Theme& th = canvas.theme();
    const float s = canvas.ui_scale();
    if (shown.construction) draw_construction_levels(canvas, curve.de_casteljau_levels(t));
    if (shown.split && t > 0.0 && t < 1.0) {
        // The halves' control points are the outer edges of the de Casteljau
        // triangle: drawn over the construction, they trace its two sides.
        const auto [left, right] = curve.split(t);
        const ImU32 cl = th.series_color(3), cr = th.series_color(5);
        for (const auto& [half, colour] : {std::pair{&left, cl}, std::pair{&right, cr}}) {
            canvas.polyline(half->control(), colour, 3.0f * s);
            for (const auto& p : half->control()) canvas.point(p, 4.0f * s, colour, th.point_outline);
        }
        canvas.label(left.control()[left.control().size() / 2], "[0, t]", cl, {-40, 14});
        canvas.label(right.control()[right.control().size() / 2], "[t, 1]", cr, {8, 14});
    }
    if (shown.tangent) {
        const glm::dvec2 p = curve.evaluate(t);
        // p'(t) spans the parameter interval: drawn at 1/n of its length it
        // matches the last de Casteljau segment.
        const glm::dvec2 d = curve.tangent(t) / std::max(1.0, double(curve.degree()));
        canvas.arrow(p, p + d, th.tangent, 2.5f * s);
        draw_curve_point(canvas, p, label, {8, -8});
    }
}

}  // namespace splinelab::ui
