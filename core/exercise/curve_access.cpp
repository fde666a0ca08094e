#include "curve_access.hpp"

namespace splinelab::exercise::checks {

Result<CurveChoice> curve_of(const Json& check, const SceneParts& parts, const std::string& kind) {
    CurveChoice choice;
    if (parts.compare) {
        if (!check.contains("family") || !check["family"].is_string())
            return make_error(ErrorCode::invalid,
                              "a check of a compare scene names its curve: \"family\" (e.g. \"natural\")", "family");
        const auto family = state::compare::family_from_id(check["family"].get<std::string>());
        if (!family)
            return make_error(ErrorCode::out_of_range,
                              "\"family\" " + state::describe(check["family"]) + " is not a family of the compare demo",
                              "family");
        const auto& curve = parts.compare_curve(*family);
        if (!curve) return make_error(ErrorCode::invalid, "the " + check["family"].get<std::string>() +
                                                              " curve of this scene cannot be built: " + curve.error(),
                                      "family");
        choice.c2 = &curve.value();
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

}  // namespace splinelab::exercise::checks
