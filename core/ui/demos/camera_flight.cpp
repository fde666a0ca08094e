#include "camera_flight.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "math/keyframe_motion.hpp"
#include "ui/description.hpp"
#include "ui/function_plot.hpp"

namespace splinelab::ui::camera {
namespace {

constexpr double kDegrees = 180.0 / 3.14159265358979323846;

Frame view_frame(const CameraPose& p) { return {p.forward, p.up, p.right, p.defined}; }

ModeStats measure(const CameraPath& path, OrientationMode mode) {
    ModeStats s;
    const double du = path.end() / kMeasureSteps;
    CameraPose before = path.pose(0.0, mode);
    for (int k = 1; k <= kMeasureSteps; ++k) {
        const CameraPose after = path.pose(k * du, mode);
        const double turn = rotation_angle_between(before.orientation, after.orientation);
        s.total_turn += turn;
        s.roll += std::abs(twist_about_tangent(view_frame(before), view_frame(after)));
        s.largest_step = std::max(s.largest_step, turn);
        s.undefined += after.defined ? 0 : 1;
        s.rate.push_back(turn / du);
        before = after;
    }
    return s;
}

}  // namespace

Result<Flight> Flight::build(const state::CameraPathScene& scene) {
    auto path = state::build_camera_path(scene);
    if (!path) return path.failure();
    Flight f(std::move(path).value());
    std::vector<double> knots;
    for (std::size_t i = 0; i <= f.path_.segments(); ++i) knots.push_back(double(i));
    auto table = ArcLengthTable::build(f.curve(), knots, 4, 1e-10);
    if (!table) return table.failure();
    f.length_ = table->total_length();
    f.table_ = std::move(table).value();
    for (int m = 0; m < kOrientationModeCount; ++m) f.stats_[std::size_t(m)] = measure(f.path_, OrientationMode(m));
    return f;
}

double Flight::u_at(double t, state::FlightTiming timing) const {
    const double x = std::clamp(std::isnan(t) ? 0.0 : t, 0.0, 1.0);
    // A path of no length has no arc length to spread over time: uniform.
    if (timing == state::FlightTiming::Uniform || !(length_ > 0.0)) return x * path_.end();
    const double share = timing == state::FlightTiming::Ease ? anim::ease_in_out(x) : x;
    return table_->parameter_at(curve(), length_ * share);
}

std::vector<double> Flight::stations(std::size_t count) const {
    if (!(length_ > 0.0)) return {};
    return evenly_spaced_parameters(curve(), *table_, count);
}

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
