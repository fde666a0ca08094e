// The continuity inspector: at each joint of the demo's curve, the measured
// C0/C1/C2 and G1/G2 (math/continuity.hpp), as a table and as marks on the
// canvas, so students see the classes the lecture defines on live curves.
#pragma once

#include "canvas.hpp"
#include "math/piecewise_curve.hpp"

namespace splinelab::ui {

// Table rows in the current ImGui window.
void continuity_table(const PiecewiseCurve<glm::dvec2>& curve, const Theme& theme);
// A small badge at each joint on the canvas with its highest class.
void continuity_marks(Canvas& canvas, const PiecewiseCurve<glm::dvec2>& curve);

// "C2", "C1 G2", "C1", "G2", "G1", "C0" or "gap" (the one word, in the active
// language): the strongest class that holds.
const char* continuity_label(const ContinuityReport& r);

}  // namespace splinelab::ui
