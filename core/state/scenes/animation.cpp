#include "animation.hpp"

#include <cmath>
#include <string>

#include "i18n/translate.hpp"
#include "state/overlay_names.hpp"
#include "math/number_text.hpp"
#include "state/curve_scene.hpp"

namespace splinelab::state {
namespace {

using anim::Interpolation;
using anim::Timing;

const std::vector<std::pair<const char*, Interpolation>> kInterpolations = {
    {"linear", Interpolation::Linear}, {"catmull-rom", Interpolation::CatmullRom}, {"natural", Interpolation::Natural}};
const std::vector<std::pair<const char*, Timing>> kTimings = {
    {"uniform", Timing::Uniform}, {"arc-length", Timing::ArcLength}, {"ease", Timing::Ease}, {"key-times", Timing::KeyTimes}};

}  // namespace

Result<void> check_key_times(const std::vector<double>& t, std::size_t key_count, double duration) {
    const auto fail = [](ErrorCode code, const char* text_template, MessageArgs args) {
        return make_error(code, "key_times", text_template, std::move(args));
    };
    if (t.size() != key_count)
        return fail(ErrorCode::invalid, N_("\"key_times\" has {count} times for {keys} keys: one time per key"),
                    {{"count", std::to_string(t.size())}, {"keys", std::to_string(key_count)}});
    for (std::size_t i = 0; i < t.size(); ++i) {
        const std::string where = "\"key_times\"[" + std::to_string(i) + "]";
        if (!std::isfinite(t[i])) return fail(ErrorCode::not_finite, N_("{place} must be a finite number"), {{"place", where}});
        if (t[i] < 0.0 || t[i] > duration)
            return fail(ErrorCode::out_of_range, N_("{place} is {time}, outside 0 to the duration {duration}"),
                        {{"place", where}, {"time", number_text(t[i])}, {"duration", number_text(duration)}});
        if (i > 0 && !(t[i] - t[i - 1] >= limits::kMinKeyTimeGap))
            return fail(ErrorCode::out_of_range,
                        N_("{place} is {time}, not {gap} s or more after {previous}: the times must increase"),
                        {{"place", where}, {"time", number_text(t[i])}, {"gap", number_text(limits::kMinKeyTimeGap)},
                         {"previous", number_text(t[i - 1])}});
    }
    return {};
}

Result<AnimationDoc> read_animation(const Json& fields) {
    std::vector<std::string> known = {"points", "interpolation", "timing", "key_times", "duration", "time"};
    known.insert(known.end(), kCommonFields.begin(), kCommonFields.end());
    if (auto ok = check_known_fields(fields, known); !ok) return ok.failure();
    if (auto ok = check_overlays("animation", fields); !ok) return ok.failure();
    auto points = read_points<glm::dvec2>(fields, "points");
    if (!points) return points.failure();
    if (points->size() < 2)
        return make_error(ErrorCode::too_few_points, "points", N_("\"points\" needs at least {count} keys, got {got}"),
                          {{"count", "2"}, {"got", std::to_string(points->size())}});
    auto interpolation = read_choice(fields, "interpolation", Interpolation::CatmullRom, kInterpolations);
    if (!interpolation) return interpolation.failure();
    auto timing = read_choice(fields, "timing", Timing::Uniform, kTimings);
    if (!timing) return timing.failure();
    auto duration = read_number(fields, "duration", 6.0, limits::kMinDuration, limits::kMaxDuration);
    if (!duration) return duration.failure();
    auto time = read_number(fields, "time", 0.0, 0.0, duration.value());
    if (!time) return time.failure();
    std::vector<double> key_times;
    const bool keyed = timing.value() == Timing::KeyTimes;
    if (fields.contains("key_times") != keyed)
        return make_error(ErrorCode::invalid,
                          keyed ? N_("\"timing\": \"key-times\" needs \"key_times\", one time per key")
                                : N_("\"key_times\" is read only with \"timing\": \"key-times\""),
                          "key_times");
    if (keyed) {
        // Finite numbers first; check_key_times then says which bound a time breaks.
        SPLINELAB_TRY(times, read_numbers(fields, "key_times", -limits::kMaxDuration, limits::kMaxDuration, limits::kMaxPoints));
        if (Result<void> ok = check_key_times(times, points->size(), duration.value()); !ok) return ok.failure();
        key_times = std::move(times);
    }
    if (auto path = anim::keyframe_path(points.value(), interpolation.value()); !path) return path.failure();
    return AnimationDoc{{points.value(), interpolation.value(), timing.value(), duration.value(), std::move(key_times)},
                        time.value()};
}

Json write_animation(const AnimationDoc& doc) {
    const AnimationScene& s = doc.scene;
    Json out = {{"points", write_points(s.keys)},
                {"interpolation", choice_name(s.interpolation, kInterpolations)},
                {"timing", choice_name(s.timing, kTimings)},
                {"duration", s.duration},
                {"time", doc.time}};
    if (s.timing == Timing::KeyTimes) out["key_times"] = s.key_times;
    return out;
}

}  // namespace splinelab::state
