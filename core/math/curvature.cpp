#include "curvature.hpp"

#include <cmath>

namespace splinelab {

namespace {

// |p'|^3, or 0 when the speed underflows: callers return kappa = 0 then.
double speed_cubed(double speed) {
    const double cubed = speed * speed * speed;
    return std::isfinite(cubed) ? cubed : 0.0;
}

}  // namespace

double signed_curvature(const glm::dvec2& first, const glm::dvec2& second) {
    const double denominator = speed_cubed(glm::length(first));
    if (!(denominator > 0.0)) return 0.0;
    return (first.x * second.y - first.y * second.x) / denominator;
}

double curvature(const glm::dvec2& first, const glm::dvec2& second) {
    return std::abs(signed_curvature(first, second));
}

double curvature(const glm::dvec3& first, const glm::dvec3& second) {
    const double denominator = speed_cubed(glm::length(first));
    if (!(denominator > 0.0)) return 0.0;
    return glm::length(glm::cross(first, second)) / denominator;
}

CombTooth comb_tooth(const glm::dvec2& position, const glm::dvec2& first, const glm::dvec2& second, double scale) {
    const double speed = glm::length(first);
    if (!(speed > 0.0) || !std::isfinite(speed)) return {position, glm::dvec2(0.0), 0.0, position};
    const glm::dvec2 normal = glm::dvec2(-first.y, first.x) / speed;
    const double kappa = signed_curvature(first, second);
    return {position, normal, kappa, position + scale * kappa * normal};
}

}  // namespace splinelab
