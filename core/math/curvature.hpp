// Curvature of a parametric curve and the curvature comb used to judge
// fairness (the lecture's "how rapidly a curve is bending at a point").
//
//   2D, signed:   kappa = (x' y'' - y' x'') / |p'|^3   (> 0 turning left)
//   3D:           kappa = |p' x p''| / |p'|^3          (>= 0)
//
// Both are independent of the parameterisation. Where p' = 0 the curve has no
// tangent and curvature is undefined; these functions return 0 there instead
// of dividing by zero.
#pragma once

#include <cstddef>
#include <vector>

#include <glm/glm.hpp>

namespace splinelab {

double signed_curvature(const glm::dvec2& first, const glm::dvec2& second);
double curvature(const glm::dvec2& first, const glm::dvec2& second);  // |signed_curvature|
double curvature(const glm::dvec3& first, const glm::dvec3& second);

// One tooth of a curvature comb: drawn from foot to tip, with
// tip = foot + scale * kappa * normal, normal the left unit normal
// (tangent rotated +90 degrees). With signed curvature the comb flips side at
// inflection points. At a stationary point normal = 0 and tip = foot.
struct CombTooth {
    glm::dvec2 foot;
    glm::dvec2 normal;
    double curvature;
    glm::dvec2 tip;
};

CombTooth comb_tooth(const glm::dvec2& position, const glm::dvec2& first, const glm::dvec2& second, double scale);

// Curvature of a curve (see arc_length.hpp for the interface; needs
// second_derivative) at u, clamped to its domain by the curve itself.
template <class Curve>
double curvature_at(const Curve& curve, double u) {
    return curvature(curve.derivative(u), curve.second_derivative(u));
}

template <class Curve>
double signed_curvature_at(const Curve& curve, double u) {
    return signed_curvature(curve.derivative(u), curve.second_derivative(u));
}

// Comb teeth of a 2D curve at the given parameters.
template <class Curve>
std::vector<CombTooth> curvature_comb(const Curve& curve, const std::vector<double>& params, double scale) {
    std::vector<CombTooth> teeth;
    teeth.reserve(params.size());
    for (double u : params) {
        teeth.push_back(comb_tooth(curve.position(u), curve.derivative(u), curve.second_derivative(u), scale));
    }
    return teeth;
}

}  // namespace splinelab
