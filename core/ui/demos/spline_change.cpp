#include "spline_change.hpp"

#include <algorithm>
#include <cmath>

#include <imgui.h>

#include "i18n/translate.hpp"
#include "math/bounds.hpp"
#include "ui/demos/spline_curvature.hpp"

#include "ui/tessellate.hpp"
#include "ui/widgets.hpp"

namespace splinelab::ui {
namespace {

constexpr int kSamples = 24;  // per segment

}  // namespace

void SplineChange::take_baseline(const HermiteSpline<glm::dvec2>& spline) {
    clear();
    baseline_.resize(spline.segment_count());
    for (std::size_t i = 0; i < baseline_.size(); ++i) {
        const CubicHermite<glm::dvec2> seg = spline.segment(i);
        baseline_[i] = sample_curve([&](double t) { return seg.evaluate(t); }, 0.0, 1.0, kSamples);
    }
}

void SplineChange::measure(const HermiteSpline<glm::dvec2>& spline, const std::vector<glm::dvec2>& points,
                           double pixel) {
    if (baseline_.size() != spline.segment_count()) {
        change_.clear();
        return;
    }
    std::vector<double> raw(baseline_.size(), 0.0);
    double most = 0.0;
    for (std::size_t i = 0; i < baseline_.size(); ++i) {
        const CubicHermite<glm::dvec2> seg = spline.segment(i);
        for (int k = 0; k <= kSamples; ++k)
            raw[i] = std::max(raw[i], glm::length(seg.evaluate(double(k) / kSamples) - baseline_[i][std::size_t(k)]));
        most = std::max(most, raw[i]);
    }
    const Bounds<glm::dvec2> box = bounds_of(points);
    const double scale = std::max(1e-12, glm::length(box.max - box.min));
    change_.assign(raw.size(), 0.0f);
    changed_ = visibly_changed_ = 0;
    for (std::size_t i = 0; i < raw.size(); ++i) {
        if (raw[i] > 1e-9 * scale) ++changed_;
        if (raw[i] > pixel) ++visibly_changed_;
        if (most > 0 && raw[i] > 0)
            change_[i] = static_cast<float>(std::clamp(1.0 + std::log10(raw[i] / most) / 4.0, 0.0, 1.0));
    }
}

void SplineChange::clear() {
    baseline_.clear();
    change_.clear();
}

void change_summary(const SplineChange& change, bool dragging) {
    if (change.change().empty()) {
        fitting_text(i18n::tr("Drag a point to see which segments change."), true);
        return;
    }
    const std::size_t total = change.change().size();
    const i18n::Arg changed{"changed", change.changed()}, count{"count", total};
    const char* text =
        // TRANSLATORS: {changed} of the spline's {count} segments moved in the drag going on now.
        dragging ? i18n::trn("Dragging: {changed} of {count} segment changed",
                             "Dragging: {changed} of {count} segments changed", total)
                 // TRANSLATORS: {changed} of the spline's {count} segments moved in the last drag.
                 : i18n::trn("Last drag: {changed} of {count} segment changed",
                             "Last drag: {changed} of {count} segments changed", total);
    fitting_text(i18n::format(text, {changed, count}));
    const std::string visible =
        // TRANSLATORS: how many of the changed segments moved visibly on screen.
        i18n::format(i18n::tr("({count} by more than a pixel)"), {{"count", change.visibly_changed()}});
    fitting_text(visible, true);
}

void draw_spline_change(Canvas& canvas, const BuiltSpline& built, const SplineChange& change, bool dragging) {
    const Theme& th = canvas.theme();
    const float sc = canvas.ui_scale();
    if (!built.spline) return;
    if (dragging)
        for (const auto& seg : change.baseline()) canvas.polyline(seg, th.muted_text, 1.0f * sc);
    const std::vector<float>& k = change.change();
    if (k.size() != built.bezier.size()) {
        draw_spline_segments(canvas, built);
        return;
    }
    draw_spline_segments(canvas, built, [&](std::size_t i) {
        return SegmentStyle{mix(th.curve, th.series_color(0), k[i]), 2.5f + 4.0f * k[i]};
    });
    const std::string text =
        i18n::format(i18n::trn("{changed} of {count} segment changed", "{changed} of {count} segments changed", k.size()),
                     {{"changed", change.changed()}, {"count", k.size()}});
    const glm::dvec2 corner = canvas.view().viewport_origin() + glm::dvec2(12.0 * sc, 40.0 * sc + ImGui::GetFontSize());
    canvas.label(canvas.view().to_world(corner), text, th.series_color(0), {0, 0});
}

}  // namespace splinelab::ui
