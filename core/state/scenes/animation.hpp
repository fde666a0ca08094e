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
};

inline auto tie_fields(const AnimationScene& s) { return std::tie(s.keys, s.interpolation, s.timing, s.duration); }
inline bool operator==(const AnimationScene& a, const AnimationScene& b) { return tie_fields(a) == tie_fields(b); }

struct AnimationDoc {
    AnimationScene scene;
    double time = 0.0;  // seconds, 0 .. duration
};

Result<AnimationDoc> read_animation(const Json& fields);
Json write_animation(const AnimationDoc& doc);

}  // namespace splinelab::state
