#include "overlay_names.hpp"

#include <algorithm>
#include <utility>

#include "i18n/translate.hpp"

namespace splinelab::state {

const std::vector<std::string>& overlay_names(const std::string& demo) {
    static const std::vector<std::pair<const char*, std::vector<std::string>>> kNames = {
        {"animation", {"ticks", "trail", "velocity", "acceleration"}},
        {"bezier", {"polygon", "hull", "construction", "tangent", "split"}},
        {"blend-shapes", {"neutral", "targets", "offsets"}},
        {"bspline", {"polygon", "knots", "segments", "hull", "construction", "locality", "bezier"}},
        {"camera-path", {"frames", "inset", "compare", "keys"}},
        {"catmull-rom", {"polygon", "tangents", "phantoms", "bezier", "loops"}},
        {"compare", {"polygon", "joints", "changed", "ghost", "legend"}},
        {"forward-differencing", {"polygon", "exact", "differences", "error"}},
        {"hermite", {"tangents", "point", "segments", "bezier"}},
        {"inverse-kinematics", {"reach", "limits", "jacobian", "path"}},
        {"lagrange", {"point", "node_labels", "runge_function", "natural_cubic"}},
        {"natural-cubic", {"polygon", "locality", "comb"}},
        {"natural-cubic-closed", {"polygon", "locality", "comb"}},
        {"nurbs", {"polygon", "weights", "unweighted", "reference", "point"}},
        {"skinning", {"weights", "other", "rest", "bones"}},
        {"subdivision", {"polygon", "levels", "points", "limit", "legend"}},
        {"surface", {"net", "iso", "normals", "axes"}},
    };
    static const std::vector<std::string> none;
    for (const auto& [id, names] : kNames)
        if (demo == id) return names;
    return none;
}

Result<void> check_overlays(const std::string& demo, const Json& fields) {
    if (!fields.contains("overlays")) return {};
    const Json& obj = fields["overlays"];
    if (!obj.is_object())
        return make_error(ErrorCode::wrong_type, N_("\"overlays\" must be an object of true/false switches"), "overlays");
    const auto& names = overlay_names(demo);
    for (auto it = obj.begin(); it != obj.end(); ++it) {
        if (std::find(names.begin(), names.end(), it.key()) == names.end())
            return make_error(ErrorCode::unknown_field, "overlays." + it.key(), N_("unknown overlay \"{name}\""),
                              {{"name", it.key()}});
        if (!it.value().is_boolean())
            return make_error(ErrorCode::wrong_type, "overlays." + it.key(), N_("overlay \"{name}\" must be true or false"),
                              {{"name", it.key()}});
    }
    return {};
}

}  // namespace splinelab::state
