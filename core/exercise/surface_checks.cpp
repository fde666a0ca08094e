// The surface patch (bezier_surface.hpp: de Casteljau in v, then u; the
// normal dS/du x dS/dv) and the forward-differencing walk
// (forward_difference.hpp), as the two demos draw them.
#include <cmath>

#include "check_kinds.hpp"
#include "math/forward_difference.hpp"

namespace splinelab::exercise::checks {
namespace {

constexpr double kDegreesPerRadian = 57.29577951308232;

Result<const BezierSurface*> patch_of(const SceneParts& parts, const std::string& kind) {
    if (!parts.patch) return wrong_demo(kind, N_("a surface scene"), parts.demo);
    if (!*parts.patch)
        return compose_error(ErrorCode::invalid, "net", N_("the surface cannot be built: {error}"), {},
                             {error_arg("error", parts.patch->failure())});
    return &parts.patch->value();
}

}  // namespace

Result<CheckResult> surface_point(const Json& c, const SceneParts& parts) {
    SPLINELAB_TRY(patch, patch_of(parts, "surface_point"));
    SPLINELAB_TRY(u, required_number(c, "u", 0.0, 1.0));
    SPLINELAB_TRY(v, required_number(c, "v", 0.0, 1.0));
    SPLINELAB_TRY(target, required_vector(c, "target", 3));
    SPLINELAB_TRY(tolerance, required_number(c, "tolerance", 0.0));
    const glm::dvec3 p = patch->evaluate(u, v);
    CheckResult r;
    r.measured = glm::length(p - target);
    r.pass = r.measured <= tolerance * (1.0 + 1e-12);
    r.measured_text = short_number(r.measured, 4);
    const std::string us = short_number(u), vs = short_number(v), ps = point_text(p, 3), ts = short_number(tolerance, 6);
    r.feedback = r.pass ? say(N_("S({u}, {v}) is {point}, within {tolerance} of the target."),
                              {{"u", us}, {"v", vs}, {"point", ps}, {"tolerance", ts}})
                        : say(N_("S({u}, {v}) is {point}, {distance} from the target {target} (tolerance {tolerance})."),
                              {{"u", us}, {"v", vs}, {"point", ps}, {"distance", short_number(r.measured, 4)},
                               {"target", point_text(target, 3)}, {"tolerance", ts}});
    return r;
}

Result<CheckResult> surface_normal(const Json& c, const SceneParts& parts) {
    SPLINELAB_TRY(patch, patch_of(parts, "surface_normal"));
    SPLINELAB_TRY(u, required_number(c, "u", 0.0, 1.0));
    SPLINELAB_TRY(v, required_number(c, "v", 0.0, 1.0));
    SPLINELAB_TRY(direction, required_vector(c, "direction", 3));
    if (!(glm::length(direction) > 0.0))
        return make_error(ErrorCode::out_of_range, N_("\"direction\" must not be the zero vector"), "direction");
    SPLINELAB_TRY(tolerance, optional_number(c, "angle_tolerance", 1.0, 0.0, 90.0));
    const glm::dvec3 n = patch->normal(u, v);
    // A normal's sign depends on the order of u and v: either sign passes.
    const double cosine = std::abs(glm::dot(n, glm::normalize(direction)));
    CheckResult r;
    r.measured = kDegreesPerRadian * std::acos(std::clamp(cosine, 0.0, 1.0));
    r.pass = r.measured <= tolerance + 1e-9;
    r.measured_text = degrees_text(r.measured);
    const std::string us = short_number(u), vs = short_number(v), ns = point_text(n, 3), ts = degrees_text(tolerance);
    r.feedback = r.pass ? say(N_("The normal at ({u}, {v}) is {normal}, within {tolerance} of the direction."),
                              {{"u", us}, {"v", vs}, {"normal", ns}, {"tolerance", ts}})
                        : say(N_("The normal at ({u}, {v}) is {normal}, {angle} from the direction {direction} (tolerance "
                                 "{tolerance})."),
                              {{"u", us}, {"v", vs}, {"normal", ns}, {"angle", degrees_text(r.measured)},
                               {"direction", point_text(direction, 3)}, {"tolerance", ts}});
    return r;
}

Result<double> walk_error_of(const Json&, const SceneParts& parts) {
    if (!parts.forward) return wrong_demo("walk_error", N_("a forward-differencing scene"), parts.demo);
    const state::ForwardDifferencingScene& s = *parts.forward;
    SPLINELAB_TRY(walk, record_forward_difference_walk(CubicPowerBasis<glm::dvec2>::from_bezier(s.points),
                                                       std::size_t(s.steps), s.precision));
    return walk.samples.back().error;
}

}  // namespace splinelab::exercise::checks
