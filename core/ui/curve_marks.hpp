// What the curve demos draw on a curve besides its handles: the marked
// point p(t), and the levels of a point construction (de Casteljau's and de
// Boor's triangles), each level in its own series colour.
#pragma once

#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "canvas.hpp"

namespace splinelab::ui {

// The marked point of a curve, p(t), in the marker colour with its name (not
// a handle: it follows the parameter, not the mouse).
void draw_curve_point(Canvas& canvas, glm::dvec2 at, const std::string& name, glm::dvec2 label_offset = {8, 22});

// Levels 1.. of a triangle scheme (level 0 is the control polygon, already
// drawn): level k holds the points after k rounds of interpolation.
void draw_construction_levels(Canvas& canvas, const std::vector<std::vector<glm::dvec2>>& levels);

}  // namespace splinelab::ui
