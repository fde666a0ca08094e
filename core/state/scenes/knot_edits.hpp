// What follows from a B-spline or NURBS scene's knot fields, as values: the
// knot vector its mode gives, Boehm insertion into the scene, and custom
// knots that follow a new point count or degree. No UI here: the B-spline
// and NURBS demos (ui/demos/bspline_common.hpp) turn the results into edits
// and notices, and build_piecewise takes its knots from scene_knots too.
#pragma once

#include <cstddef>
#include <vector>

#include <glm/glm.hpp>

#include "math/knots.hpp"
#include "state/scenes/bspline.hpp"

namespace splinelab::state {

// The knots the scene's mode gives for its points (closed: the periodic
// uniform knots of the wrapped points), or the reason there are none.
template <class P>
Result<KnotVector> scene_knots(const BSplineScene<P>& scene);

// Boehm insertion of u: one more control point (and weight), the same curve.
// A NURBS scene inserts in homogeneous coordinates (w P, w), where it is a
// plain B-spline. The result has custom knots; closed scenes are refused.
Result<BSplineScene<glm::dvec2>> insert_scene_knot(const BSplineScene<glm::dvec2>& scene, double u);

// Knots for n points of degree p that keep what they can of `old` (a valid
// vector of degree old_p): the same domain, the interior knots (multiplicity
// capped at p), clamped ends; interior knots are added in the middle of the
// longest span or removed from the densest place until the count fits.
// Empty when n < p + 1.
std::vector<double> adapt_custom_knots(const std::vector<double>& old, int old_p, int p, std::size_t n);

}  // namespace splinelab::state
