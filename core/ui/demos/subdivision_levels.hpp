// What the subdivision demo builds from its scene for drawing: every level
// up to the requested one (within a budget of drawn points), and the limit
// curve at a sampling density, exact where the scheme has a closed form
// (a uniform B-spline) and a deep refinement where it has none.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "state/limits.hpp"
#include "math/subdivision.hpp"
#include "state/curve_scene.hpp"
#include "ui/view.hpp"

namespace splinelab::ui {

constexpr int kMaxSubdivisionLevel = state::limits::kMaxSubdivisionLevels;

// The texts (error, guard_note, note) are in the locale active when built.
struct SubdivisionLevels {
    std::string error;  // too few points or another refusal: nothing to draw
    std::optional<SubdivisionCurve<glm::dvec2>> curve;
    std::vector<SubdivisionLevel<glm::dvec2>> levels;
    int shown = 0;           // deepest level drawn (<= scene.levels)
    std::string guard_note;  // why fewer levels than requested are drawn
};
SubdivisionLevels build_levels(const state::SubdivisionScene<glm::dvec2>& scene);

struct SubdivisionLimit {
    std::vector<glm::dvec2> points;
    bool exact = false;
    std::string note;  // how the limit was made, for the panel
};
SubdivisionLimit build_limit(const SubdivisionCurve<glm::dvec2>& curve, const state::SubdivisionScene<glm::dvec2>& scene,
                             int per_span);

// Deep levels put many points within one pixel; thick anti-aliased lines
// through sub-pixel segments bulge at their joins, so points closer than
// half a pixel to the last kept one are dropped (the last point is kept).
std::vector<glm::dvec2> thinned(const View2D& view, const std::vector<glm::dvec2>& points);

}  // namespace splinelab::ui
