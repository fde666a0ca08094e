// The camera-path scene's flight: its camera path timed like the keyframe
// demo (uniform, arc length or eased arc length, math/keyframe_motion.hpp),
// and measurements of every orientation rule along it: how far the camera
// turns, how much of that is roll about the view direction, and the largest
// turn in one step (a flip). What the camera-path demo's panel, table and
// description show (ui/demos/camera_flight.hpp).
#pragma once

#include <array>
#include <optional>
#include <vector>

#include "math/arc_length.hpp"
#include "math/camera_path.hpp"
#include "state/scenes/camera_path.hpp"

namespace splinelab::state::camera {

constexpr int kMeasureSteps = 400;

struct ModeStats {
    double total_turn = 0.0;    // radians: the sum of the turns between steps
    double roll = 0.0;          // radians: the part about the view direction, |·| summed
    double largest_step = 0.0;  // radians
    int undefined = 0;          // steps where the rule has no frame (Frenet on a straight part)
    std::vector<double> rate;   // radians per unit of u, one per step
};

class Flight {
public:
    static Result<Flight> build(const CameraPathScene& scene);

    const CameraPath& path() const { return path_; }
    double length() const { return length_; }
    // The path parameter at the fraction t of the flight's time.
    double u_at(double t, FlightTiming timing) const;
    // Parameters at `count` equal arc-length steps (for the frames along the path).
    std::vector<double> stations(std::size_t count) const;
    const std::array<ModeStats, kOrientationModeCount>& stats() const { return stats_; }

private:
    explicit Flight(CameraPath path) : path_(std::move(path)) {}
    auto curve() const {
        return function_curve([this](double u) { return path_.path().position(u); },
                              [this](double u) { return path_.path().evaluate(u).first; }, path_.begin(), path_.end());
    }

    CameraPath path_;
    std::optional<ArcLengthTable> table_;
    double length_ = 0.0;
    std::array<ModeStats, kOrientationModeCount> stats_;
};

}  // namespace splinelab::state::camera
