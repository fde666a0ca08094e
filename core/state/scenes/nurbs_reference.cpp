#include "nurbs_reference.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "i18n/translate.hpp"

namespace splinelab::state {
namespace {

Json pair_json(glm::dvec2 p) { return Json::array({p.x, p.y}); }
Result<glm::dvec2> read_pair(const Json& obj, const char* field) {
    const std::string where = std::string("\"reference\".\"") + field + "\"";
    if (!obj.contains(field)) return make_error(ErrorCode::parse, "reference", N_("missing field {field}"), {{"field", where}});
    const Json& v = obj[field];
    if (!v.is_array() || v.size() != 2 || !v[0].is_number() || !v[1].is_number())
        return make_error(ErrorCode::wrong_type, "reference", N_("{place} must be a pair of numbers [x, y]"), {{"place", where}});
    const glm::dvec2 p{v[0].get<double>(), v[1].get<double>()};
    if (!std::isfinite(p.x) || !std::isfinite(p.y))
        return make_error(ErrorCode::not_finite, "reference", N_("{place} is not finite"), {{"place", where}});
    return p;
}

}  // namespace

Json conic_json(const Conic& c) {
    return {{"center", pair_json(c.center)}, {"axis_u", pair_json(c.axis_u)}, {"axis_v", pair_json(c.axis_v)}};
}

Result<std::optional<Conic>> read_reference(const Json& doc) {
    if (!doc.contains("reference")) return std::optional<Conic>{};
    const Json& r = doc["reference"];
    if (!r.is_object())
        return make_error(ErrorCode::wrong_type, N_("\"reference\" must be an object {\"center\", \"axis_u\", \"axis_v\"}"),
                          "reference");
    if (auto known = check_known_fields(r, {"center", "axis_u", "axis_v"}); !known)
        return recoded_error(within_error(known.failure(), "reference", N_("{place}: {message}"), {{"place", "\"reference\""}}),
                             ErrorCode::unknown_field, "reference");
    auto c = read_pair(r, "center");
    if (!c) return c.failure();
    auto u = read_pair(r, "axis_u");
    if (!u) return u.failure();
    auto v = read_pair(r, "axis_v");
    if (!v) return v.failure();
    const double det = u->x * v->y - u->y * v->x;
    if (!(std::abs(det) > 1e-12))
        return make_error(ErrorCode::singular, N_("\"reference\" axes must not be parallel or zero"), "reference");
    return std::optional<Conic>{Conic{*c, *u, *v}};
}

bool is_circle(const Conic& r) {
    return std::abs(glm::dot(r.axis_u, r.axis_v)) < 1e-12 &&
           std::abs(glm::length(r.axis_u) - glm::length(r.axis_v)) < 1e-12;
}

double conic_error(const NurbsCurve<glm::dvec2>& curve, const Conic& r) {
    const double det = r.axis_u.x * r.axis_v.y - r.axis_u.y * r.axis_v.x;
    const double scale = is_circle(r) ? glm::length(r.axis_u) : 1.0;
    double worst = 0.0;
    const int samples = 2048;
    for (int k = 0; k <= samples; ++k) {
        const double x = curve.domain_begin() + (curve.domain_end() - curve.domain_begin()) * k / samples;
        const glm::dvec2 d = curve.evaluate(x) - r.center;
        const double a = (d.x * r.axis_v.y - d.y * r.axis_v.x) / det;
        const double b = (r.axis_u.x * d.y - r.axis_u.y * d.x) / det;
        worst = std::max(worst, std::abs(std::hypot(a, b) - 1.0) * scale);
    }
    return worst;
}

}  // namespace splinelab::state
