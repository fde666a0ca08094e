// Screen-adaptive tessellation: enough samples that chords stay a few pixels
// long at the current zoom, and no more.
#pragma once

#include <algorithm>
#include <cmath>
#include <vector>

#include <glm/glm.hpp>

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

}  // namespace splinelab::ui
