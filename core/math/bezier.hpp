// Bezier curves of any degree, in 2D and 3D.
//
//   p(t) = sum_i B_i^n(t) P_i,   B_i^n(t) = C(n,i) t^i (1-t)^(n-i),   t in [0,1]
//
// Evaluation uses de Casteljau's repeated linear interpolation, which is the
// numerically stable form and, level by level, the construction drawn in the
// lectures. The Bernstein sum is kept as an independent second algorithm.
#pragma once

#include <array>
#include <utility>
#include <vector>

#include <glm/glm.hpp>

#include "bounds.hpp"
#include "result.hpp"

namespace splinelab {

// B_i^n(t). Zero outside 0 <= i <= n.
double bernstein(int n, int i, double t);
// All n+1 values B_0^n(t) .. B_n^n(t), computed by the triangle recurrence
// B_i^n = (1-t) B_i^(n-1) + t B_(i-1)^(n-1), so no factorials overflow.
std::vector<double> bernstein_basis(int n, double t);

template <class P>
class BezierCurve {
public:
    // Needs at least one point, all finite. Degree is count - 1.
    static Result<BezierCurve> from_points(std::vector<P> control);

    int degree() const { return static_cast<int>(control_.size()) - 1; }
    const std::vector<P>& control() const { return control_; }

    P evaluate(double t) const;              // de Casteljau
    P evaluate_bernstein(double t) const;    // the Bernstein sum, for cross-checking

    // levels[0] is the control polygon, levels[k] has n+1-k points, and
    // levels[n] holds the single point p(t).
    std::vector<std::vector<P>> de_casteljau_levels(double t) const;

    // p'(t) = n * sum_i B_i^(n-1)(t) (P_(i+1) - P_i): a curve of degree n-1.
    // For degree 0 the derivative is the constant zero curve.
    BezierCurve derivative() const;
    P tangent(double t) const;  // p'(t), not normalised

    // The two halves on [0,t] and [t,1]; their control points are the left and
    // right edges of the de Casteljau triangle.
    std::pair<BezierCurve, BezierCurve> split(double t) const;

    // The same curve with degree n+1:
    //   Q_i = i/(n+1) P_(i-1) + (1 - i/(n+1)) P_i.
    BezierCurve elevated() const;

    // The curve lies inside its control points' bounds (convex hull property).
    Bounds<P> control_bounds() const { return bounds_of(control_); }

private:
    explicit BezierCurve(std::vector<P> control) : control_(std::move(control)) {}
    std::vector<P> control_;
};

// The cubic Bezier basis matrix M of p(t) = [t^3 t^2 t 1] M G, with
// G = (P0 P1 P2 P3)^T, given row by row.
std::array<std::array<double, 4>, 4> cubic_bezier_matrix();

// p(t) evaluated through the matrix form, for a cubic (exactly four points).
template <class P>
P evaluate_cubic_matrix_form(const std::array<P, 4>& geometry, double t);

extern template class BezierCurve<glm::dvec2>;
extern template class BezierCurve<glm::dvec3>;

}  // namespace splinelab
