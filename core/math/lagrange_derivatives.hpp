// The exact first and second derivatives of a Lagrange curve's barycentric
// form (defined in lagrange.cpp). Its own header so that the curve's users
// that only evaluate do not depend on it.
#pragma once

#include "lagrange.hpp"

namespace splinelab {

// p(t), p'(t) and p''(t) of a Lagrange curve, from its barycentric form.
template <class P>
struct LagrangeJet {
    P point, first, second;
};
// Exact at every t of the domain, both ends and the nodes included (t is
// clamped like evaluate). Off the nodes the divided differences
// g_i = (p_i - p(t)) / (t_i - t) are interpolated by the same cardinal
// functions, which reproduce polynomials of degree < n exactly:
//   p'(t) = sum_i L_i(t) g_i,   p''(t) = 2 sum_i L_i(t) (g_i - p'(t)) / (t_i - t),
// summed relative to the nearest node so that nothing cancels close to it.
// At a node t_j the differentiation matrix of the barycentric form
// (Berrut & Trefethen 2004, sec. 9) applies:
//   D_ji = (w_i / w_j) / (t_j - t_i),  D_jj = -sum_{i != j} D_ji,
//   p'(t_j) = sum_{i != j} D_ji (p_i - p_j),
//   p''(t_j) = sum_{i != j} 2 D_ji (D_jj - 1 / (t_j - t_i)) (p_i - p_j).
template <class P>
LagrangeJet<P> lagrange_derivatives(const LagrangeCurve<P>& curve, double t);

}  // namespace splinelab
