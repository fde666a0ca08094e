#include "orbit_camera.hpp"

#include <algorithm>
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

namespace splinelab {

glm::dvec3 OrbitCamera::eye() const {
    const double y = glm::radians(yaw), p = glm::radians(pitch);
    return target + distance * glm::dvec3(std::cos(p) * std::cos(y), std::cos(p) * std::sin(y), std::sin(p));
}

glm::dvec3 OrbitCamera::forward() const { return glm::normalize(target - eye()); }

glm::dvec3 OrbitCamera::right() const {
    // Pitch stays below 90 degrees, so forward is never parallel to z.
    return glm::normalize(glm::cross(forward(), glm::dvec3(0, 0, 1)));
}

glm::dvec3 OrbitCamera::up() const { return glm::cross(right(), forward()); }

glm::dmat4 OrbitCamera::view_matrix() const { return glm::lookAt(eye(), target, glm::dvec3(0, 0, 1)); }

glm::dmat4 OrbitCamera::projection_matrix() const {
    return glm::perspective(glm::radians(kFovY), 1.0, kNear, kFar);
}

void OrbitCamera::orbit(double delta_yaw, double delta_pitch) {
    yaw = std::remainder(yaw + delta_yaw, 360.0);
    pitch = std::clamp(pitch + delta_pitch, -kMaxPitch, kMaxPitch);
}

void OrbitCamera::zoom(double factor) { distance = std::clamp(distance * factor, kMinDistance, kMaxDistance); }

OrbitCamera::Projected OrbitCamera::project(glm::dvec3 point) const { return projector()(point); }

OrbitCamera::Projected OrbitCamera::Projector::operator()(glm::dvec3 point) const {
    const glm::dvec4 eye_space = view * glm::dvec4(point, 1.0);
    const glm::dvec4 clip = perspective * eye_space;
    Projected out;
    out.depth = -eye_space.z;
    out.visible = out.depth > kNear;
    // Behind the eye the perspective divide flips and explodes; keep the
    // direction and divide by the near distance instead.
    const double w = std::max(clip.w, kNear);
    out.image = glm::dvec2(clip.x, clip.y) / w;
    return out;
}

glm::dvec3 OrbitCamera::ray(glm::dvec2 image) const {
    // Image coordinates are f * (x, y) / depth with f = cot(fov / 2).
    const double f = 1.0 / std::tan(glm::radians(kFovY) * 0.5);
    return glm::normalize(forward() + right() * (image.x / f) + up() * (image.y / f));
}

glm::dvec3 OrbitCamera::unproject(glm::dvec2 image, glm::dvec3 on_plane) const {
    const glm::dvec3 d = ray(image), fw = forward();
    const double along = glm::dot(d, fw);  // > 0: the ray is inside the field of view's half space
    const double depth = glm::dot(on_plane - eye(), fw);
    return eye() + d * (depth / along);
}

glm::dvec3 OrbitCamera::closest_on_line(glm::dvec2 image, glm::dvec3 origin, glm::dvec3 direction) const {
    // Closest points of two lines: the axis a(s) = origin + s d and the ray
    // r(q) = eye + q e; solve for s with the usual 2x2 normal equations.
    const glm::dvec3 d = glm::normalize(direction), e = ray(image), w = origin - eye();
    const double b = glm::dot(d, e), denom = 1.0 - b * b;
    if (denom < 1e-6) return origin;
    const double s = (b * glm::dot(e, w) - glm::dot(d, w)) / denom;
    return origin + s * d;
}

}  // namespace splinelab
