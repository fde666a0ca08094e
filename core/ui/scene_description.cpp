// The describers of the demos with a state format of their own (animation,
// compare, forward differencing, surface), and the table that picks a
// demo's describer by its registered id.
#include "scene_description.hpp"

#include <algorithm>
#include <cmath>

#include "description.hpp"
#include "math/forward_difference.hpp"
#include "math/number_text.hpp"
#include "state/curve_scene.hpp"
#include "state/scenes/animation.hpp"
#include "state/scenes/compare.hpp"
#include "state/scenes/forward_differencing.hpp"
#include "state/scenes/surface.hpp"

namespace splinelab::ui {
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
    static const char* paths[] = {"a polyline (linear)", "a Catmull-Rom path", "a natural cubic path"};
    static const char* timings[] = {"equal time per segment (uniform u)", "constant speed (arc length)",
                                    "ease in and out", "a time of its own at each key"};
    std::string out = "Keyframe animation: " + counted(s.keys.size(), "key") + " joined by " +
                      paths[int(s.interpolation)] + " of " + counted(motion->segments(), "segment") + ", length " +
                      spoken_number(motion->length()) + ", timed with " + timings[int(motion->timing())] +
                      " over " + spoken_number(motion->duration()) + " s.";
    const anim::MotionSample m = motion->exact_at(doc->time);
    out += " At time " + spoken_number(doc->time) + " s the particle is at " + spoken_point(m.position) +
           ", speed " + spoken_number(glm::length(m.velocity)) + ".";
    for (std::size_t i = 0; i <= motion->segments(); ++i)
        if (motion->key_time(i) > doc->time + 1e-9) {
            out += " Next it passes K" + std::to_string(i) + " at " + spoken_number(motion->key_time(i)) + " s.";
            break;
        }
    return out;
}

std::string describe_compare(const Demo& demo) {
    const auto scene = state::compare::read_scene(demo.save());
    if (!scene) return {};
    std::size_t shown = 0;
    for (bool on : scene->enabled) shown += on ? 1 : 0;
    std::string out = counted(shown, "spline family") + " on the same " + counted(scene->points.size(), "point") + ".";
    // The measured desiderata, row by row: "Natural: through yes, joints C2, local no."
    for (const ResultTable& t : demo.tables()) {
        if (t.id != "desiderata") continue;
        for (const auto& row : t.rows) {
            if (row.empty()) continue;
            out += " " + row[0] + ":";
            for (std::size_t c = 1; c < row.size() && c < t.columns.size(); ++c)
                out += (c > 1 ? ", " : " ") + lower_label(t.columns[c]) + " " + row[c];
            out += ".";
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
    return "Forward differencing of one cubic Bezier segment in N = " + std::to_string(s->steps) +
           " steps (h = " + number_text(1.0 / s->steps) + "), adding in " + (single ? "single" : "double") +
           " precision. Step " + std::to_string(walk.step_index()) + " of " + std::to_string(s->steps) + ", t = " +
           spoken_number(t) + ": after " + counted(3 * walk.step_index(), "addition") + " the walk is at " +
           spoken_point(walk.point()) + "; direct evaluation gives " + spoken_point(direct) + ", an error of " +
           number_text(error) + ".";
}

std::string describe_surface(const Demo& demo) {
    namespace sf = state::surface;
    const auto doc = sf::read_surface(demo.save(), OrbitCamera{});
    if (!doc) return {};
    const auto patch = sf::surface_of(doc->net);
    if (!patch) return {};
    std::string out = "Bicubic Bezier patch on a 4 × 4 control net, drawn " +
                      std::string(doc->mode == sf::Mode::Shaded ? "shaded" : "as a wireframe") + " with " +
                      std::to_string(doc->lines) + " iso lines each way. At (u, v) = (" + spoken_number(doc->u) +
                      ", " + spoken_number(doc->v) + ") the surface point is " +
                      spoken_point(patch->evaluate(doc->u, doc->v)) + ", normal " +
                      spoken_point(patch->normal(doc->u, doc->v)) + ".";
    if (const char* edge = sf::collapsed_edge(doc->net))
        out += " The boundary " + std::string(edge) + " is collapsed to one point: a curved triangle.";
    return out + " Seen from yaw " + spoken_number(doc->camera.yaw, 0) + "°, pitch " +
           spoken_number(doc->camera.pitch, 0) + "°.";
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
