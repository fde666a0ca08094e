#include "curve_scene_in_the_plane.hpp"

#include "packed_points.hpp"

namespace splinelab::state {
namespace {

struct SpatialField {
    const char* name;
    double bound;
};

}  // namespace

Result<CurveScene<glm::dvec2>> parse_curve_scene_in_the_plane(const SceneDocument& doc,
                                                              const std::vector<std::string>& extra_fields) {
    if (point_dimension(doc.body) != 3) return parse_curve_scene<glm::dvec2>(doc, extra_fields);
    SceneDocument flat = doc;
    // The first entry of a field that the 3D reader refuses becomes null, so
    // the 2D reader stops at the same place; its refusal then gives way to
    // the 3D reader's message.
    std::vector<Error> spatial;
    for (const SpatialField f : {SpatialField{"points", limits::kMaxCoordinate}, SpatialField{"tangents", limits::kMaxTangent},
                                 SpatialField{"end_tangents", limits::kMaxTangent}}) {
        if (!flat.body.contains(f.name)) continue;
        Json& entries = flat.body[f.name];
        if (packed_row_length(entries) != 0) entries = unpack_rows(entries);
        if (!entries.is_array()) continue;
        for (std::size_t i = 0; i < entries.size(); ++i) {
            if (auto e = point_entry_error(entries[i], f.name, i, 3, f.bound)) {
                spatial.push_back(*e);
                entries[i] = nullptr;
                break;
            }
            entries[i].erase(2);
        }
    }
    auto scene = parse_curve_scene<glm::dvec2>(flat, extra_fields);
    if (!scene)
        for (const Error& e : spatial)
            if (scene.failure().code == ErrorCode::wrong_type && scene.failure().field == e.field) return e;
    return scene;
}

}  // namespace splinelab::state
