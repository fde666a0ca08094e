// What the curve demos (one state::CurveScene family each) share: reading
// and writing their fields through core/state, so the app accepts exactly
// the documents the CLI does; the curve the continuity inspector measures;
// and the optional curve parameter ("t", "u") checked against the domain.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "control.hpp"
#include "i18n/error_text.hpp"
#include "i18n/translate.hpp"
#include "state/curve_scene.hpp"

namespace splinelab::ui {

template <class Scene>
Result<Scene> read_curve_fields(const char* demo, const state::Json& fields,
                                const std::vector<std::string>& extra_fields = {}) {
    auto parsed = state::parse_curve_scene<glm::dvec2>({demo, fields}, extra_fields);
    if (!parsed) return parsed.failure();
    const Scene* scene = std::get_if<Scene>(&parsed.value());
    if (!scene) return make_error(ErrorCode::parse, "demo", N_("not a \"{demo}\" scene"), {{"demo", demo}});
    return *scene;
}

// The scene's fields plus the demo's presentation fields `extra` ({"t", t}).
template <class Scene>
state::Json write_curve_fields(const Scene& scene, const state::Json& extra = state::Json::object()) {
    state::Json j = state::curve_scene_fields<glm::dvec2>(state::CurveScene<glm::dvec2>{scene});
    for (const auto& [key, value] : extra.items()) j[key] = value;
    return j;
}

// The scene's curve as the inspector measures it; nothing below
// `min_points` points (no joint to measure) or when it cannot be built.
template <class Scene>
std::optional<PiecewiseCurve<glm::dvec2>> inspect_curve(const Scene& scene, std::size_t min_points = 3) {
    if (scene.points.size() < min_points) return std::nullopt;
    auto built = state::build_curve<glm::dvec2>(state::CurveScene<glm::dvec2>{scene});
    if (!built) return std::nullopt;
    return std::move(built).value();
}

// The parameter range of a built curve, or [0, 1] when there is none (a
// scene too small or degenerate for a curve).
template <class Curve>
ControlRange domain_of(const Result<Curve>& curve) {
    return curve ? ControlRange{curve->domain_start(), curve->domain_end()} : ControlRange{0.0, 1.0};
}

// The canvas notice for a curve that could not be built: too few points
// speaks for itself (it says what to do); anything else follows `what`
// ("No Hermite curve: ...", in the active language).
inline std::string curve_notice(const Error& error, const std::string& what) {
    const std::string reason = i18n::error_text(error);
    if (error.code == ErrorCode::too_few_points) return reason;
    // TRANSLATORS: {what} says which curve is missing ("No Hermite curve"), {reason} why.
    return i18n::format(i18n::tr("{what}: {reason}."), {{"what", what}, {"reason", reason}});
}

// An optional parameter field within `domain` (absent: its midpoint); with
// no domain (a scene too small for a curve) any value within the format's
// bound is kept.
inline Result<double> read_parameter(const state::Json& fields, const char* name,
                                     const std::optional<ControlRange>& domain) {
    constexpr double bound = state::limits::kMaxParameter;
    if (!domain) return state::read_number(fields, name, 0.0, -bound, bound);
    return state::read_number(fields, name, 0.5 * (domain->min + domain->max), domain->min, domain->max);
}

}  // namespace splinelab::ui
