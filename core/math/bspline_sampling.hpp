// Fast evaluation of piecewise polynomial curves (B-splines of any degree,
// and any piecewise cubic such as Hermite or natural splines).
//
// de Boor costs O(p^2) per point plus a span search. For drawing and for
// benchmarks the curve is converted once into one polynomial per non-empty
// span, in the power basis of the local parameter
//   C(u) = sum_j c_(k,j) s^j,   s = (u - b_k) / (b_(k+1) - b_k) in [0, 1],
// and then evaluated by Horner's rule. The coefficients come from the right
// derivatives at the span start: c_(k,j) = (b_(k+1) - b_k)^j / j! C^(j)(b_k).
//
// - sample_uniform walks the pieces in order, so there is no per-point search
//   and no allocation: each point is a few multiply-adds.
// - evaluate finds the piece by index arithmetic when the breakpoints are
//   (nearly) uniform, otherwise through a bucket table built once; both are
//   O(1) for reasonable knot vectors.
// Parameters are clamped into the domain [b_0, b_K]; NaN becomes b_0.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "bspline.hpp"
#include "result.hpp"

namespace splinelab {

template <class P>
class PiecewisePolynomial {
public:
    // breaks b_0 < ... < b_K (K >= 1 pieces); coefficients piece by piece,
    // c_(k,0) .. c_(k,degree), so K * (degree + 1) of them. Degree 0..7.
    static Result<PiecewisePolynomial> from_power_coefficients(std::vector<double> breaks, int degree,
                                                               std::vector<P> coefficients);
    // One piece per non-empty span of the domain; cannot fail.
    static PiecewisePolynomial from_bspline(const BSpline<P>& curve);

    int degree() const { return degree_; }
    std::size_t piece_count() const { return breaks_.size() - 1; }
    const std::vector<double>& breaks() const { return breaks_; }
    double domain_begin() const { return breaks_.front(); }
    double domain_end() const { return breaks_.back(); }

    P evaluate(double u) const;
    void evaluate_many(const double* u, std::size_t count, P* out) const;
    // out[i] = C(b_0 + i (b_K - b_0) / (count - 1)), both ends included
    // (count == 1 gives C(b_0)). out must hold count points.
    void sample_uniform(std::size_t count, P* out) const;

private:
    PiecewisePolynomial(std::vector<double> breaks, int degree, std::vector<P> coefficients);
    std::size_t find_piece(double u) const;  // u already clamped

    std::vector<double> breaks_;
    std::vector<double> inverse_length_;  // 1 / (b_(k+1) - b_k)
    std::vector<P> coefficients_;         // stride degree_ + 1
    int degree_;
    bool uniform_;           // piece index by arithmetic, then one correction step
    double index_scale_;     // pieces (or buckets) per unit of u
    std::vector<std::uint32_t> bucket_first_;  // bucket b starts in piece >= bucket_first_[b]
};

extern template class PiecewisePolynomial<glm::dvec2>;
extern template class PiecewisePolynomial<glm::dvec3>;

}  // namespace splinelab
