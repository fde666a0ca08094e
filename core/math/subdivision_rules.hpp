// One level of each subdivision rule of subdivision.hpp, on raw point arrays.
// Internal to the library: the caller (SubdivisionCurve) has already checked
// the point count, so every index used here exists.
#pragma once

#include <cstddef>
#include <vector>

#include "subdivision.hpp"

namespace splinelab::detail {

// Writes the level refined from the `count` points at `in` to the front of
// `out` and returns how many points that is (refined_count). `out` grows when
// it is too small for the level (and the room a rule works in), and never
// shrinks, so a buffer kept across calls is value-initialised once rather than
// on every level; the rules themselves index raw pointers, which wasm runs
// markedly faster than vector indexing (BENCHMARKS.md, the subdivision case).
// `in` must not point into `out`.
template <class P>
std::size_t refine_once(const P* in, std::size_t count, bool closed, const SubdivisionRule& rule, std::vector<P>& out);

// The same level refined in place: `points` holds the `count` points of the
// level before and, on return, the refined level. The buffer grows to
// in_place_room points while the level is made, so a caller that reserves
// the room of its last level first refines every level in one allocation.
template <class P>
std::size_t refine_in_place(std::vector<P>& points, std::size_t count, bool closed, const SubdivisionRule& rule);
std::size_t in_place_room(const SubdivisionRule& rule, bool closed, std::size_t count);

// Which points of a level refined from `count` points are edge points, in the
// order the refine functions write them.
std::vector<bool> edge_point_flags(const SubdivisionRule& rule, bool closed, std::size_t count);

}  // namespace splinelab::detail
