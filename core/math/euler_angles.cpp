#include "euler_angles.hpp"

#include <algorithm>
#include <cmath>

namespace splinelab {

glm::dmat3 matrix_from_euler(const EulerAngles& e) {
    const double cy = std::cos(e.yaw), sy = std::sin(e.yaw);
    const double cb = std::cos(-e.pitch), sb = std::sin(-e.pitch);
    const double cr = std::cos(e.roll), sr = std::sin(e.roll);
    glm::dmat3 m;  // m[column][row] = Rz(ψ) Ry(β) Rx(φ), β = −θ
    m[0] = {cy * cb, sy * cb, -sb};
    m[1] = {cy * sb * sr - sy * cr, sy * sb * sr + cy * cr, cb * sr};
    m[2] = {cy * sb * cr + sy * sr, sy * sb * cr - cy * sr, cb * cr};
    return m;
}

EulerAngles euler_from_matrix(const glm::dmat3& m) {
    // Row 2, column 0 is −sin β = sin θ.
    const double s = std::clamp(m[0][2], -1.0, 1.0);
    EulerAngles e;
    e.pitch = std::asin(s);
    if (std::abs(s) > 1.0 - 1e-12) {
        e.yaw = std::atan2(-m[1][0], m[1][1]);
        e.roll = 0.0;
    } else {
        e.yaw = std::atan2(m[0][1], m[0][0]);
        e.roll = std::atan2(m[1][2], m[2][2]);
    }
    return e;
}

EulerAngles lerp_angles(const EulerAngles& a, const EulerAngles& b, double t) {
    return {a.yaw + (b.yaw - a.yaw) * t, a.pitch + (b.pitch - a.pitch) * t, a.roll + (b.roll - a.roll) * t};
}

double gimbal_margin(const EulerAngles& angles) { return std::abs(std::cos(angles.pitch)); }

}  // namespace splinelab
