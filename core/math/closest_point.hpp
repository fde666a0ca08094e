// The closest point of a curve to a query point, for picking and snapping.
//
// A minimum of g(u) = |p(u) - q|^2 / 2 inside the domain is a root of
//   f(u) = (p(u) - q) . p'(u),   f'(u) = |p'(u)|^2 + (p(u) - q) . p''(u).
// Newton's method finds it fast but only near a good start and may run to a
// maximum, so: sample the curve coarsely, and refine every sampled local
// minimum by Newton kept inside the bracket of its two neighbouring samples
// (bisection when a step would leave it). Brackets are clipped to the domain,
// so a query beyond an end gets that end. Curves without second_derivative
// use the Gauss-Newton slope f' ~ |p'|^2.
//
// The curve interface is the one of arc_length.hpp. Features narrower than the
// sample spacing can be missed; raise `samples` for very wiggly curves.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <type_traits>
#include <utility>

#include <glm/glm.hpp>

#include "arc_length.hpp"

namespace splinelab {

template <class P>
struct ClosestPoint {
    double parameter;
    P point;
    double distance;
};

namespace detail {

template <class C, class = void>
struct has_second_derivative : std::false_type {};
template <class C>
struct has_second_derivative<C, std::void_t<decltype(std::declval<const C&>().second_derivative(0.0))>>
    : std::true_type {};

// Safeguarded Newton for the root of f in [lo, hi] from `start`; offers the
// converged point to `best`. Returning the final iterate, not the nearest point
// visited, matters: g is flat at its minimum, so distances cannot tell
// parameters apart below about sqrt(machine epsilon), while the root of f can.
template <class Curve, class P>
void refine_closest(const Curve& curve, const P& query, double lo, double hi, double start,
                    ClosestPoint<P>& best) {
    const double resolution = 1e-15 * std::max(1.0, std::abs(curve.domain_end() - curve.domain_start()));
    double u = start;
    double previous_u = std::numeric_limits<double>::quiet_NaN(), previous_f = 0.0;
    for (int iteration = 0; iteration < 60; ++iteration) {
        const P offset = curve.position(u) - query;
        const P d1 = curve.derivative(u);
        const double f = glm::dot(offset, d1);
        if (f > 0.0) {
            hi = u;  // g increases here: the minimum lies to the left
        } else if (f < 0.0) {
            lo = u;
        } else {
            break;
        }
        double slope = glm::dot(d1, d1);  // Gauss-Newton
        if constexpr (has_second_derivative<Curve>::value) {
            const double full = slope + glm::dot(offset, curve.second_derivative(u));
            if (full > 0.0) slope = full;
        } else if (std::isfinite(previous_u) && u != previous_u) {
            const double secant = (f - previous_f) / (u - previous_u);
            if (secant > 0.0) slope = secant;
        }
        previous_u = u;
        previous_f = f;
        const double newton = slope > 0.0 ? u - f / slope : lo - 1.0;
        const double next = (newton > lo && newton < hi) ? newton : 0.5 * (lo + hi);
        if (!(std::abs(next - u) > resolution) || !(hi - lo > resolution)) {
            u = next;
            break;
        }
        u = next;
    }
    const P p = curve.position(u);
    const double dist = glm::length(p - query);
    if (dist < best.distance) best = {u, p, dist};
}

}  // namespace detail

// The point of the curve nearest to `query` (ties: the lowest parameter).
// samples (at least 2) is the number of coarse intervals. No allocation.
// A non-finite query gives the domain start with a NaN distance.
template <class Curve, class P>
ClosestPoint<P> closest_point(const Curve& curve, const P& query, std::size_t samples = 64) {
    samples = std::max<std::size_t>(samples, 2);
    const double u0 = curve.domain_start(), u1 = curve.domain_end();
    const auto at = [&](std::size_t k) { return k >= samples ? u1 : u0 + (u1 - u0) * double(k) / double(samples); };
    const auto distance_at = [&](std::size_t k) { return glm::length(curve.position(at(k)) - query); };

    const P start = curve.position(u0);
    ClosestPoint<P> best{u0, start, glm::length(start - query)};
    if (!std::isfinite(best.distance)) return best;
    // Slide a window of three samples; a sample no farther than both neighbours starts a refinement.
    double before = std::numeric_limits<double>::infinity();
    double here = best.distance;
    for (std::size_t k = 0; k <= samples; ++k) {
        const double after = k < samples ? distance_at(k + 1) : std::numeric_limits<double>::infinity();
        if (here <= before && here <= after) {
            detail::refine_closest(curve, query, at(k == 0 ? 0 : k - 1), at(k + 1), at(k), best);
        }
        before = here;
        here = after;
    }
    return best;
}

}  // namespace splinelab
