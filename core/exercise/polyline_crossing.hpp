// Whether a polyline crosses itself (private to core/exercise): the test
// behind the no_self_loop check, on a segment's samples or on a refined
// subdivision polygon.
#pragma once

#include <cstddef>
#include <limits>
#include <vector>

#include <glm/glm.hpp>

namespace splinelab::exercise::checks {

inline constexpr std::size_t kNoCrossing = std::numeric_limits<std::size_t>::max();

// The lowest index of an edge (points[i] to points[i + 1]) that another,
// non-adjacent edge crosses properly (touching and overlapping do not count),
// or kNoCrossing. `closed`: the last point is the first again, so the first
// and last edges are neighbours.
std::size_t first_crossing_edge(const std::vector<glm::dvec2>& points, bool closed);

}  // namespace splinelab::exercise::checks
