// Checks of where the curve is and where it goes: a point at a parameter,
// the closest approach to a target, the tangent, the box it stays in, the
// circle it lies on, its length.
#include <cmath>

#include "check_kinds.hpp"
#include "curve_access.hpp"
#include "curve_joints.hpp"
#include "math/closest_point.hpp"

namespace splinelab::exercise::checks {
namespace {

constexpr double kDegreesPerRadian = 57.29577951308232;

CheckResult within(double distance, double tolerance, std::string off, std::string on) {
    CheckResult r;
    r.pass = distance <= tolerance * (1.0 + 1e-12);
    r.measured = distance;
    r.measured_text = short_number(distance, 4);
    r.feedback = r.pass ? std::move(on) : std::move(off);
    return r;
}

double angle_degrees(const glm::dvec3& a, const glm::dvec3& b) {
    const double la = glm::length(a), lb = glm::length(b);
    if (!(la > 0.0) || !(lb > 0.0)) return 180.0;
    return kDegreesPerRadian * std::acos(std::clamp(glm::dot(a, b) / (la * lb), -1.0, 1.0));
}

}  // namespace

template <class P>
Result<CheckResult> point_at(const Json& c, const SceneParts& parts) {
    return with_curve<P>(c, parts, "point_at", [&](const auto& curve, int dims) -> Result<CheckResult> {
        SPLINELAB_TRY(u, curve_parameter(c, curve.begin(), curve.end()));
        SPLINELAB_TRY(target, required_vector(c, "target", dims));
        SPLINELAB_TRY(tolerance, required_number(c, "tolerance", 0.0));
        const glm::dvec3 p = as_3d(curve.position(u));
        const double d = glm::length(p - target);
        const std::string us = short_number(u, 4), ps = point_text(p, dims), ts = short_number(tolerance, 6);
        return within(d, tolerance,
                      say(N_("C({u}) is {point}, {distance} from the target {target} (tolerance {tolerance})."),
                          {{"u", us}, {"point", ps}, {"distance", short_number(d, 4)}, {"target", point_text(target, dims)},
                           {"tolerance", ts}}),
                      say(N_("C({u}) is {point}, within {tolerance} of the target."), {{"u", us}, {"point", ps}, {"tolerance", ts}}));
    });
}

template <class P>
Result<CheckResult> passes_through(const Json& c, const SceneParts& parts) {
    return with_curve<P>(c, parts, "passes_through", [&](const auto& curve, int dims) -> Result<CheckResult> {
        SPLINELAB_TRY(target, required_vector(c, "target", dims));
        SPLINELAB_TRY(tolerance, required_number(c, "tolerance", 0.0));
        P query;
        for (int i = 0; i < dims; ++i) query[i] = target[i];
        // Several samples per piece, so a closest point past a joint is not missed.
        const auto closest = closest_point(whole_curve(curve), query, std::max<std::size_t>(64, 8 * curve.piece_count()));
        const std::string ts = point_text(target, dims), us = short_number(closest.parameter, 3),
                          tol = short_number(tolerance, 6);
        return within(closest.distance, tolerance,
                      say(N_("The curve comes closest to {target} at u = {u}, {distance} away (tolerance {tolerance})."),
                          {{"target", ts}, {"u", us}, {"distance", short_number(closest.distance, 4)}, {"tolerance", tol}}),
                      say(N_("The curve comes closest to {target} at u = {u}, within {tolerance} of it."),
                          {{"target", ts}, {"u", us}, {"tolerance", tol}}));
    });
}

template <class P>
Result<CheckResult> tangent(const Json& c, const SceneParts& parts) {
    return with_curve<P>(c, parts, "tangent", [&](const auto& curve, int dims) -> Result<CheckResult> {
        SPLINELAB_TRY(place, read_tangent(c, curve));
        const int ways = int(c.contains("direction")) + int(c.contains("length")) +
                         int(c.contains("equals") && c["equals"].is_array());
        if (ways != 1)
            return make_error(ErrorCode::invalid,
                              N_("a tangent check takes one of \"equals\" [x, y], \"direction\" [x, y] or \"length\""),
                              "direction");
        const std::string vector = point_text(place.vector, dims);
        if (c.contains("direction")) {
            SPLINELAB_TRY(direction, required_vector(c, "direction", dims));
            if (!(glm::length(direction) > 0.0))
                return make_error(ErrorCode::out_of_range, N_("\"direction\" must not be the zero vector"), "direction");
            SPLINELAB_TRY(tolerance, optional_number(c, "angle_tolerance", 1.0, 0.0, 180.0));
            if (!(glm::length(place.vector) > 0.0)) {
                CheckResult r;
                r.measured = 180.0;
                r.measured_text = degrees_text(180.0);
                // TRANSLATORS: {where} is "at u = 0.5" or "at joint 1 (left side)".
                r.feedback = say(N_("The tangent {where} is zero, so it has no direction: the curve stops there. "
                                    "Move the control points that set it apart."),
                                 {{"where", place.where}});
                return r;
            }
            const double angle = angle_degrees(place.vector, direction);
            CheckResult r;
            r.pass = angle <= tolerance + 1e-9;
            r.measured = angle;
            r.measured_text = degrees_text(angle);
            // TRANSLATORS: {where} is "at u = 0.5" or "at joint 1 (left side)"; {vector} the tangent.
            r.feedback = r.pass ? say(N_("The tangent {where} is {vector}, within {tolerance} of the direction {direction}."),
                                      {{"where", place.where}, {"vector", vector}, {"tolerance", degrees_text(tolerance)},
                                       {"direction", point_text(direction, dims)}})
                                : say(N_("The tangent {where} is {vector}: it points {angle} away from the direction "
                                         "{direction} (tolerance {tolerance})."),
                                      {{"where", place.where}, {"vector", vector}, {"angle", degrees_text(angle)},
                                       {"direction", point_text(direction, dims)}, {"tolerance", degrees_text(tolerance)}});
            return r;
        }
        if (c.contains("length")) {
            if (!c["length"].is_boolean() || !c["length"].get<bool>())
                return make_error(ErrorCode::wrong_type,
                                  N_("\"length\" must be true: the tangent's length is compared by \"equals\", "
                                     "\"at_least\" or \"at_most\""),
                                  "length");
            SPLINELAB_TRY(comparison, read_comparison(c, -1.0));
            const double length = glm::length(place.vector);
            // TRANSLATORS: the subject of "{subject} is {measured}."; {where} is "at u = 0.5" or "at joint 1 (left side)".
            return compared(say(N_("The tangent's length {where}"), {{"where", place.where}}), length, short_number(length, 4),
                            comparison);
        }
        SPLINELAB_TRY(target, required_vector(c, "equals", dims));
        SPLINELAB_TRY(tolerance, required_number(c, "tolerance", 0.0));
        const double d = glm::length(place.vector - target);
        const std::string ts = point_text(target, dims), tol = short_number(tolerance, 6);
        return within(d, tolerance,
                      // TRANSLATORS: {where} is "at u = 0.5" or "at joint 1 (left side)"; {vector} the tangent, {target} the goal's vector.
                      say(N_("The tangent {where} is {vector}, {distance} from {target} (tolerance {tolerance})."),
                          {{"where", place.where}, {"vector", vector}, {"distance", short_number(d, 4)}, {"target", ts},
                           {"tolerance", tol}}),
                      say(N_("The tangent {where} is {vector}, within {tolerance} of {target}."),
                          {{"where", place.where}, {"vector", vector}, {"tolerance", tol}, {"target", ts}}));
    });
}

template <class P>
Result<CheckResult> inside(const Json& c, const SceneParts& parts) {
    return with_curve<P>(c, parts, "inside", [&](const auto& curve, int dims) -> Result<CheckResult> {
        SPLINELAB_TRY(lo, required_vector(c, "min", dims));
        SPLINELAB_TRY(hi, required_vector(c, "max", dims));
        for (int i = 0; i < dims; ++i)
            if (lo[i] > hi[i])
                return make_error(ErrorCode::out_of_range, N_("\"min\" must not be above \"max\" in any coordinate"), "min");
        const auto outside = [&](const auto& p) {
            const glm::dvec3 q = as_3d(p);
            return glm::length(q - glm::clamp(q, lo, hi));
        };
        const CurveExtreme worst = curve_maximum(curve, outside);
        const double d = std::max(0.0, worst.value);
        const std::string from = point_text(lo, dims), to = point_text(hi, dims);
        CheckResult r;
        r.pass = !(d > 0.0);
        r.measured = d;
        r.measured_text = short_number(d, 4);
        r.feedback = r.pass ? say(N_("The curve stays inside the box from {min} to {max}."), {{"min", from}, {"max", to}})
                            : say(N_("The curve leaves the box from {min} to {max} by {distance} near u = {u}, at {point}. "
                                     "All of it must stay inside."),
                                  {{"min", from}, {"max", to}, {"distance", short_number(d, 4)},
                                   {"u", short_number(worst.u, 3)},
                                   {"point", point_text(as_3d(curve.position(worst.u)), dims)}});
        return r;
    });
}

template <class P>
Result<CheckResult> on_circle(const Json& c, const SceneParts& parts) {
    return with_curve<P>(c, parts, "on_circle", [&](const auto& curve, int dims) -> Result<CheckResult> {
        if (dims != 2) return make_error(ErrorCode::invalid, N_("\"on_circle\" checks a plane curve"), "center");
        SPLINELAB_TRY(center, required_vector(c, "center", 2));
        SPLINELAB_TRY(radius, required_number(c, "radius", 0.0));
        SPLINELAB_TRY(tolerance, required_number(c, "tolerance", 0.0));
        const auto off = [&](const auto& p) { return std::abs(glm::length(as_3d(p) - center) - radius); };
        const CurveExtreme worst = curve_maximum(curve, off);
        const std::string rs = short_number(radius), cs = point_text(center, 2), ts = short_number(tolerance, 6);
        return within(worst.value, tolerance,
                      say(N_("The curve strays {distance} from the circle of radius {radius} around {center} near u = {u} "
                             "(tolerance {tolerance})."),
                          {{"distance", short_number(worst.value, 4)}, {"radius", rs}, {"center", cs},
                           {"u", short_number(worst.u, 3)}, {"tolerance", ts}}),
                      say(N_("The curve lies on the circle of radius {radius} around {center}, within {tolerance}."),
                          {{"radius", rs}, {"center", cs}, {"tolerance", ts}}));
    });
}

template <class P>
Result<double> arc_length_of(const Json& c, const SceneParts& parts) {
    return with_curve<P>(c, parts, "arc_length", [&](const auto& curve, int) -> Result<double> {
        // Piece by piece: |C'| may kink at the joints, never inside a piece.
        double total = 0.0;
        for (std::size_t i = 0; i < curve.piece_count(); ++i) total += arc_length(piece_curve(curve, i), 1e-10);
        return total;
    });
}

template <class P>
Result<Json> measure_point(const Json& c, const SceneParts& parts) {
    return with_curve<P>(c, parts, "point", [&](const auto& curve, int dims) -> Result<Json> {
        SPLINELAB_TRY(u, curve_parameter(c, curve.begin(), curve.end()));
        SPLINELAB_TRY(component, optional_string(c, "component", "x", dims == 3 ? std::vector<std::string>{"x", "y", "z"}
                                                                                : std::vector<std::string>{"x", "y"}));
        return Json(as_3d(curve.position(u))[component[0] - 'x']);
    });
}

template <class P>
Result<Json> measure_tangent(const Json& c, const SceneParts& parts) {
    return with_curve<P>(c, parts, "tangent", [&](const auto& curve, int dims) -> Result<Json> {
        SPLINELAB_TRY(place, read_tangent(c, curve));
        SPLINELAB_TRY(component, optional_string(c, "component", "length",
                                                 dims == 3 ? std::vector<std::string>{"x", "y", "z", "length"}
                                                           : std::vector<std::string>{"x", "y", "length"}));
        if (component == "length") return Json(glm::length(place.vector));
        return Json(place.vector[component[0] - 'x']);
    });
}

SPLINELAB_CURVE_KIND(Result<CheckResult>, point_at);
SPLINELAB_CURVE_KIND(Result<CheckResult>, passes_through);
SPLINELAB_CURVE_KIND(Result<CheckResult>, tangent);
SPLINELAB_CURVE_KIND(Result<CheckResult>, inside);
SPLINELAB_CURVE_KIND(Result<CheckResult>, on_circle);
SPLINELAB_CURVE_KIND(Result<double>, arc_length_of);
SPLINELAB_CURVE_KIND(Result<Json>, measure_point);
SPLINELAB_CURVE_KIND(Result<Json>, measure_tangent);

}  // namespace splinelab::exercise::checks
