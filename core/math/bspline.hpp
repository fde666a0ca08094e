// B-spline curves of degree 1..7, in 2D and 3D.
//
//   C(u) = sum_i N_(i,p)(u) P_i,   u in the domain [t_p, t_n]   (see knots.hpp)
//
// Evaluation is de Boor's algorithm: on the span of u, repeated linear
// interpolation of the p+1 active control points with ratios of knot
// differences -- the B-spline analogue of de Casteljau, and the construction
// drawn in the lectures. The sum of Cox-de Boor basis values is kept as an
// independent second algorithm.
//
// Domain: every evaluation clamps u into [t_p, t_n] (NaN becomes t_p). On a
// knot the curve is continuous from the right, except at t_n.
//
// Properties the tests check: local support, partition of unity, convex hull
// (C(u) lies in the hull of P_(i-p)..P_i on span i), affine invariance, and
// C^(p-k) continuity at a knot of multiplicity k.
#pragma once

#include <array>
#include <cstddef>
#include <utility>
#include <vector>

#include <glm/glm.hpp>

#include "bounds.hpp"
#include "knots.hpp"
#include "result.hpp"

namespace splinelab {

template <class P>
struct DeBoorTriangle {
    std::size_t span;                    // levels[0] = P_(span-p) .. P_span
    std::vector<std::vector<P>> levels;  // levels[r] has p+1-r points, levels[p][0] = C(u)
};

template <class P>
class BSpline {
public:
    // The knot vector must be for control.size() control points; degree 1..7.
    static Result<BSpline> create(std::vector<P> control, KnotVector knots);
    static Result<BSpline> from_knots(std::vector<P> control, int degree, std::vector<double> knots);
    // Uniform knots t_i = i - p, domain [0, n-p]: every span has unit length.
    static Result<BSpline> uniform(std::vector<P> control, int degree);
    // Clamped knots, domain [0, 1]: the curve interpolates P_0 and P_(n-1).
    static Result<BSpline> open_uniform(std::vector<P> control, int degree);
    // A closed (periodic) curve: the first p control points are repeated at the
    // end and the knots are uniform, so C(0) = C(N) with C^(p-1) continuity at
    // the seam. Domain [0, N] for N >= 3 points; control() then has N+p points.
    static Result<BSpline> closed(const std::vector<P>& control, int degree);

    int degree() const { return knots_.degree(); }
    const std::vector<P>& control() const { return control_; }
    const KnotVector& knots() const { return knots_; }
    double domain_begin() const { return knots_.domain_begin(); }
    double domain_end() const { return knots_.domain_end(); }

    P evaluate(double u) const;            // de Boor, no allocation
    P evaluate_basis_sum(double u) const;  // sum N_(i,p)(u) P_i, for cross-checking
    DeBoorTriangle<P> de_boor_triangle(double u) const;

    // d^k C / du^k at u, by differencing the active control points k times
    // (no allocation). Zero for k > p; k <= 0 gives C(u).
    P derivative_at(double u, int order = 1) const;
    P tangent(double u) const { return derivative_at(u, 1); }

    // C'(u) as a B-spline of degree p-1 on the knots t_1..t_(m-1), with
    //   Q_i = p (P_(i+1) - P_i) / (t_(i+p+1) - t_(i+1))
    // (Q_i = 0 where that knot interval is empty). The derivative of a degree-1
    // curve is the piecewise-constant degree-0 curve.
    BSpline derivative() const;

    Bounds<P> control_bounds() const { return bounds_of(control_); }

private:
    BSpline(std::vector<P> control, KnotVector knots) : control_(std::move(control)), knots_(std::move(knots)) {}
    std::vector<P> control_;
    KnotVector knots_;
};

// The uniform cubic B-spline in matrix form, one segment at a time:
//   C(t) = [t^3 t^2 t 1] M G,   M = 1/6 [-1 3 -3 1; 3 -6 3 0; -3 0 3 0; 1 4 1 0],
// G = (P_i .. P_(i+3))^T, t in [0,1]. Rows of M are returned with the 1/6 applied.
std::array<std::array<double, 4>, 4> uniform_cubic_bspline_matrix();

template <class P>
P evaluate_uniform_cubic_matrix_form(const std::array<P, 4>& geometry, double t);

extern template class BSpline<glm::dvec2>;
extern template class BSpline<glm::dvec3>;

}  // namespace splinelab
