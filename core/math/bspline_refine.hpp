// Refining a B-spline without changing its shape: knot insertion and the
// decomposition into Bezier segments.
//
// Boehm knot insertion of u (t_k <= u < t_(k+1), u already s times a knot):
// one new control point per affected span,
//   Q_i = (1 - a_i) P_(i-1) + a_i P_i,   a_i = (u - t_i) / (t_(i+p) - t_i),
// for k-p+1 <= i <= k-s; earlier points are kept, later ones shift by one.
//
// Bezier decomposition raises every breakpoint of the domain (its ends
// included) to multiplicity p; then the p+1 control points of each span are
// that span's Bezier control points. to_bezier_segments does it in one sweep
// (NURBS Book A5.6, DecomposeCurve), O(n p^2), not by repeated insertion.
#pragma once

#include <cstddef>
#include <vector>

#include "bezier.hpp"
#include "bspline.hpp"
#include "result.hpp"

namespace splinelab {

// Errors: u not finite, u outside the domain, times < 1, or a resulting
// multiplicity above the degree.
template <class P>
Result<BSpline<P>> insert_knot(const BSpline<P>& curve, double u, int times = 1);

template <class P>
struct BezierPiece {
    double begin;  // the parameter interval of the piece in the B-spline's domain
    double end;
    BezierCurve<P> curve;  // C(begin + s (end - begin)) = curve.evaluate(s)
};

// One piece per non-empty span of the domain, in order.
template <class P>
std::vector<BezierPiece<P>> to_bezier_segments(const BSpline<P>& curve);

// The Bezier control points of one span [t_a, t_(a+1)] alone (p <= a < n,
// t_a < t_(a+1)), less `origin`, written to out[0..p]. By blossoming, point j is
//   f(t_a, ..., t_a, t_(a+1), ..., t_(a+1))   (p-j times t_a, j times t_(a+1)),
// de Boor's recurrence on P_(a-p)..P_a with one argument per level. Local: it
// needs neither clamped ends nor the other spans. O(p^3), no allocation.
// An origin near the span (e.g. P_a) keeps the rounding relative to the span's
// size, not to its distance from 0: the pieces of a long curve far from 0 then
// still agree at their joints to the last bits of their derivatives.
template <class P>
void span_bezier_points(const BSpline<P>& curve, std::size_t a, const P& origin, P* out);

}  // namespace splinelab
