// Axis-aligned bounds and the 2D convex hull: what drawing code needs to frame
// a curve and what the convex-hull property of Bezier/B-spline curves refers to.
#pragma once

#include <vector>

#include <glm/glm.hpp>

namespace splinelab {

template <class P>
struct Bounds {
    P min;
    P max;
    bool contains(const P& p, double tolerance = 0.0) const {
        for (int i = 0; i < P::length(); ++i) {
            if (p[i] < min[i] - tolerance || p[i] > max[i] + tolerance) return false;
        }
        return true;
    }
};

// Precondition: points is not empty.
template <class P>
Bounds<P> bounds_of(const std::vector<P>& points) {
    Bounds<P> b{points.front(), points.front()};
    for (const P& p : points) {
        b.min = glm::min(b.min, p);
        b.max = glm::max(b.max, p);
    }
    return b;
}

// Andrew's monotone chain. Returns the hull counter-clockwise without repeating
// the first vertex; collinear points on the hull are dropped.
std::vector<glm::dvec2> convex_hull(std::vector<glm::dvec2> points);

// Inside or on the boundary of a counter-clockwise convex polygon.
bool convex_polygon_contains(const std::vector<glm::dvec2>& hull, const glm::dvec2& p,
                             double tolerance = 1e-12);

}  // namespace splinelab
