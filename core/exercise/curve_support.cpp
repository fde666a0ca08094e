// The curve demos' scene supports: the nine curve families read by
// core/state's curve table and built into the PiecewiseCurve the demo draws;
// the curve checks, and the knots of a bspline or nurbs scene. The plane's
// and space's are two supports: the pages draw plane curves only, and the
// families' 3D math would double a curve page's share of them.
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
Result<Json> load(const std::string& demo, const Json& document, SceneParts& parts) {
    SPLINELAB_TRY(curve, read_curve<P>(demo, document));
    Json fields = state::curve_scene_fields(curve.scene);
    curve_slot<P>(parts) = std::move(curve);
    return fields;
}

template <class P>
SceneSupport make_support() {
    return checks::with_curve_kinds<P>({{"lagrange", "hermite", "bezier", "catmull-rom", "natural-cubic",
                                         "natural-cubic-closed", "bspline", "nurbs", "subdivision"},
                                        load<P>,
                                        {{"knots", checks::knots<P>}},
                                        {{"degree", checks::curve_degree_of<P>},
                                         {"point_count", checks::curve_point_count_of<P>},
                                         {"knot_multiplicity", checks::knot_multiplicity_of<P>}},
                                        {{"active_points", checks::measure_active_points<P>}},
                                        P::length()});
}

}  // namespace

const SceneSupport& curve_scene_support() {
    static const SceneSupport support = make_support<glm::dvec2>();
    return support;
}

const SceneSupport& curve_3d_scene_support() {
    static const SceneSupport support = make_support<glm::dvec3>();
    return support;
}

}  // namespace splinelab::exercise
