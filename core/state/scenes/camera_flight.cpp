#include "camera_flight.hpp"

#include <algorithm>
#include <cmath>

#include "math/keyframe_motion.hpp"

namespace splinelab::state::camera {
namespace {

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

Result<Flight> Flight::build(const CameraPathScene& scene) {
    auto path = build_camera_path(scene);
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

double Flight::u_at(double t, FlightTiming timing) const {
    const double x = std::clamp(std::isnan(t) ? 0.0 : t, 0.0, 1.0);
    // A path of no length has no arc length to spread over time: uniform.
    if (timing == FlightTiming::Uniform || !(length_ > 0.0)) return x * path_.end();
    const double share = timing == FlightTiming::Ease ? anim::ease_in_out(x) : x;
    return table_->parameter_at(curve(), length_ * share);
}

std::vector<double> Flight::stations(std::size_t count) const {
    if (!(length_ > 0.0)) return {};
    return evenly_spaced_parameters(curve(), *table_, count);
}

}  // namespace splinelab::state::camera
