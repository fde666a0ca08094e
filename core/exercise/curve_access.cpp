#include "curve_access.hpp"

#include "scene_support_table.hpp"

namespace splinelab::exercise::checks {

template <class P>
Result<const PiecewiseCurve<P>*> curve_of(const Json& check, const SceneParts& parts, const std::string& kind) {
    if constexpr (std::is_same_v<P, glm::dvec2>)
        if (parts.family_curve) return parts.family_curve(check, parts);
    if (check.contains("family"))
        return make_error(ErrorCode::invalid, "family", N_("\"family\" names a curve of a compare scene, not of {demo}"),
                          {{"demo", parts.demo}});
    const auto& slot = curve_slot<P>(parts);
    if (!slot) return wrong_demo(kind, N_("a curve scene"), parts.demo);
    if (!slot->curve)
        return compose_error(ErrorCode::invalid, "points", N_("the scene's curve cannot be built: {error}"), {},
                             {error_arg("error", slot->curve.failure())});
    return &slot->curve.value();
}

Result<double> curve_parameter(const Json& check, double begin, double end, const char* field) {
    auto u = required_number(check, field);
    if (!u) return u.failure();
    const double slack = 1e-12 * std::max(1.0, std::abs(end - begin));
    if (u.value() < begin - slack || u.value() > end + slack)
        return make_error(ErrorCode::out_of_range, field,
                          N_("\"{field}\" is {value}, outside the curve's domain from {begin} to {end}"),
                          {{"field", field}, {"value", short_number(u.value(), 6)}, {"begin", short_number(begin, 6)},
                           {"end", short_number(end, 6)}});
    return std::clamp(u.value(), begin, end);
}

template <class P>
SceneSupport with_curve_kinds(SceneSupport support) {
    support.checks.insert(support.checks.end(), {{"point_at", point_at<P>},
                                                 {"passes_through", passes_through<P>},
                                                 {"tangent", tangent<P>},
                                                 {"continuity", continuity<P>},
                                                 {"no_self_loop", no_self_loop<P>},
                                                 {"inside", inside<P>},
                                                 {"on_circle", on_circle<P>}});
    support.quantities.insert(support.quantities.end(),
                              {{"segment_count", segment_count_of<P>}, {"arc_length", arc_length_of<P>}});
    support.measures.insert(support.measures.end(), {{"point", measure_point<P>},
                                                     {"tangent", measure_tangent<P>},
                                                     {"joint_class", measure_joint_class<P>}});
    return support;
}

template Result<const PiecewiseCurve<glm::dvec2>*> curve_of(const Json&, const SceneParts&, const std::string&);
template Result<const PiecewiseCurve<glm::dvec3>*> curve_of(const Json&, const SceneParts&, const std::string&);
template SceneSupport with_curve_kinds<glm::dvec2>(SceneSupport);
template SceneSupport with_curve_kinds<glm::dvec3>(SceneSupport);

}  // namespace splinelab::exercise::checks
