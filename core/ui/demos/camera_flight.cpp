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
    char buf[160];
    std::snprintf(buf, sizeof buf, "The camera flies through %zu keys (path length %.1f) by the %s rule, at u = %.2f.",
                  scene.points.size(), flight.length(), kModeNames[int(scene.orientation)], u);
    // Spoken numbers: a real minus sign, read as "minus".
    std::string text = std::string(buf) + " It looks towards " + spoken_point(p.forward) + " with up " + spoken_point(p.up) + ".";
    if (scene.orientation == OrientationMode::Frenet && !p.defined)
        text += " The path is straight here, so the Frenet frame is undefined and the world's up stands in.";
    if (scene.orientation == OrientationMode::EulerAngles && gimbal_margin(flight.path().euler_at(u)) < 0.2)
        text += " The pitch is near 90 degrees: gimbal lock, yaw and roll turn about almost the same axis.";
    return text;
}

ResultTable rules_table(const Flight& flight) {
    ResultTable t{"rules", "Each rule over the whole flight (degrees)",
                  {"Rule", "Turn in all", "Roll about the view", "Largest step", "Undefined"}, {}};
    for (int m = 0; m < kOrientationModeCount; ++m) {
        const ModeStats& s = flight.stats()[std::size_t(m)];
        t.rows.push_back({kModeNames[m], format_cell(s.total_turn * kDegrees, "%.0f"),
                          format_cell(s.roll * kDegrees, "%.0f"), format_cell(s.largest_step * kDegrees, "%.1f"),
                          std::to_string(s.undefined) + " of " + std::to_string(kMeasureSteps)});
    }
    return t;
}

void plot_turn_rates(const Flight& flight, double u, OrientationMode current, const Canvas& canvas) {
    PlotSpec spec;
    spec.title = "Turn rate |ω| along the path (degrees per segment)";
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
