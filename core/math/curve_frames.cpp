#include "curve_frames.hpp"

#include <algorithm>
#include <cmath>

#include "quaternion.hpp"

namespace splinelab {
namespace {

// The reflection of v in the plane through the origin with normal n, n·n = c.
glm::dvec3 reflect(const glm::dvec3& v, const glm::dvec3& n, double c) { return v - (2.0 / c) * glm::dot(n, v) * n; }

glm::dmat3 frame_matrix(const Frame& f) { return glm::dmat3(f.tangent, f.normal, f.binormal); }

}  // namespace

glm::dvec3 perpendicular_to(const glm::dvec3& tangent, const glm::dvec3& wanted) {
    for (const glm::dvec3& w : {wanted, glm::dvec3(0, 0, 1), glm::dvec3(1, 0, 0)}) {
        const glm::dvec3 p = w - glm::dot(w, tangent) * tangent;
        if (glm::length(p) > 1e-6 * std::max(glm::length(w), 1e-300)) return glm::normalize(p);
    }
    return glm::dvec3(0, 1, 0);
}

Frame frenet_frame(const glm::dvec3& first, const glm::dvec3& second, const glm::dvec3& fallback_normal) {
    Frame f;
    const double speed = glm::length(first);
    f.tangent = speed > 0.0 ? first / speed : glm::dvec3(1, 0, 0);
    const glm::dvec3 b = glm::cross(first, second);
    const double lb = glm::length(b);
    f.defined = speed > 0.0 && lb > 1e-9 * speed * glm::length(second);
    if (f.defined) {
        f.binormal = b / lb;
        f.normal = glm::cross(f.binormal, f.tangent);
    } else {
        f.normal = perpendicular_to(f.tangent, fallback_normal);
        f.binormal = glm::cross(f.tangent, f.normal);
    }
    return f;
}

std::vector<Frame> rotation_minimizing_frames(const std::vector<glm::dvec3>& points,
                                              const std::vector<glm::dvec3>& tangents, const glm::dvec3& first_normal) {
    std::vector<Frame> frames;
    if (points.empty() || tangents.size() != points.size()) return frames;
    frames.reserve(points.size());
    Frame f;
    f.tangent = tangents[0];
    f.normal = perpendicular_to(f.tangent, first_normal);
    f.binormal = glm::cross(f.tangent, f.normal);
    frames.push_back(f);
    for (std::size_t i = 0; i + 1 < points.size(); ++i) {
        glm::dvec3 r = frames.back().normal, t = frames.back().tangent;
        const glm::dvec3 v1 = points[i + 1] - points[i];
        const double c1 = glm::dot(v1, v1);
        if (c1 > 0.0) {  // coincident samples: no first reflection
            r = reflect(r, v1, c1);
            t = reflect(t, v1, c1);
        }
        const glm::dvec3 v2 = tangents[i + 1] - t;
        const double c2 = glm::dot(v2, v2);
        if (c2 > 0.0) r = reflect(r, v2, c2);
        Frame next;
        next.tangent = tangents[i + 1];
        // Re-orthogonalised against rounding, which would accumulate over many steps.
        next.normal = perpendicular_to(next.tangent, r);
        next.binormal = glm::cross(next.tangent, next.normal);
        frames.push_back(next);
    }
    return frames;
}

double twist_about_tangent(const Frame& a, const Frame& b) {
    const glm::dmat3 rotation = frame_matrix(b) * glm::transpose(frame_matrix(a));
    const Quat q = quat_from_matrix(rotation);  // w >= 0: the turn by at most π
    const Quat l = quat_log(q);
    const glm::dvec3 axis_angle = 2.0 * glm::dvec3(l.x, l.y, l.z);
    const glm::dvec3 mean = a.tangent + b.tangent;
    const double len = glm::length(mean);
    return len > 0.0 ? glm::dot(axis_angle, mean / len) : 0.0;
}

}  // namespace splinelab
