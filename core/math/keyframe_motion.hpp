// Keyframe motion for the animation demo: a path through the keys (where the
// particle goes) and a timing curve u(t) (when it gets there).
//
//   position(t) = p(u(t)),  u in [0, n] for n segments, t in [0, T]
//   uniform:     u(t) = n t / T                      (equal time per segment)
//   arc length:  u(t) = s⁻¹(L t / T)                 (constant speed L / T)
//   ease:        u(t) = s⁻¹(L e(t / T)), e(x) = (1 − cos πx) / 2
//   key times:   u(t) = i + (t − tᵢ) / (tᵢ₊₁ − tᵢ) on [tᵢ, tᵢ₊₁]  (each key
//                has its own time; linear in between, at rest outside [t₀, tₙ])
// with s(u) the arc length of the path up to u and L its total length.
//
// Velocity and acceleration are exact, by the chain rule through the timing:
//   v = p'(u) u̇,  a = p''(u) u̇² + p'(u) ü.
// Where the path has a corner (linear interpolation) the velocity jumps and
// the acceleration is an impulse there, which no plot can draw; central
// finite differences (sample_at, as a student would measure frame by frame)
// turn it into a spike of height |Δv| / h that grows without bound as h → 0.
#pragma once

#include <optional>
#include <vector>

#include <glm/glm.hpp>

#include "math/arc_length.hpp"
#include "math/continuity.hpp"
#include "math/piecewise_curve.hpp"
#include "math/result.hpp"

namespace splinelab::anim {

enum class Interpolation { Linear, CatmullRom, Natural };
enum class Timing { Uniform, ArcLength, Ease, KeyTimes };

// Sinusoidal ease-in/ease-out on [0, 1] (clamped), and its inverse.
double ease_in_out(double x);
double inverse_ease_in_out(double y);

struct MotionSample {
    double time = 0.0;
    double u = 0.0;  // path parameter at this time
    glm::dvec2 position{0.0};
    glm::dvec2 velocity{0.0};
    glm::dvec2 acceleration{0.0};
};

// The path through the keys, uniformly parameterised (one unit of u per
// segment) for every interpolation: Catmull-Rom with reflected end points,
// natural cubic with p'' = 0 at the ends. Needs >= 2 finite keys.
Result<PiecewiseCurve<glm::dvec2>> keyframe_path(const std::vector<glm::dvec2>& keys, Interpolation interpolation);

class KeyframeMotion {
public:
    // The keyframe_path, timed over a duration > 0. Its uniform
    // parameterisation makes "uniform" timing mean the same for all three.
    // Timing::KeyTimes takes `key_times`: one per key, strictly increasing,
    // within [0, duration] (the state reader also keeps them apart).
    static Result<KeyframeMotion> build(const std::vector<glm::dvec2>& keys, Interpolation interpolation,
                                        Timing timing, double duration, std::vector<double> key_times = {});

    const PiecewiseCurve<glm::dvec2>& path() const { return path_; }
    double duration() const { return duration_; }
    std::size_t segments() const { return path_.piece_count(); }
    double length() const { return length_; }
    // The timing in use: a path of zero length has no arc length to spread
    // over time, so it moves (stands still) with uniform timing.
    Timing timing() const { return timing_; }

    double parameter_at(double time) const;  // time clamped to [0, T]
    glm::dvec2 position(double time) const { return path_.position(parameter_at(time)); }
    // When the particle passes key i (0 .. segments()).
    double key_time(std::size_t i) const;

    // The exact velocity and acceleration at `time` (clamped to [0, T]).
    MotionSample exact_at(double time) const;
    // The one-sided exact motion at key i (1 .. segments() - 1): the side
    // of the segment before it, or after it.
    MotionSample at_key(std::size_t i, bool after) const;
    // Central differences with step h around `time`; near the ends the
    // stencil moves inside [0, T]. Needs 0 < h <= T / 2.
    MotionSample sample_at(double time, double h) const;

private:
    struct PathCurve;  // the path as an arc_length.hpp curve
    KeyframeMotion(PiecewiseCurve<glm::dvec2> path, double duration) : path_(std::move(path)), duration_(duration) {}
    // The chain rule at `time`, from the path's derivatives d at u(time);
    // with key times, u̇ is that of `segment`'s time interval.
    MotionSample chain_rule(double time, double u, const JointSide<glm::dvec2>& d, std::size_t segment) const;
    // Key times: the segment whose interval holds `time` (the last one at
    // its end), or segments() before the first key's time or after the last.
    std::size_t keyed_segment(double time) const;

    PiecewiseCurve<glm::dvec2> path_;
    double duration_;
    Timing timing_ = Timing::Uniform;
    double length_ = 0.0;
    std::optional<ArcLengthTable> table_;
    std::vector<double> key_times_;  // Timing::KeyTimes only
    int subdivisions_ = 4;  // arc-length pieces per segment
};

// The exact motion at count+1 equal time steps t_k = k T / count (step
// h = T / count), with the plot ranges the demo needs.
struct MotionTable {
    double step = 0.0;
    std::vector<MotionSample> samples;
    double max_speed = 0.0;
    // A plot range for |a|: its largest value, at least max_speed / T.
    double acceleration_scale = 0.0;
    // The velocity jumps at some key (a corner): an impulse in a there.
    bool velocity_jumps = false;
};

MotionTable tabulate_motion(const KeyframeMotion& motion, int count);

}  // namespace splinelab::anim
