#include "camera_flight.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "ui/description.hpp"
#include "ui/function_plot.hpp"

namespace splinelab::ui::camera {
namespace {

constexpr double kDegrees = 180.0 / 3.14159265358979323846;

}  // namespace

std::string describe_flight(const Flight& flight, const state::CameraPathScene& scene, double u) {
    const CameraPose p = flight.path().pose(u, scene.orientation);
    const std::size_t keys = scene.points.size();
    // TRANSLATORS: {count} keys (camera positions), {length} the path's length, {rule} an orientation rule's
    // name ("Frenet", "Slerp keys"...), {u} the spline parameter.
    std::string text = i18n::format(i18n::trn("The camera flies through {count} key (path length {length}) by the {rule} rule, at u = {u}.",
                                              "The camera flies through {count} keys (path length {length}) by the {rule} rule, at u = {u}.",
                                              keys),
                                    {{"count", keys}, {"length", format_cell(flight.length(), "%.1f")},
                                     {"rule", i18n::tr(kModeNames[int(scene.orientation)])}, {"u", format_cell(u, "%.2f")}});
    // Spoken numbers: a real minus sign, read as "minus".
    // TRANSLATORS: {forward} and {up} are points such as (0.71, −0.71, 0.00): the view direction and the camera's up.
    text += " " + i18n::format(i18n::tr("It looks towards {forward} with up {up}."),
                         {{"forward", spoken_point(p.forward)}, {"up", spoken_point(p.up)}});
    if (scene.orientation == OrientationMode::Frenet && !p.defined)
        text += " " + std::string(i18n::tr("The path is straight here, so the Frenet frame is undefined and the world's up stands in."));
    if (scene.orientation == OrientationMode::EulerAngles && gimbal_margin(flight.path().euler_at(u)) < 0.2)
        text += " " + std::string(i18n::tr("The pitch is near 90 degrees: gimbal lock, yaw and roll turn about almost the same axis."));
    return text;
}

ResultTable rules_table(const Flight& flight) {
    ResultTable t{"rules", i18n::tr("Each rule over the whole flight (degrees)"),
                  {i18n::trc("table column", "Rule"), i18n::trc("table column", "Turn in all"),
                   i18n::trc("table column", "Roll about the view"), i18n::trc("table column", "Largest step"),
                   i18n::trc("table column", "Undefined")},
                  {}};
    for (int m = 0; m < kOrientationModeCount; ++m) {
        const ModeStats& s = flight.stats()[std::size_t(m)];
        t.rows.push_back({i18n::tr(kModeNames[m]), format_cell(s.total_turn * kDegrees, "%.0f"),
                          format_cell(s.roll * kDegrees, "%.0f"), format_cell(s.largest_step * kDegrees, "%.1f"),
                          // TRANSLATORS: a table cell: at {count} of the {total} measured steps the rule had no frame.
                          i18n::format(i18n::tr("{count} of {total}"), {{"count", s.undefined}, {"total", kMeasureSteps}})});
    }
    return t;
}

void plot_turn_rates(const Flight& flight, double u, OrientationMode current, const Canvas& canvas) {
    PlotSpec spec;
    spec.title = i18n::tr("Turn rate |ω| along the path (degrees per segment)");
    spec.x_max = flight.path().end();
    spec.function_count = kOrientationModeCount;
    spec.samples = kMeasureSteps - 1;
    spec.marker = u;
    spec.highlight = int(current);
    spec.show_marker_values = false;
    // Scaled to the rules without a flip, so a Frenet flip (a spike, clipped) leaves the others readable.
    const double step = spec.x_max / kMeasureSteps;
    for (const ModeStats& s : flight.stats())
        if (s.largest_step < 0.5) spec.y_max = std::max(spec.y_max, 1.2 * kDegrees * s.largest_step / step);
    const auto& stats = flight.stats();
    function_plot(
        spec,
        [&](int m, double x) {
            const std::vector<double>& rate = stats[std::size_t(m)].rate;
            const std::size_t k = std::min(rate.size() - 1, std::size_t(std::max(0.0, x / step)));
            return std::min(rate[k] * kDegrees, spec.y_max);
        },
        canvas.theme(), canvas.ui_scale(), 120.0f * canvas.ui_scale());
}

}  // namespace splinelab::ui::camera
