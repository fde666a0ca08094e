// One level of each subdivision rule of subdivision.hpp, on raw point vectors.
// Internal to the library: the caller (SubdivisionCurve) has already checked
// the point count, so every index used here exists.
//
// Each function writes the refined polygon into `out` (resized to
// refined_count; no allocation when `out` already has the capacity) and must
// not be given `out` aliasing `in`.
#pragma once

#include <vector>

#include "subdivision.hpp"

namespace splinelab::detail {

template <class P>
void refine_chaikin(const std::vector<P>& in, bool closed, std::vector<P>& out);

template <class P>
void refine_cubic_bspline(const std::vector<P>& in, bool closed, std::vector<P>& out);

template <class P>
void refine_four_point(const std::vector<P>& in, bool closed, double tension, std::vector<P>& out);

template <class P>
void refine_lane_riesenfeld(const std::vector<P>& in, bool closed, int degree, std::vector<P>& out);

// Dispatches on rule.scheme.
template <class P>
void refine_once(const std::vector<P>& in, bool closed, const SubdivisionRule& rule, std::vector<P>& out);

// Which points of a level refined from `count` points are edge points, in the
// order the refine functions write them.
std::vector<bool> edge_point_flags(const SubdivisionRule& rule, bool closed, std::size_t count);

}  // namespace splinelab::detail
