#include "spline_curvature.hpp"

#include <algorithm>
#include <cmath>

#include <imgui.h>

#include "i18n/translate.hpp"
#include "math/bounds.hpp"
#include "math/curvature.hpp"
#include "ui/function_plot.hpp"
#include "ui/result_table.hpp"
#include "ui/widgets.hpp"

namespace splinelab::ui {
namespace {

using P = glm::dvec2;

// Signed curvature of one segment at local t (curvature does not depend on
// the parameterisation, so the local derivatives serve).
double segment_curvature(const CubicHermite<P>& seg, double t) {
    return signed_curvature(seg.derivative(t), seg.second_derivative(t));
}

}  // namespace

ImU32 mix(ImU32 a, ImU32 b, float t) {
    const ImVec4 x = ImGui::ColorConvertU32ToFloat4(a), y = ImGui::ColorConvertU32ToFloat4(b);
    return ImGui::ColorConvertFloat4ToU32(
        {x.x + (y.x - x.x) * t, x.y + (y.y - x.y) * t, x.z + (y.z - x.z) * t, x.w + (y.w - x.w) * t});
}

void draw_curvature_comb(Canvas& canvas, const HermiteSpline<P>& spline, const std::vector<P>& points) {
    const Theme& th = canvas.theme();
    const float sc = canvas.ui_scale();
    const std::size_t segs = spline.segment_count();
    // Dense tips (curvature peaks are narrow), a tooth every third sample.
    const int per = static_cast<int>(std::clamp<std::size_t>(4000 / std::max<std::size_t>(segs, 1), 3, 48));
    double most = 0.0;
    std::vector<CombTooth> teeth;
    teeth.reserve(segs * std::size_t(per + 1));
    for (std::size_t i = 0; i < segs; ++i) {
        const CubicHermite<P> seg = spline.segment(i);
        for (int k = 0; k <= per; ++k) {
            const double t = double(k) / per;
            teeth.push_back(comb_tooth(seg.evaluate(t), seg.derivative(t), seg.second_derivative(t), 1.0));
            most = std::max(most, std::abs(teeth.back().curvature));
        }
    }
    if (!(most > 0) || !std::isfinite(most)) return;
    const Bounds<P> b = bounds_of(points);
    // Longest tooth: 15% of the figure. Teeth point away from the centre
    // of curvature (tip = foot − c κ n), so they do not cross the curve.
    const double scale = -0.15 * glm::length(b.max - b.min) / most;
    const ImU32 c = mix(th.series_color(1), th.background, 0.35f);
    std::vector<P> tips;
    tips.reserve(teeth.size());
    for (std::size_t i = 0; i < teeth.size(); ++i) {
        const P tip = teeth[i].foot + scale * teeth[i].curvature * teeth[i].normal;
        if (i % 3 == 0) canvas.polyline({teeth[i].foot, tip}, c, 1.0f * sc);
        tips.push_back(tip);
    }
    canvas.polyline(tips, th.series_color(1), 1.5f * sc);
}

void curvature_plot(const HermiteSpline<P>& spline, bool closed, int hot, const Theme& th, float sc) {
    const std::size_t segs = spline.segment_count();
    const auto& u = spline.params();
    const int per = static_cast<int>(std::clamp<std::size_t>(600 / std::max<std::size_t>(segs, 1), 2, 40));
    std::vector<std::vector<double>> k(segs);
    double most = 0.0, lo = 0.0, hi = 0.0, jump = 0.0;
    for (std::size_t i = 0; i < segs; ++i) {
        const CubicHermite<P> seg = spline.segment(i);
        k[i].resize(std::size_t(per) + 1);
        for (int j = 0; j <= per; ++j) {
            k[i][std::size_t(j)] = segment_curvature(seg, double(j) / per);
            const double kappa = k[i][std::size_t(j)];
            if (!std::isfinite(kappa)) continue;
            most = std::max(most, std::abs(kappa));
            lo = std::min(lo, kappa);
            hi = std::max(hi, kappa);
        }
        if (i > 0) jump = std::max(jump, std::abs(k[i].front() - k[i - 1].back()));
    }
    if (closed && segs > 1)
        jump = std::max(jump, std::abs(k.front().front() - k.back().back()));
    // The y range always holds 0, so the sign of κ reads off the plot.
    if (!(hi > lo)) hi = 1.0;
    const double margin = 0.08 * (hi - lo);
    lo -= margin;
    hi += margin;

    fitting_text(i18n::tr("Signed curvature κ(u); knots dotted"));
    const PlotArea area = reserve_plot_area(140.0f * sc, th, true);
    const ImVec2 p0 = area.p0, p1 = area.p1;
    const float width = area.width, height = area.height;
    ImDrawList* dl = area.draw_list;
    const float pad = 4 * sc;
    const double u0 = u.front(), u1 = u.back();
    const auto sx = [&](double x) { return p0.x + pad + float((x - u0) / (u1 - u0)) * (width - 2 * pad); };
    const auto sy = [&](double y) {
        return p1.y - pad - float((std::clamp(y, lo, hi) - lo) / (hi - lo)) * (height - 2 * pad);
    };
    dl->PushClipRect(p0, p1, true);
    dl->AddLine({p0.x, sy(0)}, {p1.x, sy(0)}, th.grid);
    for (std::size_t i = 0; i < u.size(); ++i) {
        const float x = sx(u[i]);
        const bool is_hot = hot >= 0 && (std::size_t(hot) == i ||
                                        (closed && hot == 0 && i + 1 == u.size()));
        const ImU32 c = is_hot ? th.marker : th.muted_text;
        for (float y = p0.y; y < p1.y; y += 6 * sc) dl->AddLine({x, y}, {x, std::min(y + 3 * sc, p1.y)}, c, sc);
    }
    std::vector<ImVec2> pts(std::size_t(per) + 1);
    for (std::size_t i = 0; i < segs; ++i) {
        for (int j = 0; j <= per; ++j) {
            const double x = u[i] + (u[i + 1] - u[i]) * j / per;
            const double y = k[i][std::size_t(j)];
            pts[std::size_t(j)] = {sx(x), sy(std::isfinite(y) ? y : 0.0)};
        }
        dl->AddPolyline(pts.data(), per + 1, th.series_color(1), ImDrawFlags_None, 2.0f * sc);
    }
    dl->PopClipRect();
    const std::string text = i18n::format(i18n::tr("|κ| ≤ {max}; largest jump at a knot: {jump}"),
                                          {{"max", format_cell(most, "%.3g")}, {"jump", format_cell(jump, "%.1e")}});
    fitting_text(text);
}

}  // namespace splinelab::ui
