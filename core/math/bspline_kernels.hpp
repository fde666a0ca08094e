// The allocation-free inner algorithms of B-spline evaluation, shared by
// BSpline<P> (points) and NurbsCurve<P> (homogeneous points w*P, w).
//
// All kernels work on one span i: c points at the p+1 control points
// P_(i-p)..P_i that are non-zero there, and t points at knot t_(i-p), so that
// local indices stay small (t[0] .. t[2p+1]). V is any GLM vector type.
#pragma once

#include <array>
#include <cstddef>

#include "knots.hpp"

namespace splinelab::detail {

// Local knots t_(i-p) ..: the first knot the span's control points depend on.
inline const double* span_knots(const KnotVector& knots, std::size_t span) {
    return knots.values().data() + (span - static_cast<std::size_t>(knots.degree()));
}

// de Boor on d[0..q] (overwritten): level r replaces d[j] by
//   (1 - a) d[j-1] + a d[j],   a = (u - t_j) / (t_(j+q+1-r) - t_j),
// for j = q down to r; d[q] ends as the point. Every denominator spans the
// non-empty span, so it is positive.
template <class V>
V de_boor_kernel(V* d, const double* t, int q, double u) {
    for (int r = 1; r <= q; ++r) {
        for (int j = q; j >= r; --j) {
            const double a = (u - t[j]) / (t[j + q + 1 - r] - t[j]);
            d[j] = (1.0 - a) * d[j - 1] + a * d[j];
        }
    }
    return d[q];
}

// The k-th derivative at u: difference the local control points k times,
//   Q_j <- (p-l+1) (Q_(j+1) - Q_j) / (t_(j+p+1) - t_(j+l)),   level l = 1..k,
// which are the control points of the derivative curve (degree p-k, knots
// shifted by k), then run de Boor on them.
template <class V>
V derivative_kernel(const V* c, const double* t, int p, int k, double u) {
    if (k > p) return V(0.0);
    std::array<V, kMaxDegree + 1> d;
    for (int j = 0; j <= p; ++j) d[static_cast<std::size_t>(j)] = c[j];
    V* q = d.data();
    for (int l = 1; l <= k; ++l) {
        for (int j = 0; j <= p - l; ++j) q[j] = double(p - l + 1) * (q[j + 1] - q[j]) / (t[j + p + 1] - t[j + l]);
    }
    return de_boor_kernel(q, t + k, p - k, u);
}

template <class V>
V de_boor_point(const V* c, const double* t, int p, double u) {
    std::array<V, kMaxDegree + 1> d;
    for (int j = 0; j <= p; ++j) d[static_cast<std::size_t>(j)] = c[j];
    return de_boor_kernel(d.data(), t, p, u);
}

}  // namespace splinelab::detail
