// What the curve demos (one state::CurveScene family each) share: reading
// and writing their fields through core/state, so the app accepts exactly
// the documents the CLI does; the curve the continuity inspector measures;
// and the optional curve parameter ("t", "u") checked against the domain.
#pragma once

#include <algorithm>
#include <initializer_list>
#include <optional>
#include <string>
#include <vector>

#include "control.hpp"
#include "i18n/error_text.hpp"
#include "i18n/translate.hpp"
#include "math/number_text.hpp"
#include "state/curve_scene.hpp"
#include "state/curve_scene_in_the_plane.hpp"

namespace splinelab::ui {

// The scene as the state reader reads it for the CLI, as the page shows it:
// in the plane, so a 3D scene loads with its z dropped (plane_notice says so).
template <class Scene>
Result<Scene> read_curve_fields(const char* demo, const state::Json& fields,
                                const std::vector<std::string>& extra_fields = {}) {
    auto parsed = state::parse_curve_scene_in_the_plane({demo, fields}, extra_fields);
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

// The document's parameter `name` (the state reader has checked it against
// the format's bound), or `fallback` when absent, brought into `range`: a
// point past the curve's end is shown at the end (parameter_notice says so).
inline double parameter_within(const state::Json& fields, const char* name, double fallback, ControlRange range) {
    const double v = fields.contains(name) && fields[name].is_number() ? fields[name].get<double>() : fallback;
    return std::clamp(v, range.min, range.max);
}

// The same within `domain` (absent: its midpoint); with no domain (a scene
// too small for a curve) the value is kept.
inline double parameter_within(const state::Json& fields, const char* name, const std::optional<ControlRange>& domain) {
    constexpr double bound = state::limits::kMaxParameter;
    if (!domain) return parameter_within(fields, name, 0.0, {-bound, bound});
    return parameter_within(fields, name, 0.5 * (domain->min + domain->max), *domain);
}

// The notice for a parameter that the document puts outside the curve's
// range and the demo shows at `shown`; "" when it shows as written.
inline std::string parameter_notice(const state::Json& fields, const char* name, double shown) {
    if (!fields.contains(name) || !fields[name].is_number() || fields[name].get<double>() == shown) return {};
    // TRANSLATORS: {name} is the curve parameter ("t", "u"); {value} the document's, {shown} the one shown.
    return i18n::format(i18n::tr("{name} = {value} lies outside the curve's parameter range, so the point is shown at {name} = {shown}."),
                        {{"name", name}, {"value", decimal_text(fields[name].get<double>(), 2)},
                         {"shown", decimal_text(shown, 2)}});
}

// The notice for a 3D scene, which a page shows in the plane; "" for a 2D one.
inline std::string plane_notice(const state::Json& fields) {
    if (state::point_dimension(fields) != 3) return {};
    return i18n::tr("This scene's points are 3D; the page shows and edits them in the x-y plane, without z.");
}

// Notices as one text, the empty ones left out.
inline std::string joined_notices(std::initializer_list<std::string> notices) {
    std::string out;
    for (const std::string& n : notices)
        if (!n.empty()) out += (out.empty() ? "" : " ") + n;
    return out;
}

}  // namespace splinelab::ui
