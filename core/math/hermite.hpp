// Cubic Hermite curves and multi-segment Hermite splines, in 2D and 3D.
//
// A segment is fixed by its end points and end tangents (the lecture's four
// constraints p(0), p(1), p'(0), p'(1)). Solving for p(t) = a t^3 + b t^2 + c t + d
// gives the blend of the four Hermite basis functions
//
//   p(t) = H0(t) p0 + H1(t) p1 + H2(t) m0 + H3(t) m1,   t in [0,1]
//   H0 = 2t^3 - 3t^2 + 1    H1 = -2t^3 + 3t^2
//   H2 = t^3 - 2t^2 + t     H3 = t^3 - t^2
//
// i.e. p(t) = [t^3 t^2 t 1] M_H G with G = (p0 p1 m0 m1)^T (lecture order).
// The same cubic as a Bezier curve has b0 = p0, b1 = p0 + m0/3,
// b2 = p1 - m1/3, b3 = p1, because a cubic Bezier has p'(0) = 3 (b1 - b0).
//
// A spline pieces segments together at knots that share a point and a tangent,
// which makes it C1 by construction. Natural cubic and cardinal/Catmull-Rom
// splines differ only in how they choose the tangents, so they all produce a
// HermiteSpline.
#pragma once

#include <array>
#include <optional>
#include <cstddef>
#include <utility>
#include <vector>

#include <glm/glm.hpp>

#include "result.hpp"

namespace splinelab {

// H0..H3 at t (order p0, p1, m0, m1), their first and their second derivatives.
std::array<double, 4> hermite_basis(double t);
std::array<double, 4> hermite_basis_derivative(double t);
std::array<double, 4> hermite_basis_second_derivative(double t);

// M_H of p(t) = [t^3 t^2 t 1] M_H (p0 p1 m0 m1)^T, row by row: the inverse of
// the 4x4 constraint matrix from the lecture's derivation.
std::array<std::array<double, 4>, 4> hermite_matrix();

// One cubic on the local parameter t in [0,1]; m0, m1 are d/dt at the ends.
// Parameters outside [0,1] are clamped; NaN maps to 0.
template <class P>
struct CubicHermite {
    P p0;
    P p1;
    P m0;
    P m1;

    P evaluate(double t) const;
    P derivative(double t) const;         // dp/dt
    P second_derivative(double t) const;  // d2p/dt2

    // Exact: the control points of the same cubic.
    std::array<P, 4> to_bezier() const;
    static CubicHermite from_bezier(const std::array<P, 4>& b);
};

// The segment spanning a global parameter interval of length h > 0, where the
// tangents g0, g1 are derivatives w.r.t. the global parameter u = u0 + h t.
// By the chain rule dp/dt = h dp/du, so the local tangents are h g0 and h g1.
template <class P>
CubicHermite<P> hermite_on_interval(const P& p0, const P& p1, const P& g0, const P& g1, double h);

// p(t) evaluated through the matrix form, for cross-checking the basis blend.
template <class P>
P evaluate_hermite_matrix_form(const std::array<P, 4>& geometry, double t);

// Where a global parameter falls: segment index and local t in [0,1].
struct SegmentLocation {
    std::size_t index;
    double t;
};

// A C1 piecewise cubic through points[i] at params[i] with tangent tangents[i]
// (a derivative w.r.t. the global parameter u). Segment i spans
// [params[i], params[i+1]]. A closed curve is stored with its first knot
// repeated at the end (same point, same tangent).
template <class P>
class HermiteSpline {
public:
    // Uniform knots 0, 1, ..., n-1: every segment has unit length.
    static Result<HermiteSpline> from_tangents(std::vector<P> points, std::vector<P> tangents);
    // Needs >= 2 points, one tangent and one parameter per point, all finite,
    // parameters strictly increasing.
    static Result<HermiteSpline> from_tangents(std::vector<P> points, std::vector<P> tangents,
                                               std::vector<double> params);

    const std::vector<P>& points() const { return points_; }
    const std::vector<P>& tangents() const { return tangents_; }
    const std::vector<double>& params() const { return params_; }

    std::size_t segment_count() const { return points_.size() - 1; }
    double domain_start() const { return params_.front(); }
    double domain_end() const { return params_.back(); }

    // u is clamped to [domain_start, domain_end]; NaN maps to domain_start.
    // A knot belongs to the segment that starts there (the last knot to the
    // last segment). O(log n), no allocation.
    SegmentLocation locate(double u) const;

    // Derivatives are w.r.t. the global parameter u.
    P evaluate(double u) const;
    P derivative(double u) const;
    P second_derivative(double u) const;

    // Segment i on its local parameter (tangents already scaled by its length).
    // Precondition: i < segment_count().
    CubicHermite<P> segment(std::size_t i) const;

    // Exact cubic Bezier control points, one array per segment.
    std::vector<std::array<P, 4>> to_bezier_segments() const;

private:
    HermiteSpline(std::vector<P> points, std::vector<P> tangents, std::vector<double> params)
        : points_(std::move(points)), tangents_(std::move(tangents)), params_(std::move(params)) {}
    std::vector<P> points_;
    std::vector<P> tangents_;
    std::vector<double> params_;
};

// Where a planar segment crosses itself (two edges of its polyline of 40
// samples cross properly), if it does: the loop a large tangent ties into a
// short chord. Sampled densely enough for a teaching figure, not a proof.
std::optional<glm::dvec2> segment_self_crossing(const CubicHermite<glm::dvec2>& segment);

extern template struct CubicHermite<glm::dvec2>;
extern template struct CubicHermite<glm::dvec3>;
extern template class HermiteSpline<glm::dvec2>;
extern template class HermiteSpline<glm::dvec3>;

}  // namespace splinelab
