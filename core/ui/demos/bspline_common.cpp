#include "bspline_common.hpp"

#include <algorithm>

#include "i18n/translate.hpp"
#include "ui/curve_marks.hpp"

namespace splinelab::ui {

using state::KnotMode;

// [SECTION] scene edits

std::string refit_custom_knots(KnotScene& scene, int old_degree) {
    if (scene.knot_mode != KnotMode::Custom) return "";
    if (KnotVector::from_values(scene.knots, scene.degree, scene.points.size())) return "";
    auto adapted = adapt_custom_knots(scene.knots, old_degree, scene.degree, scene.points.size());
    if (adapted.empty() || !KnotVector::from_values(adapted, scene.degree, scene.points.size())) {
        scene.knot_mode = KnotMode::OpenUniform;
        scene.knots.clear();
        return i18n::tr("The custom knots no longer fit, so the knots are open-uniform again.");
    }
    scene.knots = std::move(adapted);
    const std::size_t count = scene.knots.size();
    // TRANSLATORS: n is the number of control points, p the degree.
    return i18n::format(i18n::trn("Custom knots adjusted to {count} knot (n + p + 1), with clamped ends.",
                                  "Custom knots adjusted to {count} knots (n + p + 1), with clamped ends.", count),
                        {{"count", count}});
}

std::string set_scene_degree(KnotScene& scene, int p) {
    const int old = scene.degree;
    scene.degree = std::clamp(p, 1, kMaxDegree);
    return refit_custom_knots(scene, old);
}

std::string set_scene_knot_mode(KnotScene& scene, KnotMode mode) {
    if (mode == KnotMode::Custom && scene.knot_mode != KnotMode::Custom) {
        auto kv = scene_knots(scene);
        if (!kv) return i18n::tr("Add control points first: there are no knots to start from.");
        scene.knots = kv->values();
    }
    scene.knot_mode = mode;
    return "";
}

// [SECTION] reading

Result<KnotScene> read_knot_scene(const char* demo, const state::Json& fields,
                                  const std::vector<std::string>& extra_fields) {
    // The reader checks custom knots against the points; fewer points than
    // the degree needs load, and the canvas says what is missing.
    return read_curve_fields<KnotScene>(demo, fields, extra_fields);
}

// [SECTION] canvas

void draw_point_at_u(Canvas& canvas, glm::dvec2 c, double u) {
    draw_curve_point(canvas, c, format_cell(u, "C(%.2f)"), {8, -8});
}

}  // namespace splinelab::ui
