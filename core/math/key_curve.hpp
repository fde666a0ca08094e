// A value keyed over time, as animators key a weight, a joint angle or a
// bone angle: a cubic Hermite curve through the keys (t_i, v_i) with
// Catmull-Rom tangents for uneven spacing,
//     m_i = (v_{i+1} - v_{i-1}) / (t_{i+1} - t_{i-1}),
// one-sided differences at the two end keys, and the end values held
// outside [t_0, t_last]. It passes through every key and is C1; like every
// interpolating cubic it may overshoot between keys.
#pragma once

#include <cstddef>
#include <vector>

namespace splinelab {

struct CurveKey {
    double time = 0.0;
    double value = 0.0;
};

// The curve at `time`. Needs at least one key and strictly increasing
// times (the state layer checks both); one key gives a constant.
double evaluate_key_curve(const std::vector<CurveKey>& keys, double time);

// Poses keyed over time (a pose: one value per joint or bone), interpolated
// component by component with the curve above. Every pose has the size of
// the first.
struct KeyedPose {
    double time = 0.0;
    std::vector<double> values;
};
inline bool operator==(const KeyedPose& a, const KeyedPose& b) { return a.time == b.time && a.values == b.values; }
inline bool operator==(const CurveKey& a, const CurveKey& b) { return a.time == b.time && a.value == b.value; }
std::vector<double> evaluate_keyed_poses(const std::vector<KeyedPose>& poses, double time);

// The poses with `key` added in time order, replacing a pose within 1e-6 s
// of its time; unchanged when that would make more than `max_keys`.
std::vector<KeyedPose> with_pose_key(std::vector<KeyedPose> poses, KeyedPose key, std::size_t max_keys);

// The key curve of component `component` of the poses.
std::vector<CurveKey> pose_component(const std::vector<KeyedPose>& poses, std::size_t component);

}  // namespace splinelab
