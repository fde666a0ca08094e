// The keyframe demo's scene as a value: the keys, how the path runs through
// them and how it is timed, read from and written to the state format's
// "animation" fields (docs/state-format.md). The playback time is kept
// apart, so what is built from the scene is not rebuilt while it plays.
#pragma once

#include <tuple>
#include <vector>

#include <glm/glm.hpp>

#include "math/keyframe_motion.hpp"
#include "state/json_fields.hpp"
#include "state/limits.hpp"

namespace splinelab::state {

struct AnimationScene {
    std::vector<glm::dvec2> keys;
    anim::Interpolation interpolation = anim::Interpolation::CatmullRom;
    anim::Timing timing = anim::Timing::Uniform;
    double duration = 6.0;
    // Timing::KeyTimes: when the particle passes each key ("key_times"),
    // strictly increasing within [0, duration], kMinKeyTimeGap apart; else empty.
    std::vector<double> key_times;
};

inline auto tie_fields(const AnimationScene& s) {
    return std::tie(s.keys, s.interpolation, s.timing, s.duration, s.key_times);
}
inline bool operator==(const AnimationScene& a, const AnimationScene& b) { return tie_fields(a) == tie_fields(b); }

struct AnimationDoc {
    AnimationScene scene;
    double time = 0.0;  // seconds, 0 .. duration
};

Result<AnimationDoc> read_animation(const Json& fields);
Json write_animation(const AnimationDoc& doc);
// Whether `times` can be the key times of `key_count` keys over `duration`,
// with the reader's message naming "key_times" if not.
Result<void> check_key_times(const std::vector<double>& times, std::size_t key_count, double duration);

}  // namespace splinelab::state
