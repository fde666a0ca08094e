// Knot vectors of B-spline and NURBS curves.
//
// A curve of degree p with n control points P_0..P_(n-1) has m+1 = n+p+1 knots
// t_0 <= t_1 <= ... <= t_m. The basis function N_(i,p) lives on [t_i, t_(i+p+1)),
// and only on the domain [t_p, t_n] do the basis functions sum to one, so that
// interval is where the curve is defined.
//
// Rules enforced by from_values (each broken rule is an error naming it):
//   - degree in 0..kMaxDegree (B-spline factories ask for at least 1; degree 0
//     only arises as the derivative of a degree-1 curve),
//   - exactly n+p+1 knots, all finite, non-decreasing,
//   - no knot value repeated more than p+1 times, interior knots included.
//     A knot of multiplicity k makes the curve C^(p-k) there, so k = p+1 is a
//     break (C^-1). We allow it because the derivative of a C0 curve has such
//     knots, and we want derivative curves to be valid B-splines too.
//   - a non-empty domain, t_p < t_n.
//
// Spans: the span of u is the index i in [p, n-1] with t_i <= u < t_(i+1) and
// t_i < t_(i+1) ("find span", binary search). At the domain end u = t_n the
// last non-empty span is used, so the curve is closed on the right.
#pragma once

#include <cstddef>
#include <string>
#include <utility>
#include <vector>

#include "result.hpp"

namespace splinelab {

inline constexpr int kMaxDegree = 7;

class KnotVector {
public:
    static Result<KnotVector> from_values(std::vector<double> knots, int degree, std::size_t control_count);

    // Uniform (periodic-style) knots t_i = i - p: every span has length 1 and
    // the domain is [0, n-p]. The curve does not reach its end control points.
    static Result<KnotVector> uniform(int degree, std::size_t control_count);

    // Open uniform (clamped) knots: p+1 zeros, equally spaced interior knots,
    // p+1 ones. The domain is [0, 1] and the curve starts at P_0 and ends at P_(n-1).
    static Result<KnotVector> open_uniform(int degree, std::size_t control_count);

    int degree() const { return degree_; }
    std::size_t control_count() const { return knots_.size() - static_cast<std::size_t>(degree_) - 1; }
    const std::vector<double>& values() const { return knots_; }
    double operator[](std::size_t i) const { return knots_[i]; }
    std::size_t size() const { return knots_.size(); }

    double domain_begin() const { return knots_[static_cast<std::size_t>(degree_)]; }
    double domain_end() const { return knots_[control_count()]; }
    // u clamped into [t_p, t_n]; NaN maps to t_p.
    double clamp(double u) const;

    // The span index of clamp(u), see above. O(log n).
    std::size_t find_span(double u) const;
    // How many knots equal u exactly (0 if u is not a knot).
    int multiplicity(double u) const;
    // The distinct knot values inside the open domain (t_p, t_n): the joints
    // between polynomial pieces.
    std::vector<double> interior_breakpoints() const;

private:
    KnotVector(std::vector<double> knots, int degree) : knots_(std::move(knots)), degree_(degree) {}
    std::vector<double> knots_;
    int degree_;
};

// The shared wording of a bad degree, so every family reports it alike.
Error degree_error(int degree, int lowest, int highest);
// A number for an error message: "0.5", "2", "-1.25" (six decimals at most).
std::string format_number(double value);

}  // namespace splinelab
