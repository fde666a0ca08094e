// The figure the Bezier demo draws at the marked parameter of one curve:
// de Casteljau's triangle level by level, the two halves a split at t gives,
// and the tangent p'(t) drawn at 1/n of its length.
#pragma once

#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "math/bezier.hpp"
#include "ui/canvas.hpp"

namespace splinelab::ui {

struct BezierFigure {
    bool construction = true, split = false, tangent = true;
};

// The Bernstein basis B₀ⁿ … Bₙⁿ over [0, 1] with a marker at t (and one
// function highlighted, -1 none), as a panel plot.
void bernstein_plot(const Canvas& canvas, std::string title, int n, double t, int highlight = -1);

// Explains a curve of one point, or of control points all in one place.
void degenerate_curve_notice(Canvas& canvas, const std::vector<glm::dvec2>& points);

void draw_bezier_figure(Canvas& canvas, const BezierCurve<glm::dvec2>& curve, double t, const std::string& label,
                        BezierFigure shown);

}  // namespace splinelab::ui
