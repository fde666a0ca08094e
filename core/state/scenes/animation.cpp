#include "animation.hpp"

#include <string>

#include "state/curve_scene.hpp"

namespace splinelab::state {
namespace {

using anim::Interpolation;
using anim::Timing;

const std::vector<std::pair<const char*, Interpolation>> kInterpolations = {
    {"linear", Interpolation::Linear}, {"catmull-rom", Interpolation::CatmullRom}, {"natural", Interpolation::Natural}};
const std::vector<std::pair<const char*, Timing>> kTimings = {
    {"uniform", Timing::Uniform}, {"arc-length", Timing::ArcLength}, {"ease", Timing::Ease}};

}  // namespace

Result<AnimationDoc> read_animation(const Json& fields) {
    std::vector<std::string> known = {"points", "interpolation", "timing", "duration", "time"};
    known.insert(known.end(), kCommonFields.begin(), kCommonFields.end());
    if (auto ok = check_known_fields(fields, known); !ok) return ok.failure();
    auto points = read_points<glm::dvec2>(fields, "points");
    if (!points) return points.failure();
    if (points->size() < 2)
        return make_error(ErrorCode::too_few_points,
                          "\"points\" needs at least 2 keys, got " + std::to_string(points->size()), "points");
    auto interpolation = read_choice(fields, "interpolation", Interpolation::CatmullRom, kInterpolations);
    if (!interpolation) return interpolation.failure();
    auto timing = read_choice(fields, "timing", Timing::Uniform, kTimings);
    if (!timing) return timing.failure();
    auto duration = read_number(fields, "duration", 6.0, limits::kMinDuration, limits::kMaxDuration);
    if (!duration) return duration.failure();
    auto time = read_number(fields, "time", 0.0, 0.0, duration.value());
    if (!time) return time.failure();
    if (auto path = anim::keyframe_path(points.value(), interpolation.value()); !path) return path.failure();
    return AnimationDoc{{points.value(), interpolation.value(), timing.value(), duration.value()}, time.value()};
}

Json write_animation(const AnimationDoc& doc) {
    const AnimationScene& s = doc.scene;
    return {{"points", write_points(s.keys)},
            {"interpolation", choice_name(s.interpolation, kInterpolations)},
            {"timing", choice_name(s.timing, kTimings)},
            {"duration", s.duration},
            {"time", doc.time}};
}

}  // namespace splinelab::state
