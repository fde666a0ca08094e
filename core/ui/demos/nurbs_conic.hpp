// The conic a NURBS preset reproduces, on the canvas: its dashed outline and
// the curve's error against it.
#pragma once

#include <glm/glm.hpp>

#include "state/scenes/nurbs_reference.hpp"
#include "ui/canvas.hpp"

namespace splinelab::ui {

// The conic and its reading, writing and error are the state format's
// (state/scenes/nurbs_reference.hpp).
using state::Conic;
using state::conic_error;
using state::conic_json;
using state::is_circle;
using state::read_reference;

// The true conic dashed, and the curve's error in the canvas's corner.
void draw_reference(Canvas& canvas, const NurbsCurve<glm::dvec2>& c, const Conic& r);

}  // namespace splinelab::ui
