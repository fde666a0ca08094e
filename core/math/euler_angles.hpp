// Euler (Tait-Bryan) angles of a camera, for the comparison with quaternion
// interpolation. The camera's own axes are x forward, y left, z up; world z
// is up. Yaw ψ turns about world z, pitch θ raises the nose, roll φ turns
// about the forward axis:
//   R = Rz(ψ) · Ry(−θ) · Rx(φ),   forward = (cos ψ cos θ, sin ψ cos θ, sin θ).
// At θ = ±90° (looking straight up or down) yaw and roll turn about the same
// axis: one degree of freedom is lost (gimbal lock), and the angles of a
// rotation near there change wildly for a small turn.
#pragma once

#include <glm/glm.hpp>

namespace splinelab {

struct EulerAngles {
    double yaw = 0.0, pitch = 0.0, roll = 0.0;  // radians
};

glm::dmat3 matrix_from_euler(const EulerAngles& angles);
// Angles of a rotation matrix: pitch in [−π/2, π/2], yaw and roll in
// [−π, π]. In gimbal lock (|sin θ| = 1 to rounding) roll is 0 and yaw takes
// the whole turn about the vertical.
EulerAngles euler_from_matrix(const glm::dmat3& m);
// Componentwise linear interpolation, each angle on its own.
EulerAngles lerp_angles(const EulerAngles& a, const EulerAngles& b, double t);
// |cos θ|: 1 when level, 0 in gimbal lock.
double gimbal_margin(const EulerAngles& angles);

}  // namespace splinelab
