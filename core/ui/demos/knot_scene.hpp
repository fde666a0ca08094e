// What the B-spline and NURBS demos compute from a KnotScene beside the knot
// editor widget (ui/knot_editor.hpp): the knot vectors of the three knot
// modes, custom knots that follow a new point count or degree, Boehm
// insertion into the scene, the points' names and labels, and span-by-span
// screen-adaptive sampling of the curve.
#pragma once

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "math/knots.hpp"
#include "state/curve_scene.hpp"
#include "ui/canvas.hpp"

namespace splinelab::ui {

// [SECTION] knot vectors

// The knots the scene's mode gives for its points (closed: the periodic
// uniform knots of the wrapped points), or the reason there are none.
Result<KnotVector> scene_knots(const state::BSplineScene<glm::dvec2>& scene);

// Boehm insertion of u: one more control point (and weight), the same curve.
// A NURBS scene inserts in homogeneous coordinates (w P, w), where it is a
// plain B-spline. The result has custom knots; closed scenes are refused.
Result<state::BSplineScene<glm::dvec2>> insert_scene_knot(const state::BSplineScene<glm::dvec2>& scene, double u);

// Knots for n points of degree p that keep what they can of `old` (a valid
// vector of degree old_p): the same domain, the interior knots (multiplicity
// capped at p), clamped ends; interior knots are added in the middle of the
// longest span or removed from the densest place until the count fits.
// Empty when n < p + 1.
std::vector<double> adapt_custom_knots(const std::vector<double>& old, int old_p, int p, std::size_t n);

// [SECTION] points

// "P0", "P1", ...; a point drawn on top of an earlier one (within 3 pixels of
// its predecessor or of P0, as where a closed-looking curve ends) is named
// with it, "P0 = P8", and gets "" itself, so labels never overprint.
std::vector<std::string> point_names(const View2D& view, const std::vector<glm::dvec2>& points);

// A point's label to its upper right, or lower left near the canvas's right
// edge so it stays readable. radius_px: the drawn point's radius.
void point_label(Canvas& canvas, glm::dvec2 at, const std::string& text, ImU32 color, float radius_px);

// [SECTION] sampling

struct SpanSamples {
    std::size_t span;    // knot span index i (t_i <= u < t_(i+1))
    std::size_t piece;   // index among the non-empty spans of the domain
    std::vector<glm::dvec2> points;
};

// Samples span by span: a span whose p+1 control points are all off screen is
// skipped (the span lies in their convex hull), the others get samples in
// proportion to their control polygon's length on screen. `eval` must be O(1)
// or O(log n) (PiecewisePolynomial), never O(n).
std::vector<SpanSamples> sample_spans(const View2D& view, const KnotVector& knots,
                                      const std::vector<glm::dvec2>& control,
                                      const std::function<glm::dvec2(double)>& eval);

// Draws the samples as few polylines (contiguous spans joined).
void draw_span_samples(Canvas& canvas, const std::vector<SpanSamples>& spans, ImU32 color, float thickness);

}  // namespace splinelab::ui
