// The curve demos' scene support: the nine curve families, 2D and 3D, read
// by core/state's curve table and built into the PiecewiseCurve the demo
// draws; the curve checks, and the knots of a bspline or nurbs scene.
#include <type_traits>
#include <utility>

#include "curve_access.hpp"
#include "scene_support_table.hpp"

namespace splinelab::exercise {
namespace {

using state::Json;

template <class P>
Result<CurveParts<P>> read_curve(const std::string& demo, const Json& document) {
    auto read = state::parse_curve_scene<P>(state::SceneDocument{demo, document});
    if (!read) return read.failure();
    state::CurveScene<P> scene = std::move(read).value();
    // The Lagrange page's "runge" switch replaces the points by samples of
    // Runge's function: the checks measure the curve the student sees.
    if constexpr (std::is_same_v<P, glm::dvec2>) {
        if (auto* lagrange = std::get_if<state::LagrangeScene<P>>(&scene))
            if (auto runge = state::read_runge(document, *lagrange); !runge) return runge.failure();
    }
    auto curve = state::build_curve(scene);
    return CurveParts<P>{std::move(scene), std::move(curve)};
}

template <class P>
Result<Json> load_curve(const std::string& demo, const Json& document, std::optional<CurveParts<P>>& slot) {
    SPLINELAB_TRY(curve, read_curve<P>(demo, document));
    Json fields = state::curve_scene_fields(curve.scene);
    slot = std::move(curve);
    return fields;
}

Result<Json> load(const std::string& demo, const Json& document, SceneParts& parts) {
    if (state::point_dimension(document) == 3) return load_curve(demo, document, parts.curve3);
    return load_curve(demo, document, parts.curve2);
}

}  // namespace

const SceneSupport& curve_scene_support() {
    static const SceneSupport support = checks::with_curve_kinds(
        {{"lagrange", "hermite", "bezier", "catmull-rom", "natural-cubic", "natural-cubic-closed", "bspline", "nurbs",
          "subdivision"},
         load,
         {{"knots", checks::knots}},
         {{"degree", checks::curve_degree_of},
          {"point_count", checks::curve_point_count_of},
          {"knot_multiplicity", checks::knot_multiplicity_of}},
         {{"active_points", checks::measure_active_points}}});
    return support;
}

}  // namespace splinelab::exercise
