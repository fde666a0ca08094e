// The "reference" field of the nurbs state format: the conic a preset
// reproduces, read and written with the format's messages, and the error of
// a curve against it (what the NURBS demo draws and reports, ui/demos/nurbs_conic.hpp).
#pragma once

#include <optional>

#include <glm/glm.hpp>

#include "math/nurbs.hpp"
#include "math/result.hpp"
#include "state/json_fields.hpp"

namespace splinelab::state {

// The conic c + cos(a) U + sin(a) V a preset was built from.
struct Conic {
    glm::dvec2 center, axis_u, axis_v;
};

Json conic_json(const Conic& c);
// The optional "reference" field {"center", "axis_u", "axis_v"}.
Result<std::optional<Conic>> read_reference(const Json& fields);

// Equal, perpendicular axes.
bool is_circle(const Conic& r);
// The largest | |(a, b)| - 1 | over the curve, where C = c + a U + b V:
// the radial distance for a circle (times its radius), in units of the
// semi-axes for an ellipse.
double conic_error(const NurbsCurve<glm::dvec2>& curve, const Conic& r);

}  // namespace splinelab::state
