#include "animation_scene.hpp"

#include <string>

#include "state/curve_scene.hpp"

namespace splinelab::ui::anim {
namespace {

const std::vector<std::pair<const char*, Interpolation>> kInterpolations = {
    {"linear", Interpolation::Linear}, {"catmull-rom", Interpolation::CatmullRom}, {"natural", Interpolation::Natural}};
const std::vector<std::pair<const char*, Timing>> kTimings = {
    {"uniform", Timing::Uniform}, {"arc-length", Timing::ArcLength}, {"ease", Timing::Ease}};

}  // namespace

Result<AnimationDoc> read_animation(const state::Json& fields) {
    std::vector<std::string> known = {"points", "interpolation", "timing", "duration", "time"};
    known.insert(known.end(), state::kCommonFields.begin(), state::kCommonFields.end());
    if (auto ok = state::check_known_fields(fields, known); !ok) return ok.failure();
    auto points = state::read_points<glm::dvec2>(fields, "points");
    if (!points) return points.failure();
    if (points->size() < 2)
        return make_error(ErrorCode::too_few_points,
                          "\"points\" needs at least 2 keys, got " + std::to_string(points->size()), "points");
    auto interpolation = state::read_choice(fields, "interpolation", Interpolation::CatmullRom, kInterpolations);
    if (!interpolation) return interpolation.failure();
    auto timing = state::read_choice(fields, "timing", Timing::Uniform, kTimings);
    if (!timing) return timing.failure();
    auto duration = state::read_number(fields, "duration", 6.0, kMinDuration, kMaxDuration);
    if (!duration) return duration.failure();
    auto time = state::read_number(fields, "time", 0.0, 0.0, duration.value());
    if (!time) return time.failure();
    if (auto path = keyframe_path(points.value(), interpolation.value()); !path) return path.failure();
    return AnimationDoc{{points.value(), interpolation.value(), timing.value(), duration.value()}, time.value()};
}

state::Json write_animation(const AnimationDoc& doc) {
    const AnimationScene& s = doc.scene;
    return {{"points", state::write_points(s.keys)},
            {"interpolation", state::choice_name(s.interpolation, kInterpolations)},
            {"timing", state::choice_name(s.timing, kTimings)},
            {"duration", s.duration},
            {"time", doc.time}};
}

}  // namespace splinelab::ui::anim
