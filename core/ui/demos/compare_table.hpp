// The compare demo's table cells: what each family's measures
// (compare_measure.hpp) say, in the words of the page's language.
#pragma once

#include <string>
#include <vector>

#include "state/scenes/compare_measure.hpp"

namespace splinelab::ui {

// The continuity column: the state's notation, its two worded cases translated.
std::string continuity_cell(const state::compare::ContinuitySummary& c);
// The three measured cells of one family: through the points, continuity, locality.
std::vector<std::string> measure_cells(const state::compare::FamilyMeasure& m);

}  // namespace splinelab::ui
