// The measurements behind the compare demo's table: the lecture's spline
// desiderata (interpolation, continuity, local control) measured on the
// user's own points rather than quoted.
//
//   interpolation  max over the input points of the distance to the curve
//                  (closest_point); ~0 exactly when the family interpolates.
//   continuity     the weakest class over the curve's joints
//                  (PiecewiseCurve::joints); one polynomial piece has none.
//   locality       move one point by a small offset and count the pieces whose
//                  samples changed: a local family changes a few, a global one
//                  changes them all.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "math/piecewise_curve.hpp"
#include "math/result.hpp"
#include "state/limits.hpp"

namespace splinelab::state::compare {

enum class Family { lagrange, catmull_rom, centripetal, natural, bspline, bezier };

struct FamilyInfo {
    Family family;
    const char* id;     // in the state document's "families"
    const char* label;  // legend
    const char* short_label;  // table, and the legend on a small canvas
    int color_light;    // theme series index in the light theme
    int color_dark;     // and in the dark one (whose series has yellows like the points)
};

// Every family, in legend order.
const std::vector<FamilyInfo>& all_families();
const FamilyInfo& family_info(Family family);
std::optional<Family> family_from_id(const std::string& id);

// Lagrange and Bezier are built up to limits::kMaxCompareLagrangePoints and
// kMaxCompareBezierPoints points, the interpolation error is measured up to
// limits::kMaxMeasuredPoints (core/state/limits.hpp).

// The family's curve through (or controlled by) the points, as the common
// piecewise view: Lagrange on equispaced nodes, Catmull-Rom (uniform, and
// centripetal with the Barry-Goldman tangents, reflected end phantoms),
// natural cubic (uniform parameters), open-uniform cubic B-spline (degree
// lowered for fewer than 4 points), one Bezier curve of all the points.
Result<PiecewiseCurve<glm::dvec2>> build_family(Family family, const std::vector<glm::dvec2>& points);

// Max distance from each point to the curve (0 for no points).
double interpolation_error(const PiecewiseCurve<glm::dvec2>& curve, const std::vector<glm::dvec2>& points);

// The weakest continuity over the joints. Levels: -1 gap, 0, 1, 2 (C^k resp. G^k).
struct ContinuitySummary {
    std::size_t joints = 0;  // 0: one polynomial piece, C-infinity
    int parametric = 2;      // weakest C^k
    int geometric = 2;       // weakest G^k
};
ContinuitySummary weakest_continuity(const PiecewiseCurve<glm::dvec2>& curve);
// "C∞ (1 piece)", "C2", "C1", "C1, G2", "C0, G1", "C0", "gap".
std::string continuity_text(const ContinuitySummary& summary);

struct PieceChanges {
    std::size_t changed = 0;
    std::size_t total = 0;
    std::vector<bool> piece_changed;  // one per piece of `after`
};
// Pieces of `after` whose samples (at fixed fractions of each piece's own
// parameter interval) differ from the same piece of `before` by more than
// `tolerance`. Different piece counts mean every piece changed.
PieceChanges changed_pieces(const PiecewiseCurve<glm::dvec2>& before, const PiecewiseCurve<glm::dvec2>& after,
                            double tolerance);

// The size of the picture, for relative tolerances and offsets (>= 1e-12).
double picture_scale(const std::vector<glm::dvec2>& points);

// Moves points[index] by `offset` virtually, rebuilds the family's curve and
// counts the changed pieces.
Result<PieceChanges> measure_locality(Family family, const std::vector<glm::dvec2>& points, std::size_t index,
                                      glm::dvec2 offset);

// One row of the table.
struct FamilyMeasure {
    Family family = Family::lagrange;
    std::string error;                  // the curve could not be built (then nothing else is set)
    Error failure = {};                 // the same as an Error, for i18n::error_text where it is shown
    bool interpolation_measured = false;  // false above limits::kMaxMeasuredPoints
    double interpolation_error = 0.0;
    bool interpolates = false;          // error <= 1e-9 * picture scale
    ContinuitySummary continuity;
    PieceChanges locality;              // moving points[moved_index]
};
// The virtual move is 5% of the picture scale, diagonally.
FamilyMeasure measure_family(Family family, const std::vector<glm::dvec2>& points, std::size_t moved_index);

}  // namespace splinelab::state::compare
