// Moving frames along a space curve: an orthonormal (tangent, normal,
// binormal) at every point, to carry a camera or a profile along a path.
//
// Frenet:  T = p'/|p'|,  B = p' × p'' / |p' × p''|,  N = B × T.
//   Undefined where p'' is parallel to p' (straight parts, inflections);
//   across an inflection of a planar curve N and B flip sides.
// Rotation-minimizing (Wang, Jüttler, Zheng and Liu 2008, "double
//   reflection"): from frame i to i+1 along samples x_i with unit tangents
//   t_i, reflect r_i and t_i in the plane bisecting x_i x_(i+1), then
//   reflect again in the plane bisecting the reflected tangent and t_(i+1).
//   Two reflections make a rotation, the tangent lands exactly on t_(i+1),
//   and the frame turns as little as possible about the tangent (fourth
//   order accurate in the step).
#pragma once

#include <vector>

#include <glm/glm.hpp>

namespace splinelab {

struct Frame {
    glm::dvec3 tangent{1, 0, 0};
    glm::dvec3 normal{0, 1, 0};
    glm::dvec3 binormal{0, 0, 1};  // tangent × normal
    bool defined = true;           // false: a Frenet frame where p' × p'' vanishes
};

// The Frenet frame from p' and p''. Where |p' × p''| <= 1e-9 |p'| |p''|
// (or p' = 0) it is undefined: `defined` is false and the normal is the
// unit vector perpendicular to the tangent nearest to `fallback_normal`.
Frame frenet_frame(const glm::dvec3& first, const glm::dvec3& second, const glm::dvec3& fallback_normal);

// Rotation-minimizing frames by double reflection at samples `points` with
// unit `tangents` (same count), starting from `first_normal` (made
// perpendicular to tangents[0]).
std::vector<Frame> rotation_minimizing_frames(const std::vector<glm::dvec3>& points,
                                              const std::vector<glm::dvec3>& tangents, const glm::dvec3& first_normal);

// The unit vector perpendicular to `tangent` nearest to `wanted` (another
// axis when `wanted` is parallel to it).
glm::dvec3 perpendicular_to(const glm::dvec3& tangent, const glm::dvec3& wanted);

// The signed angle the frame turns about the tangent from a to b: the
// rotation taking a to b, as an axis times an angle, along the mean tangent.
// Zero for a rotation-minimizing step, the torsion times the step for Frenet.
double twist_about_tangent(const Frame& a, const Frame& b);

}  // namespace splinelab
