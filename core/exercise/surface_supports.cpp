// The scene supports of the last two curve-lecture demos: the forward-
// differencing walk along one cubic, and the bicubic Bezier patch.
#include "scene_support_table.hpp"

namespace splinelab::exercise {
namespace {

using state::Json;

Result<Json> load_forward_differencing(const std::string&, const Json& d, SceneParts& parts) {
    return read_with(d, state::read_forward_differencing, state::write_forward_differencing, parts.forward);
}

Result<Json> load_surface(const std::string&, const Json& d, SceneParts& parts) {
    const auto read = [](const Json& f) { return state::surface::read_surface(f, OrbitCamera{}); };
    SPLINELAB_TRY(fields, read_with(d, read, state::surface::write_surface, parts.surface));
    parts.patch = state::surface::surface_of(parts.surface->net);
    return fields;
}

// One cubic's four control points and its degree; the surface's 4 x 4 net.
Result<double> four(const Json&, const SceneParts&) { return 4.0; }
Result<double> three(const Json&, const SceneParts&) { return 3.0; }
Result<double> sixteen(const Json&, const SceneParts&) { return 16.0; }

}  // namespace

const SceneSupport& forward_differencing_scene_support() {
    static const SceneSupport support{{"forward-differencing"}, load_forward_differencing, {},
                                      {{"point_count", four}, {"degree", three}, {"walk_error", checks::walk_error_of}}, {}};
    return support;
}

const SceneSupport& surface_scene_support() {
    static const SceneSupport support{{"surface"}, load_surface,
                                      {{"surface_point", checks::surface_point}, {"surface_normal", checks::surface_normal}},
                                      {{"point_count", sixteen}}, {}};
    return support;
}

}  // namespace splinelab::exercise
