// Natural (global C2) cubic spline interpolation, in 2D and 3D.
//
// The spline passes through points[i] at parameter u_i. Writing each segment
// in Hermite form with unknown knot tangents m_i (derivatives w.r.t. u), C1
// holds by construction, and equal second derivatives at an interior knot give
//
//   h_i m_(i-1) + 2 (h_(i-1) + h_i) m_i + h_(i-1) m_(i+1) = 3 (h_i d_(i-1) + h_(i-1) d_i)
//
// with h_i = u_(i+1) - u_i and d_i = (p_(i+1) - p_i) / h_i: n-2 equations for
// n tangents. The two missing equations are the end conditions:
//   Natural   p''= 0 at both ends:           2 m_0 + m_1 = 3 d_0 (and mirrored)
//   Clamped   given end tangents:            m_0 = T_start, m_(n-1) = T_end
//   Closed    the seam is a knot like any other: a cyclic (periodic) system
//   NotAKnot  p''' continuous at u_1 and u_(n-2), so the first two and the last
//             two segments are one cubic each. The raw condition couples
//             m_0, m_1, m_2; eliminating m_2 with the equation of knot 1 leaves
//               h_1 m_0 + (h_0 + h_1) m_1 = ((3 h_0 + 2 h_1) h_1 d_0 + h_0^2 d_1) / (h_0 + h_1)
//             (and its mirror image), so the matrix stays tridiagonal.
// Every system is solved in O(n) by the Thomas algorithm (cyclic: Sherman-
// Morrison), never by a dense solve. Each coordinate shares one elimination,
// and the rows are assembled as the elimination reaches them, so no matrix is
// stored.
//
// The result is a HermiteSpline (points, tangents, params), so evaluation,
// segments and Bezier conversion are shared with the other Hermite-based
// families. Trading locality for C2 is the lecture's point: moving one point
// changes every segment.
#pragma once

#include <vector>

#include <glm/glm.hpp>

#include "hermite.hpp"
#include "result.hpp"
#include "tridiagonal.hpp"

namespace splinelab {

enum class EndCondition { Natural, Clamped, Closed, NotAKnot };

// Uniform: u_i = i. ChordLength: u_i = total polyline length up to point i,
// so the parameter roughly follows the distance travelled.
enum class Parameterization { Uniform, ChordLength };

// How the spline ends. The tangents are used only by Clamped; they are
// derivatives w.r.t. the spline parameter u (so they scale with the
// parameterisation: with chord length, a unit-speed tangent is a unit vector).
template <class P>
struct SplineEnds {
    EndCondition condition = EndCondition::Natural;
    P start_tangent = P(0.0);
    P end_tangent = P(0.0);
};

// Fewest points each end condition can interpolate.
std::size_t minimum_points(EndCondition condition);

// Knot parameters for the points. For a closed curve there is one more value,
// u_n, the parameter where the loop returns to points[0]. Fails when a chord
// has zero length (coincident consecutive points give a zero interval).
template <class P>
Result<std::vector<double>> cubic_spline_parameters(const std::vector<P>& points, Parameterization kind,
                                                    bool closed);

// Scratch memory reused between builds (interactive dragging, benchmarks):
// the overloads taking one allocate nothing but the result. Contents are
// meaningless between calls.
struct NaturalCubicWorkspace {
    TridiagonalScratch scratch;
};

// The interpolating C2 cubic spline. Points must be finite and at least
// minimum_points(ends.condition) many. A closed curve takes its points without
// repeating the first; the result stores the seam as a repeated first knot.
template <class P>
Result<HermiteSpline<P>> natural_cubic_spline(std::vector<P> points, Parameterization kind,
                                              const SplineEnds<P>& ends = {});
template <class P>
Result<HermiteSpline<P>> natural_cubic_spline(std::vector<P> points, Parameterization kind,
                                              const SplineEnds<P>& ends, NaturalCubicWorkspace& workspace);
// Explicit, strictly increasing parameters: one per point, plus one for the
// closing seam when the curve is closed.
template <class P>
Result<HermiteSpline<P>> natural_cubic_spline(std::vector<P> points, std::vector<double> params,
                                              const SplineEnds<P>& ends = {});
template <class P>
Result<HermiteSpline<P>> natural_cubic_spline(std::vector<P> points, std::vector<double> params,
                                              const SplineEnds<P>& ends, NaturalCubicWorkspace& workspace);

}  // namespace splinelab
