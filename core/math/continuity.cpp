#include "continuity.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "curvature.hpp"

namespace splinelab {

namespace {

template <class P>
P curvature_vector(const P& first, const P& second) {
    const double speed2 = glm::dot(first, first);
    if (!(speed2 > 0.0)) return P(0.0);
    const P along = (glm::dot(second, first) / speed2) * first;
    return (second - along) / speed2;
}

// Angle between two vectors via atan2(|a x b|, a.b), accurate near 0 and pi.
double angle_between(const glm::dvec2& a, const glm::dvec2& b) {
    return std::atan2(std::abs(a.x * b.y - a.y * b.x), glm::dot(a, b));
}
double angle_between(const glm::dvec3& a, const glm::dvec3& b) {
    return std::atan2(glm::length(glm::cross(a, b)), glm::dot(a, b));
}

double curvature_of(const glm::dvec2& first, const glm::dvec2& second) { return signed_curvature(first, second); }
double curvature_of(const glm::dvec3& first, const glm::dvec3& second) { return curvature(first, second); }

}  // namespace

template <class P>
ContinuityReport analyze_joint(const JointSide<P>& left, const JointSide<P>& right,
                               const ContinuityTolerance& tolerance) {
    constexpr double kTiny = std::numeric_limits<double>::min();
    const double speed_left = glm::length(left.first), speed_right = glm::length(right.first);
    const double speed = std::max(speed_left, speed_right);
    const double length = tolerance.length_scale > 0.0 ? tolerance.length_scale : std::max(speed, kTiny);
    const double rel = tolerance.relative;

    ContinuityReport r{};
    r.position_gap = glm::length(right.position - left.position);
    r.first_gap = glm::length(right.first - left.first);
    r.second_gap = glm::length(right.second - left.second);
    const bool has_tangents = speed_left > 0.0 && speed_right > 0.0;
    r.tangent_angle = has_tangents ? angle_between(left.first, right.first) : std::acos(-1.0);
    r.speed_ratio = speed_left > 0.0 ? speed_right / speed_left : std::numeric_limits<double>::infinity();
    r.curvature_left = curvature_of(left.first, left.second);
    r.curvature_right = curvature_of(right.first, right.second);
    const P k_left = curvature_vector(left.first, left.second), k_right = curvature_vector(right.first, right.second);
    r.curvature_gap = glm::length(k_right - k_left);

    // p'' is compared against its own size and against |p'|^2 / length, the
    // second derivative that bends by one radian over the length scale.
    const double second_scale =
        std::max({glm::length(left.second), glm::length(right.second), speed * speed / length, kTiny});
    const double curvature_scale = std::max({glm::length(k_left), glm::length(k_right), 1.0 / length});

    r.c0 = r.position_gap <= rel * length;
    r.c1 = r.c0 && r.first_gap <= rel * std::max(speed, kTiny);
    r.c2 = r.c1 && r.second_gap <= rel * second_scale;
    r.g1 = r.c0 && has_tangents && r.tangent_angle <= tolerance.angle;
    r.g2 = r.g1 && r.curvature_gap <= rel * curvature_scale;
    return r;
}

template ContinuityReport analyze_joint(const JointSide<glm::dvec2>&, const JointSide<glm::dvec2>&,
                                        const ContinuityTolerance&);
template ContinuityReport analyze_joint(const JointSide<glm::dvec3>&, const JointSide<glm::dvec3>&,
                                        const ContinuityTolerance&);

}  // namespace splinelab
