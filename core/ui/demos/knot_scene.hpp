// What the B-spline and NURBS demos draw from a KnotScene beside the knot
// editor widget (ui/knot_editor.hpp): the points' names and labels, and
// span-by-span screen-adaptive sampling of the curve. The knot vectors,
// Boehm insertion and adapted custom knots are values of the state layer.
#pragma once

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "math/knots.hpp"
#include "state/curve_scene.hpp"
#include "state/scenes/knot_edits.hpp"
#include "ui/canvas.hpp"

namespace splinelab::ui {

// The knot computations live in the state layer (state/scenes/knot_edits.hpp).
using state::adapt_custom_knots;
using state::insert_scene_knot;
using state::scene_knots;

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
