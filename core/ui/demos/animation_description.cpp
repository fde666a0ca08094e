// The animation demo's scene in words: the path, its timing and the particle's speed, read back from its saved state.
// In the demo parts, not the shell: only the page module of its demo links
// it (with the math it reads), through the demo's DescriberRegistration.

#include "i18n/translate.hpp"
#include "math/number_text.hpp"
#include "state/curve_scene.hpp"
#include "state/scenes/animation.hpp"
#include "ui/description.hpp"
#include "ui/scene_description.hpp"

namespace splinelab::ui {

using i18n::format;
using i18n::tr;
using i18n::trcn;
using i18n::trn;

std::string describe_animation(const Demo& demo) {
    const auto doc = state::read_animation(demo.save());
    if (!doc) return {};
    const state::AnimationScene& s = doc->scene;
    const auto motion = anim::KeyframeMotion::build(s.keys, s.interpolation, s.timing, s.duration, s.key_times);
    if (!motion) return {};
    static const char* paths[] = {N_("a polyline (linear)"), N_("a Catmull-Rom path"), N_("a natural cubic path")};
    static const char* timings[] = {N_("equal time per segment (uniform u)"), N_("constant speed (arc length)"),
                                    N_("ease in and out"), N_("a time of its own at each key")};
    const std::size_t keys = s.keys.size(), segments = motion->segments();
    // TRANSLATORS: {keys} is "{count} keys", {path} how they are joined ("a Catmull-Rom path"), {segments}
    // is "{count} segments", {timing} how the time is spread ("constant speed (arc length)"); s is seconds.
    std::string out = format(tr("Keyframe animation: {keys} joined by {path} of {segments}, length {length}, "
                                "timed with {timing} over {duration} s."),
                             {{"keys", format(trcn("animation", "{count} key", "{count} keys", keys), {{"count", keys}})},
                              {"path", tr(paths[int(s.interpolation)])},
                              {"segments", format(trn("{count} segment", "{count} segments", segments), {{"count", segments}})},
                              {"length", spoken_number(motion->length())},
                              {"timing", tr(timings[int(motion->timing())])},
                              {"duration", spoken_number(motion->duration())}});
    const anim::MotionSample m = motion->exact_at(doc->time);
    out += " " + format(tr("At time {time} s the particle is at {point}, speed {speed}."),
                        {{"time", spoken_number(doc->time)},
                         {"point", spoken_point(m.position)},
                         {"speed", spoken_number(glm::length(m.velocity))}});
    for (std::size_t i = 0; i <= motion->segments(); ++i)
        if (motion->key_time(i) > doc->time + 1e-9) {
            // TRANSLATORS: K{index} names a keyframe (K0, K1, …).
            out += " " + format(tr("Next it passes K{index} at {time} s."),
                                {{"index", i}, {"time", spoken_number(motion->key_time(i))}});
            break;
        }
    return out;
}

}  // namespace splinelab::ui
