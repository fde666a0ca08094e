// The describers of the demos with a state format of their own (animation,
// compare, forward differencing, surface), and the table that picks a
// demo's describer by its registered id.
#include "scene_description.hpp"

#include <algorithm>
#include <cmath>

#include "description.hpp"
#include "i18n/translate.hpp"
#include "math/forward_difference.hpp"
#include "math/number_text.hpp"
#include "state/curve_scene.hpp"
#include "state/scenes/animation.hpp"
#include "state/scenes/compare.hpp"
#include "state/scenes/forward_differencing.hpp"
#include "state/scenes/surface.hpp"

namespace splinelab::ui {

using i18n::format;
using i18n::tr;
using i18n::trc;
using i18n::trcn;
using i18n::trn;

namespace {

std::string lower_label(std::string s) {
    s.erase(std::remove(s.begin(), s.end(), '?'), s.end());
    if (!s.empty() && s[0] >= 'A' && s[0] <= 'Z') s[0] = char(s[0] - 'A' + 'a');
    return s;
}

}  // namespace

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

std::string describe_compare(const Demo& demo) {
    const auto scene = state::compare::read_scene(demo.save());
    if (!scene) return {};
    std::size_t shown = 0;
    for (bool on : scene->enabled) shown += on ? 1 : 0;
    const std::size_t points = scene->points.size();
    // TRANSLATORS: {families} is "{count} spline families", {points} is "{count} points".
    std::string out = format(tr("{families} on the same {points}."),
                             {{"families", format(trn("{count} spline family", "{count} spline families", shown), {{"count", shown}})},
                              {"points", format(trn("{count} point", "{count} points", points), {{"count", points}})}});
    // The measured desiderata, row by row: "Natural: through yes, joints C2, local no."
    for (const ResultTable& t : demo.tables()) {
        if (t.id != "desiderata") continue;
        for (const auto& row : t.rows) {
            if (row.empty()) continue;
            std::vector<std::string> measures;
            for (std::size_t c = 1; c < row.size() && c < t.columns.size(); ++c)
                // TRANSLATORS: a measured property of a spline family and its value ("through yes", "joints C2").
                measures.push_back(format(trc("property and value", "{property} {value}"),
                                          {{"property", lower_label(t.columns[c])}, {"value", row[c]}}));
            // TRANSLATORS: {family} is a spline family's name, {measures} lists its measured properties.
            out += " " + format(tr("{family}: {measures}."), {{"family", row[0]}, {"measures", listed(measures)}});
        }
    }
    return out;
}

std::string describe_forward_differencing(const Demo& demo) {
    const auto s = state::read_forward_differencing(demo.save());
    if (!s) return {};
    const auto cubic = CubicPowerBasis<glm::dvec2>::from_bezier(s->points);
    auto created = PrecisionForwardDifferencer::create(cubic, std::size_t(s->steps), s->precision);
    if (!created) return {};
    PrecisionForwardDifferencer walk = std::move(created).value();
    while (walk.step_index() < std::size_t(s->step) && !walk.done()) walk.step();
    const bool single = s->precision == Precision::Float;
    const double t = walk.t();
    const glm::dvec2 direct = evaluate_horner(cubic, t, s->precision);
    const double error = glm::length(walk.point() - direct);
    const std::size_t steps = std::size_t(s->steps), additions = 3 * walk.step_index();
    // TRANSLATORS: N is the number of steps and h the step 1/N.
    const char* first = single ? trn("Forward differencing of one cubic Bezier segment in N = {steps} step (h = {h}), "
                                     "adding in single precision.",
                                     "Forward differencing of one cubic Bezier segment in N = {steps} steps (h = {h}), "
                                     "adding in single precision.",
                                     steps)
                               : trn("Forward differencing of one cubic Bezier segment in N = {steps} step (h = {h}), "
                                     "adding in double precision.",
                                     "Forward differencing of one cubic Bezier segment in N = {steps} steps (h = {h}), "
                                     "adding in double precision.",
                                     steps);
    // TRANSLATORS: {count} is the number of additions so far, {walk} and {direct} are points.
    const char* second = trn("Step {step} of {steps}, t = {t}: after {count} addition the walk is at {walk}; "
                             "direct evaluation gives {direct}, an error of {error}.",
                             "Step {step} of {steps}, t = {t}: after {count} additions the walk is at {walk}; "
                             "direct evaluation gives {direct}, an error of {error}.",
                             additions);
    return format(first, {{"steps", steps}, {"h", number_text(1.0 / s->steps)}}) + " " +
           format(second, {{"step", walk.step_index()},
                           {"steps", steps},
                           {"t", spoken_number(t)},
                           {"count", additions},
                           {"walk", spoken_point(walk.point())},
                           {"direct", spoken_point(direct)},
                           {"error", number_text(error)}});
}

std::string describe_surface(const Demo& demo) {
    namespace sf = state::surface;
    const auto doc = sf::read_surface(demo.save(), OrbitCamera{});
    if (!doc) return {};
    const auto patch = sf::surface_of(doc->net);
    if (!patch) return {};
    const int lines = doc->lines;
    // TRANSLATORS: {count} iso lines in each of the u and v directions.
    const char* drawn = doc->mode == sf::Mode::Shaded
                            ? trn("Bicubic Bezier patch on a 4 × 4 control net, drawn shaded with {count} iso line each way.",
                                  "Bicubic Bezier patch on a 4 × 4 control net, drawn shaded with {count} iso lines each way.",
                                  static_cast<unsigned long long>(std::max(lines, 0)))
                            : trn("Bicubic Bezier patch on a 4 × 4 control net, drawn as a wireframe with {count} iso "
                                  "line each way.",
                                  "Bicubic Bezier patch on a 4 × 4 control net, drawn as a wireframe with {count} iso "
                                  "lines each way.",
                                  static_cast<unsigned long long>(std::max(lines, 0)));
    std::string out = format(drawn, {{"count", lines}});
    out += " " + format(tr("At (u, v) = ({u}, {v}) the surface point is {point}, normal {normal}."),
                        {{"u", spoken_number(doc->u)},
                         {"v", spoken_number(doc->v)},
                         {"point", spoken_point(patch->evaluate(doc->u, doc->v))},
                         {"normal", spoken_point(patch->normal(doc->u, doc->v))}});
    // TRANSLATORS: {edge} is a boundary of the patch as an equation ("u = 0").
    if (const char* edge = sf::collapsed_edge(doc->net))
        out += " " + format(tr("The boundary {edge} is collapsed to one point: a curved triangle."), {{"edge", edge}});
    // TRANSLATORS: the camera's angles in degrees.
    return out + " " + format(tr("Seen from yaw {yaw}°, pitch {pitch}°."),
                              {{"yaw", spoken_number(doc->camera.yaw, 0)}, {"pitch", spoken_number(doc->camera.pitch, 0)}});
}

std::string family_description(const std::string& demo_id, const Demo& demo, const Overlays&) {
    if (state::is_curve_demo(demo_id)) return describe_curve_family(demo_id, demo);
    static const std::pair<const char*, std::string (*)(const Demo&)> describers[] = {
        {"animation", describe_animation},
        {"compare", describe_compare},
        {"forward-differencing", describe_forward_differencing},
        {"surface", describe_surface},
    };
    for (const auto& [id, describe] : describers)
        if (demo_id == id) return describe(demo);
    return {};
}

}  // namespace splinelab::ui
