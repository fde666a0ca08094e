// The compare demo's scene support: one set of points, six families'
// curves (compare_measure.hpp). A check of a curve names its family, and
// the family's curve is built the first time a check names it.
#include <algorithm>

#include "curve_access.hpp"
#include "exercise_errors.hpp"
#include "scene_support_table.hpp"

namespace splinelab::exercise {
namespace {

using state::Json;
using state::compare::Family;

Result<Family> family_of(const Json& check) {
    if (!check.contains("family") || !check["family"].is_string())
        return make_error(ErrorCode::invalid, N_("a check of a compare scene names its curve: \"family\" (e.g. \"natural\")"),
                          "family");
    const auto family = state::compare::family_from_id(check["family"].get<std::string>());
    if (!family)
        return make_error(ErrorCode::out_of_range, "family", N_("\"family\" {family} is not a family of the compare demo"),
                          {{"family", state::describe(check["family"])}});
    return *family;
}

Result<const PiecewiseCurve<glm::dvec2>*> family_curve(const Json& check, const SceneParts& parts) {
    SPLINELAB_TRY(family, family_of(check));
    auto it = parts.compare_curves.find(family);
    if (it == parts.compare_curves.end())
        it = parts.compare_curves.emplace(family, state::compare::build_family(family, parts.compare->points)).first;
    if (!it->second)
        return compose_error(ErrorCode::invalid, "family", N_("the {family} curve of this scene cannot be built: {error}"),
                             {{"family", check["family"].get<std::string>()}}, {error_arg("error", it->second.failure())});
    return &it->second.value();
}

Result<double> degree_of(const Json& c, const SceneParts& parts) {
    SPLINELAB_TRY(curve, family_curve(c, parts));  // the family is known and its curve builds
    (void)curve;
    const Family family = *state::compare::family_from_id(c["family"].get<std::string>());
    const double n = double(parts.compare->points.size());
    if (family == Family::lagrange || family == Family::bezier) return n - 1.0;
    if (family == Family::bspline) return std::min(3.0, n - 1.0);
    return 3.0;
}

Result<double> point_count_of(const Json&, const SceneParts& parts) { return double(parts.compare->points.size()); }

Result<Json> load(const std::string&, const Json& document, SceneParts& parts) {
    parts.family_curve = family_curve;
    return read_with(document, state::compare::read_scene, state::compare::write_scene, parts.compare);
}

}  // namespace

const SceneSupport& compare_scene_support() {
    static const SceneSupport support = checks::with_curve_kinds<glm::dvec2>(
        {{"compare"}, load, {}, {{"degree", degree_of}, {"point_count", point_count_of}}, {}});
    return support;
}

}  // namespace splinelab::exercise
