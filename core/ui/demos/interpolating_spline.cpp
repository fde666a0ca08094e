#include "interpolating_spline.hpp"

#include <string_view>

#include <imgui.h>

#include "i18n/error_text.hpp"
#include "i18n/translate.hpp"
#include "ui/tessellate.hpp"
#include "ui/widgets.hpp"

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
    const std::size_t segments = built.spline->segment_count();
    // TRANSLATORS: a spline through {points} points (always two or more) made of {count} cubic segments.
    const char* text = i18n::trn("{points} points, {count} segment", "{points} points, {count} segments", segments);
    const std::string summary = i18n::format(text, {{"points", points}, {"count", segments}});
    fitting_text(summary);
}

std::string no_curve_notice(const Error& error, const std::string& coincident, const char* noun) {
    if (error.code == ErrorCode::coincident_points) return coincident;
    const std::string reason = i18n::error_text(error);
    if (std::string_view(noun) == "spline")
        return i18n::format(i18n::tr("This configuration has no spline: {reason}."), {{"reason", reason}});
    return i18n::format(i18n::tr("This configuration has no curve: {reason}."), {{"reason", reason}});
}

std::string build_failure_notice(const Error& error, const char* sentence) {
    if (error.code == ErrorCode::too_few_points) return i18n::error_text(error);
    return i18n::format(i18n::tr(sentence), {{"reason", i18n::error_text(error)}});
}

}  // namespace splinelab::ui
