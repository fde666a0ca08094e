// Polynomial (Lagrange) interpolation: the one curve of degree n through n+1
// points p_i at distinct parameters t_i,
//
//   p(t) = sum_i L_i(t) p_i,   L_i(t) = prod_{k != i} (t - t_k) / (t_i - t_k),
//
// where the cardinal functions L_i are 1 at t_i and 0 at every other node.
// Evaluation uses the barycentric form (second kind, Berrut & Trefethen 2004):
//
//   w_i = 1 / prod_{k != i} (t_i - t_k)                      (once, O(n^2))
//   p(t) = sum_i [w_i / (t - t_i)] p_i / sum_i [w_i / (t - t_i)]   (O(n))
//
// which is the same polynomial, numerically stable, and exact at the nodes.
// The lecture's point: high degrees oscillate near the ends (Runge), which
// equispaced nodes show and Chebyshev nodes avoid.
#pragma once

#include <array>
#include <cstddef>
#include <utility>
#include <vector>

#include <glm/glm.hpp>

#include "result.hpp"

namespace splinelab {

enum class NodeSpacing {
    Equispaced,   // t_i = i / n
    Chebyshev,    // Chebyshev extreme points, both ends included (see chebyshev_nodes)
    ChordLength,  // cumulative chord length, normalised to [0,1]
};

// count parameters a, a + (b-a)/(count-1), ..., b. count == 1 gives {a}.
std::vector<double> equispaced_nodes(std::size_t count, double a = 0.0, double b = 1.0);
// Chebyshev points of the second kind mapped to [a,b], ascending:
//   t_k = (a+b)/2 - (b-a)/2 cos(k pi / (count-1)).
// They cluster towards the ends, which keeps the Lebesgue constant growing
// only logarithmically; unlike the roots they include a and b, so the curve
// starts and ends at the first and last point. count == 1 gives {(a+b)/2}.
std::vector<double> chebyshev_nodes(std::size_t count, double a = 0.0, double b = 1.0);
// t_0 = 0, t_i = t_(i-1) + |p_i - p_(i-1)|, divided by the total length.
// Fails when consecutive points coincide (two equal parameters).
template <class P>
Result<std::vector<double>> chord_length_nodes(const std::vector<P>& points);

// The lecture's three-point quadratic through p0, p1, p2 at t = 0, 1/2, 1:
//   p(t) = 2(1/2 - t)(1 - t) p0 + 4t(1 - t) p1 + 2t(t - 1/2) p2.
std::array<double, 3> three_point_quadratic_basis(double t);
template <class P>
P evaluate_three_point_quadratic(const P& p0, const P& p1, const P& p2, double t);

template <class P>
class LagrangeCurve {
public:
    // Needs >= 2 points and one parameter per point, all finite and pairwise
    // distinct (any order). Coincident points are fine; equal parameters are
    // not, as they make the interpolation conditions contradictory.
    static Result<LagrangeCurve> from_points(std::vector<P> points, std::vector<double> params);
    // Parameters on [0,1] chosen by spacing.
    static Result<LagrangeCurve> from_points(std::vector<P> points, NodeSpacing spacing);

    int degree() const { return static_cast<int>(points_.size()) - 1; }
    const std::vector<P>& points() const { return points_; }
    const std::vector<double>& params() const { return params_; }
    // Barycentric weights, rescaled by a common factor (which cancels in the
    // formula) so they neither overflow nor underflow for many nodes.
    const std::vector<double>& weights() const { return weights_; }
    double domain_start() const { return domain_start_; }
    double domain_end() const { return domain_end_; }

    // t is clamped to [min t_i, max t_i]; NaN maps to the start. At a node the
    // data point is returned exactly.
    P evaluate(double t) const;

    // All L_0(t) .. L_n(t), e.g. for plotting the cardinal functions. They sum
    // to one. The second overload reuses out's storage.
    std::vector<double> cardinal_functions(double t) const;
    void cardinal_functions(double t, std::vector<double>& out) const;

private:
    LagrangeCurve(std::vector<P> points, std::vector<double> params, std::vector<double> weights);
    std::size_t nearest_node(double t) const;
    double scaled_term(std::size_t j, std::size_t k, double t) const;
    double clamp_to_domain(double t) const;

    std::vector<P> points_;
    std::vector<double> params_;
    std::vector<double> weights_;
    double domain_start_;
    double domain_end_;
};

extern template class LagrangeCurve<glm::dvec2>;
extern template class LagrangeCurve<glm::dvec3>;

}  // namespace splinelab
