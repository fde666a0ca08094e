// NURBS: non-uniform rational B-splines, in 2D and 3D.
//
//   C(u) = sum_i N_(i,p)(u) w_i P_i / sum_i N_(i,p)(u) w_i,   w_i > 0
//
// Evaluated as a plain B-spline of the homogeneous points (w_i P_i, w_i) --
// dvec3 for 2D curves, dvec4 for 3D -- followed by the division by w (the
// projection that makes conics exact). With A(u) the first components and
// w(u) the last, the quotient rule gives C' = (A' - w' C) / w.
// Positive weights keep w(u) > 0, so the division is always defined.
// Parameters are clamped into the domain like BSpline (NaN becomes t_p).
//
// Exact conics (degree 2): an arc of angle d between two points on the
// ellipse c + cos(a) U + sin(a) V has its middle control point where the end
// tangents meet, at distance 1/cos(d/2) along the bisector, with weight
// cos(d/2). The full circle as 4 arcs of 90 degrees is the 9-point form
// (weights 1, sqrt(2)/2, ...), as 3 arcs of 120 degrees the 7-point form on a
// circumscribed triangle (weights 1, 1/2, ...).
#pragma once

#include <cstddef>
#include <utility>
#include <vector>

#include <glm/glm.hpp>

#include "knots.hpp"
#include "result.hpp"

namespace splinelab {

template <class P>
class NurbsCurve {
public:
    using Homogeneous = glm::vec<P::length() + 1, double>;

    static Result<NurbsCurve> create(std::vector<P> control, std::vector<double> weights, KnotVector knots);
    static Result<NurbsCurve> from_knots(std::vector<P> control, std::vector<double> weights, int degree,
                                         std::vector<double> knots);
    static Result<NurbsCurve> open_uniform(std::vector<P> control, std::vector<double> weights, int degree);

    int degree() const { return knots_.degree(); }
    const std::vector<P>& control() const { return control_; }
    const std::vector<double>& weights() const { return weights_; }
    const std::vector<Homogeneous>& homogeneous_control() const { return homogeneous_; }
    const KnotVector& knots() const { return knots_; }
    double domain_begin() const { return knots_.domain_begin(); }
    double domain_end() const { return knots_.domain_end(); }

    P evaluate(double u) const;  // homogeneous de Boor, no allocation
    // sum R_i(u) P_i with the rational basis R_i = N_i w_i / sum_j N_j w_j,
    // an independent second algorithm for cross-checking.
    P evaluate_rational_basis(double u) const;
    P tangent(double u) const;  // C'(u) by the quotient rule, not normalised

    // The homogeneous control points and the knots, moved out of a curve that
    // is given up (its other arrays are freed): the piecewise view needs only
    // these, and at 10^6 points a copy would be 32 MB.
    std::pair<std::vector<Homogeneous>, KnotVector> take_homogeneous() && {
        std::vector<P>().swap(control_);
        std::vector<double>().swap(weights_);
        return {std::move(homogeneous_), std::move(knots_)};
    }

private:
    NurbsCurve(std::vector<P> control, std::vector<double> weights, KnotVector knots);
    std::vector<P> control_;
    std::vector<double> weights_;
    std::vector<Homogeneous> homogeneous_;
    KnotVector knots_;
};

// Conics on the "axes" U, V around center: points c + cos(a) U + sin(a) V.
// Orthogonal axes of equal length give a circle, otherwise an ellipse (U, V
// are conjugate semi-diameters). Errors: non-finite input, parallel or zero axes.
template <class P>
Result<NurbsCurve<P>> nurbs_circle_9_point(const P& center, const P& axis_u, const P& axis_v);
template <class P>
Result<NurbsCurve<P>> nurbs_circle_7_point(const P& center, const P& axis_u, const P& axis_v);
// The arc from start_angle to end_angle (radians; negative sweeps run
// clockwise), split into the fewest arcs of at most 90 degrees. The sweep must
// be non-zero and at most a full turn.
template <class P>
Result<NurbsCurve<P>> nurbs_ellipse_arc(const P& center, const P& axis_u, const P& axis_v, double start_angle,
                                        double end_angle);

// 2D conveniences: the circle of the given radius (must be positive).
Result<NurbsCurve<glm::dvec2>> nurbs_circle_9_point(const glm::dvec2& center, double radius);
Result<NurbsCurve<glm::dvec2>> nurbs_circle_7_point(const glm::dvec2& center, double radius);

extern template class NurbsCurve<glm::dvec2>;
extern template class NurbsCurve<glm::dvec3>;

}  // namespace splinelab
