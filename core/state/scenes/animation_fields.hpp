// Fields shared by the animation lecture's 2D scenes (inverse-kinematics,
// blend-shapes, skinning): one point, keyed poses, keyed curves, and the
// duration with the time inside it. Each reader names the field, and the
// index inside arrays, in its message and its Error::field.
#pragma once

#include <vector>

#include <glm/glm.hpp>

#include "math/key_curve.hpp"
#include "state/json_fields.hpp"

namespace splinelab::state {

// A scene that plays: the scene, and the clock presentation fields.
template <class Scene>
struct AnimatedDoc {
    Scene scene;
    double duration = 4.0;  // seconds
    double time = 0.0;
};

// [x, y] with |x|, |y| <= kMaxCoordinate; absent gives the fallback.
Result<glm::dvec2> read_point(const Json& doc, const char* field, glm::dvec2 fallback);
Json write_point(glm::dvec2 p);

// "duration" (kMinDuration .. kMaxDuration, default
// `fallback`) and "time" (0 .. that duration, default 0).
struct AnimationClock {
    double duration = 4.0;
    double time = 0.0;
};
Result<AnimationClock> read_clock(const Json& doc, double fallback_duration);
void write_clock(Json& fields, const AnimationClock& clock);

// [{"time": t, "angles": [a, ...]}, ...]: 1 .. kMaxAnimationKeys poses,
// times strictly increasing within [0, duration], each pose of `width`
// values within [lo, hi]. Absent gives an empty list.
Result<std::vector<KeyedPose>> read_keyed_poses(const Json& doc, const char* field, std::size_t width, double lo,
                                                double hi, double duration);
Json write_keyed_poses(const std::vector<KeyedPose>& poses);

// [[t, v], ...]: 1 .. kMaxAnimationKeys keys, times strictly increasing
// within [0, duration], values within [lo, hi].
Result<std::vector<CurveKey>> read_curve_keys(const Json& doc, const char* field, double lo, double hi,
                                              double duration);
Json write_curve_keys(const std::vector<CurveKey>& keys);

// Documents write angles in degrees; the math takes radians.
std::vector<double> to_radians(const std::vector<double>& degrees);
std::vector<double> to_degrees(const std::vector<double>& radians);

// The fields every document may carry, the clock's, and `own`.
std::vector<std::string> known_fields(std::vector<std::string> own);

}  // namespace splinelab::state
