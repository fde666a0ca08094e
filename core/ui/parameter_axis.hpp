// The parameters of a curve's points as dots on a panel-wide axis, coloured
// like the plot series of the functions they belong to (the Lagrange
// cardinals), with a marker at the current parameter and the ends labelled.
#pragma once

#include <utility>
#include <vector>

#include "theme.hpp"

namespace splinelab::ui {

// Drawn at the ImGui cursor, over `domain` = (start, end).
void parameter_axis(const std::vector<double>& nodes, double marker, std::pair<double, double> domain,
                    const Theme& theme, float ui_scale);

}  // namespace splinelab::ui
