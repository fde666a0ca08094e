// The conic a NURBS preset reproduces, as the "reference" field of the
// nurbs state: reading and writing it, the error of a curve against it, and
// its dashed outline with that error on the canvas.
#pragma once

#include <optional>

#include <glm/glm.hpp>

#include "math/nurbs.hpp"
#include "math/result.hpp"
#include "state/json_fields.hpp"
#include "ui/canvas.hpp"

namespace splinelab::ui {

// The conic c + cos(a) U + sin(a) V a preset was built from.
struct Conic {
    glm::dvec2 center, axis_u, axis_v;
};

state::Json conic_json(const Conic& c);
// The optional "reference" field {"center", "axis_u", "axis_v"}.
Result<std::optional<Conic>> read_reference(const state::Json& fields);

// Equal, perpendicular axes.
bool is_circle(const Conic& r);
// The largest | |(a, b)| - 1 | over the curve, where C = c + a U + b V:
// the radial distance for a circle (times its radius), in units of the
// semi-axes for an ellipse.
double conic_error(const NurbsCurve<glm::dvec2>& curve, const Conic& r);

// The true conic dashed, and the curve's error in the canvas's corner.
void draw_reference(Canvas& canvas, const NurbsCurve<glm::dvec2>& c, const Conic& r);

}  // namespace splinelab::ui
