// The interpolating cubic B-spline: control points chosen so that a uniform
// cubic B-spline passes through given points Q_0..Q_n at u = 0, 1, ..., n.
//
// At a knot a uniform cubic is (P_(i-1) + 4 P_i + P_(i+1)) / 6, so the control
// points solve the tridiagonal system
//   P_(i-1) + 4 P_i + P_(i+1) = 6 Q_i.
// Open curves use natural end conditions (C'' = 0 at both ends), which give
// P_0 = Q_0 and P_n = Q_n; the phantom points 2 P_0 - P_1 and 2 P_n - P_(n-1)
// complete the control polygon. Closed curves wrap the system around (cyclic,
// Sherman-Morrison) and the result is a closed() B-spline, C2 everywhere.
//
// The parametrisation is uniform, so repeated or coincident points are not a
// degenerate problem (the solve stays diagonally dominant); they are accepted.
#pragma once

#include <vector>

#include "bspline.hpp"
#include "result.hpp"

namespace splinelab {

// At least 2 finite points. Domain [0, n]; C(i) = Q_i.
template <class P>
Result<BSpline<P>> interpolate_cubic_bspline(const std::vector<P>& points);

// At least 3 finite points. Domain [0, N]; C(i) = Q_i and C(N) = Q_0.
template <class P>
Result<BSpline<P>> interpolate_cubic_bspline_closed(const std::vector<P>& points);

}  // namespace splinelab
