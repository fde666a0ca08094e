// The B-spline demo's canvas pictures: the Bezier conversion step by step,
// local control while dragging, and control points that shrink where a long
// curve crowds them.
#pragma once

#include <vector>

#include <glm/glm.hpp>

#include "knot_scene.hpp"
#include "math/bspline.hpp"
#include "math/bspline_sampling.hpp"
#include "ui/canvas.hpp"
#include "ui/point_editor.hpp"

namespace splinelab::ui {

// The knots to insert, in order, until every breakpoint of the domain (its
// ends included) has multiplicity p.
std::vector<double> bezier_plan(const BSpline<glm::dvec2>& curve);

// The polygon after `step` insertions of the plan; after all of them, each
// Bezier segment's polygon in its own colour.
void draw_bezier_conversion(Canvas& canvas, const BSpline<glm::dvec2>& curve, int step);

struct LocalityCount {
    int changed = 0, total = 0;  // segments moved since the drag began, of all
};

// The curve before the drag (dashed) and the segments that moved, shaded by
// how far; the count is labelled at `dragged` when given.
LocalityCount draw_locality(Canvas& canvas, const BSpline<glm::dvec2>& curve,
                            const PiecewisePolynomial<glm::dvec2>& poly,
                            const PiecewisePolynomial<glm::dvec2>& before, const std::vector<SpanSamples>& spans,
                            const glm::dvec2* dragged);

// n points of a long wavy curve, for the preset that shows drawing stays fast.
std::vector<glm::dvec2> long_curve(std::size_t n);

// The handle size, smaller where the points crowd on screen (long curves).
float crowded_point_radius(const Canvas& canvas, const std::vector<glm::dvec2>& points);

// The control points on screen, labelled up to 60 points; crowded ones are
// drawn only when hot (they stay pickable).
void draw_bspline_points(Canvas& canvas, const std::vector<glm::dvec2>& points, const PointEditor& editor);

}  // namespace splinelab::ui
