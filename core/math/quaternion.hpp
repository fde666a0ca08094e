// Unit quaternions as rotations, for keyed orientations (the camera path).
//
//   q = (w, v) = (cos θ/2, sin θ/2 · n)  rotates by θ about the unit axis n;
//   x ↦ q x q*  (Hamilton product, q* the conjugate);
//   q and −q are the same rotation (the double cover of the rotations).
//
// log q = (0, θ/2 · n) and exp is its inverse. Slerp walks the great arc
// between two keys at constant angular speed; squad (Shoemake) blends two
// slerps so a chain of keys is passed with a continuous angular velocity.
// The type is GLM's dquat (constructed as dquat(w, x, y, z)); the products
// and conversions are written out here, named as in the lecture.
#pragma once

#include <vector>

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

namespace splinelab {

using Quat = glm::dquat;

// (a.w b.w − a.v·b.v, a.w b.v + b.w a.v + a.v × b.v)
Quat quat_multiply(const Quat& a, const Quat& b);
Quat quat_conjugate(const Quat& q);
double quat_dot(const Quat& a, const Quat& b);
double quat_norm(const Quat& q);
// q / |q|; the identity for a zero or non-finite q.
Quat quat_normalize(const Quat& q);
// q v q* for a unit q.
glm::dvec3 quat_rotate(const Quat& q, const glm::dvec3& v);
Quat quat_from_axis_angle(const glm::dvec3& axis, double angle);

// Unit q = (cos φ, sin φ n) ↦ (0, φ n) with φ in [0, π]; exp of a pure
// quaternion (0, φ n) ↦ (cos φ, sin φ n).
Quat quat_log(const Quat& q);
Quat quat_exp(const Quat& pure);

// The angle in [0, π] of the rotation taking a to b; the same for ±a, ±b.
double rotation_angle_between(const Quat& a, const Quat& b);

// Spherical linear interpolation on the great arc from a (t = 0) to b (t = 1):
//   slerp = (sin((1 − t)Ω) a + sin(tΩ) b) / sin Ω,  cos Ω = a·b.
// slerp_shortest first replaces b by −b when a·b < 0, so the camera turns
// the short way (by at most π) rather than the long way round.
Quat slerp(const Quat& a, const Quat& b, double t);
Quat slerp_shortest(const Quat& a, const Quat& b, double t);

// Signs flipped so that neighbours have a non-negative dot product: every
// segment of a key chain then takes the shorter of its two arcs.
std::vector<Quat> same_hemisphere(std::vector<Quat> keys);

// Shoemake's inner control point at key q with neighbours prev and next:
//   s = q exp(−(log(q* next) + log(q* prev)) / 4).
Quat squad_control(const Quat& prev, const Quat& q, const Quat& next);
// squad(t) = slerp(slerp(q0, q1, t), slerp(s0, s1, t), 2t(1 − t)).
Quat squad(const Quat& q0, const Quat& q1, const Quat& s0, const Quat& s1, double t);

// The rotation matrix of a unit quaternion, and a unit quaternion (w >= 0)
// of a rotation matrix by Shepperd's method (the largest of w, x, y, z is
// taken from the diagonal, the others from off-diagonal sums, for accuracy).
glm::dmat3 matrix_from_quat(const Quat& q);
Quat quat_from_matrix(const glm::dmat3& m);

}  // namespace splinelab
