// Screen-adaptive tessellation: enough samples that chords stay a few pixels
// long at the current zoom, and no more.
#pragma once

#include <algorithm>
#include <cmath>
#include <vector>

#include <glm/glm.hpp>

#include "math/bounds.hpp"
#include "view.hpp"

namespace splinelab::ui {

// Length of the control polygon on screen bounds the curve's length for
// Bezier/B-spline curves (variation diminishing), so it sizes the sampling.
inline int samples_for_polygon(const View2D& view, const std::vector<glm::dvec2>& polygon, double px_per_sample = 3.0,
                               int min_samples = 8, int max_samples = 8192) {
    double len = 0;
    for (std::size_t i = 1; i < polygon.size(); ++i) len += glm::length(polygon[i] - polygon[i - 1]);
    const double px = len * view.pixels_per_unit();
    if (!std::isfinite(px)) return min_samples;
    return std::clamp(static_cast<int>(px / px_per_sample), min_samples, max_samples);
}

template <class F>
std::vector<glm::dvec2> sample_curve(F&& curve_at, double u0, double u1, int samples) {
    std::vector<glm::dvec2> out(static_cast<std::size_t>(samples) + 1);
    for (int k = 0; k <= samples; ++k) out[std::size_t(k)] = curve_at(u0 + (u1 - u0) * k / samples);
    return out;
}

// A curve that may run far outside its control points (a high-degree
// polynomial): the points size a first pass, the measured length a second,
// and every sample stays in a box around the points, since degree-50 swings
// reach 1e15, beyond what ImGui can draw.
template <class F>
std::vector<glm::dvec2> sample_wild_curve(const View2D& view, F&& curve_at, double u0, double u1,
                                          const std::vector<glm::dvec2>& points) {
    int count = std::max(64, samples_for_polygon(view, points));
    auto pts = sample_curve(curve_at, u0, u1, count);
    count = std::max(count, samples_for_polygon(view, pts));
    if (count > static_cast<int>(pts.size()) * 2) pts = sample_curve(curve_at, u0, u1, count);
    const auto box = bounds_of(points);
    const glm::dvec2 pad = glm::dvec2(1e3) + 1e3 * (box.max - box.min);
    for (auto& p : pts)
        p = std::isfinite(p.x) && std::isfinite(p.y) ? glm::clamp(p, box.min - pad, box.max + pad) : box.min;
    return pts;
}

// The box to frame for a curve through `points` that swings out of them:
// the points' box grown by the samples, at most one box size on each side.
inline Bounds<glm::dvec2> framing_box(const std::vector<glm::dvec2>& points, const std::vector<glm::dvec2>& samples) {
    auto box = bounds_of(points);
    const glm::dvec2 size = glm::max(box.max - box.min, glm::dvec2(1.0));
    for (const auto& p : samples) {
        box.min = glm::min(box.min, glm::max(p, box.min - size));
        box.max = glm::max(box.max, glm::min(p, box.max + size));
    }
    return box;
}

}  // namespace splinelab::ui
