// Curvature of a Hermite spline, the part of C2 a reader can see: a comb on
// the canvas (teeth normal to the curve, as long as κ) and a plot of the
// signed curvature over the parameter with the knots marked, where a jump
// at a knot would show.
#pragma once

#include <vector>

#include "math/hermite.hpp"
#include "ui/canvas.hpp"

namespace splinelab::ui {

// The colour a fraction `t` of the way from `a` to `b`.
ImU32 mix(ImU32 a, ImU32 b, float t);

// Teeth pointing away from the centre of curvature, the longest 15% of the
// size of `points` (the data).
void draw_curvature_comb(Canvas& canvas, const HermiteSpline<glm::dvec2>& spline,
                         const std::vector<glm::dvec2>& points);

// κ(u) per segment (so a jump at a knot would show), knots dotted, the knot
// `hot` (-1: none) highlighted; a closed spline's seam counts as knot 0.
void curvature_plot(const HermiteSpline<glm::dvec2>& spline, bool closed, int hot, const Theme& theme,
                    float ui_scale);

}  // namespace splinelab::ui
