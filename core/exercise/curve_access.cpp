#include "curve_access.hpp"

#include "scene_support_table.hpp"

namespace splinelab::exercise::checks {

Result<CurveChoice> curve_of(const Json& check, const SceneParts& parts, const std::string& kind) {
    CurveChoice choice;
    if (parts.family_curve) {
        SPLINELAB_TRY(curve, parts.family_curve(check, parts));
        choice.c2 = curve;
        return choice;
    }
    if (check.contains("family"))
        return make_error(ErrorCode::invalid, "\"family\" names a curve of a compare scene, not of " + parts.demo,
                          "family");
    const auto failed = [&](const std::string& message) {
        return make_error(ErrorCode::invalid, "the scene's curve cannot be built: " + message, "points");
    };
    if (parts.curve2) {
        if (!parts.curve2->curve) return failed(parts.curve2->curve.error());
        choice.c2 = &parts.curve2->curve.value();
        return choice;
    }
    if (parts.curve3) {
        if (!parts.curve3->curve) return failed(parts.curve3->curve.error());
        choice.c3 = &parts.curve3->curve.value();
        return choice;
    }
    return wrong_demo(kind, "a curve scene", parts.demo);
}

Result<double> curve_parameter(const Json& check, double begin, double end, const char* field) {
    auto u = required_number(check, field);
    if (!u) return u.failure();
    const double slack = 1e-12 * std::max(1.0, std::abs(end - begin));
    if (u.value() < begin - slack || u.value() > end + slack)
        return make_error(ErrorCode::out_of_range,
                          "\"" + std::string(field) + "\" is " + short_number(u.value(), 6) +
                              ", outside the curve's domain from " + short_number(begin, 6) + " to " +
                              short_number(end, 6),
                          field);
    return std::clamp(u.value(), begin, end);
}

SceneSupport with_curve_kinds(SceneSupport support) {
    support.checks.insert(support.checks.end(), {{"point_at", point_at},
                                                 {"passes_through", passes_through},
                                                 {"tangent", tangent},
                                                 {"continuity", continuity},
                                                 {"no_self_loop", no_self_loop},
                                                 {"inside", inside},
                                                 {"on_circle", on_circle}});
    support.quantities.insert(support.quantities.end(),
                              {{"segment_count", segment_count_of}, {"arc_length", arc_length_of}});
    support.measures.insert(support.measures.end(),
                            {{"point", measure_point}, {"tangent", measure_tangent}, {"joint_class", measure_joint_class}});
    return support;
}

}  // namespace splinelab::exercise::checks
