#include "compare.hpp"

#include <string>

#include "compare_measure.hpp"
#include "i18n/translate.hpp"
#include "state/overlay_names.hpp"
#include "state/curve_scene.hpp"

namespace splinelab::state::compare {
namespace {

std::vector<bool> default_families() { return {true, true, false, true, true, true}; }

std::size_t family_index(Family family) {
    const auto& all = all_families();
    for (std::size_t f = 0; f < all.size(); ++f)
        if (all[f].family == family) return f;
    return 0;
}

Result<std::vector<bool>> read_families(const state::Json& fields) {
    if (!fields.contains("families")) return default_families();
    const state::Json& list = fields["families"];
    if (!list.is_array())
        return make_error(ErrorCode::wrong_type, N_("\"families\" must be an array of family names"), "families");
    std::string choices;
    for (const auto& f : all_families()) choices += (choices.empty() ? "\"" : ", \"") + std::string(f.id) + "\"";
    std::vector<bool> enabled(all_families().size(), false);
    for (std::size_t i = 0; i < list.size(); ++i) {
        const std::string where = "\"families\"[" + std::to_string(i) + "]";
        const auto family = list[i].is_string() ? family_from_id(list[i].get<std::string>()) : std::nullopt;
        if (!family)
            return make_error(ErrorCode::invalid, "families", N_("{place} must be one of {choices}, got {value}"),
                              {{"place", where}, {"choices", choices}, {"value", list[i].dump()}});
        const std::size_t at = family_index(*family);
        if (enabled[at])
            return make_error(ErrorCode::invalid, "families", N_("\"families\" lists {value} twice"), {{"value", list[i].dump()}});
        enabled[at] = true;
    }
    return enabled;
}

}  // namespace

CompareScene default_scene() {
    return {{{-3.5, -1.0}, {-2.5, 1.2}, {-1.0, 1.6}, {0.0, -0.6}, {1.2, -1.4}, {2.4, 0.8}, {3.5, 1.2}},
            default_families()};
}

Result<CompareScene> read_scene(const state::Json& fields) {
    std::vector<std::string> known = {"points", "families"};
    known.insert(known.end(), state::kCommonFields.begin(), state::kCommonFields.end());
    if (auto ok = state::check_known_fields(fields, known); !ok) return ok.failure();
    if (auto ok = state::check_overlays("compare", fields); !ok) return ok.failure();
    // "t" is a common field; the demo has no parameter but still checks it.
    if (auto t = read_number(fields, "t", 0.0, -limits::kMaxParameter, limits::kMaxParameter); !t) return t.failure();
    auto points = state::read_points<glm::dvec2>(fields, "points");
    if (!points) return points.failure();
    if (points->empty()) return make_error(ErrorCode::too_few_points, N_("\"points\" must hold at least 1 point"), "points");
    auto enabled = read_families(fields);
    if (!enabled) return enabled.failure();
    return CompareScene{std::move(points).value(), std::move(enabled).value()};
}

state::Json write_scene(const CompareScene& scene) {
    state::Json families = state::Json::array();
    for (std::size_t f = 0; f < all_families().size(); ++f)
        if (scene.enabled[f]) families.push_back(all_families()[f].id);
    return {{"points", state::write_points(scene.points)}, {"families", families}};
}

}  // namespace splinelab::state::compare
