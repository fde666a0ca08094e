#include "quaternion.hpp"

#include <algorithm>
#include <cmath>

namespace splinelab {
namespace {

glm::dvec3 vec(const Quat& q) { return {q.x, q.y, q.z}; }
Quat make(double w, const glm::dvec3& v) { return Quat(w, v.x, v.y, v.z); }
Quat scaled(const Quat& q, double s) { return Quat(q.w * s, q.x * s, q.y * s, q.z * s); }
Quat sum(const Quat& a, const Quat& b) { return Quat(a.w + b.w, a.x + b.x, a.y + b.y, a.z + b.z); }

}  // namespace

Quat quat_multiply(const Quat& a, const Quat& b) {
    const glm::dvec3 av = vec(a), bv = vec(b);
    return make(a.w * b.w - glm::dot(av, bv), a.w * bv + b.w * av + glm::cross(av, bv));
}

Quat quat_conjugate(const Quat& q) { return Quat(q.w, -q.x, -q.y, -q.z); }

double quat_dot(const Quat& a, const Quat& b) { return a.w * b.w + a.x * b.x + a.y * b.y + a.z * b.z; }

double quat_norm(const Quat& q) { return std::sqrt(quat_dot(q, q)); }

Quat quat_normalize(const Quat& q) {
    const double n = quat_norm(q);
    if (!(n > 1e-300) || !std::isfinite(n)) return Quat(1, 0, 0, 0);
    return scaled(q, 1.0 / n);
}

glm::dvec3 quat_rotate(const Quat& q, const glm::dvec3& v) {
    return vec(quat_multiply(quat_multiply(q, make(0.0, v)), quat_conjugate(q)));
}

Quat quat_from_axis_angle(const glm::dvec3& axis, double angle) {
    const double len = glm::length(axis);
    if (!(len > 0.0)) return Quat(1, 0, 0, 0);
    return make(std::cos(0.5 * angle), axis * (std::sin(0.5 * angle) / len));
}

Quat quat_log(const Quat& q) {
    const glm::dvec3 v = vec(q);
    const double s = glm::length(v);
    // atan2 instead of acos(w): accurate for w near ±1, where the axis is tiny.
    const double phi = std::atan2(s, q.w);
    if (!(s > 1e-300)) return Quat(0, 0, 0, 0);
    return make(0.0, v * (phi / s));
}

Quat quat_exp(const Quat& pure) {
    const glm::dvec3 v = vec(pure);
    const double phi = glm::length(v);
    if (!(phi > 1e-300)) return Quat(1, 0, 0, 0);
    return make(std::cos(phi), v * (std::sin(phi) / phi));
}

double rotation_angle_between(const Quat& a, const Quat& b) {
    const double c = std::min(1.0, std::abs(quat_dot(quat_normalize(a), quat_normalize(b))));
    return 2.0 * std::acos(c);
}

Quat slerp(const Quat& a, const Quat& b, double t) {
    const double c = std::clamp(quat_dot(a, b), -1.0, 1.0);
    const double omega = std::acos(c), s = std::sin(omega);
    if (s < 1e-9 && c < 0.0) {
        // b = −a: every great half circle joins them; take the one through a
        // quaternion p orthogonal to a.
        const Quat p(-a.x, a.w, -a.z, a.y);
        return sum(scaled(a, std::cos(t * omega)), scaled(p, std::sin(t * omega)));
    }
    // Nearly equal keys: the arc is a straight chord to rounding; normalised lerp.
    if (s < 1e-9) return quat_normalize(sum(scaled(a, 1.0 - t), scaled(b, t)));
    return sum(scaled(a, std::sin((1.0 - t) * omega) / s), scaled(b, std::sin(t * omega) / s));
}

Quat slerp_shortest(const Quat& a, const Quat& b, double t) {
    return slerp(a, quat_dot(a, b) < 0.0 ? scaled(b, -1.0) : b, t);
}

std::vector<Quat> same_hemisphere(std::vector<Quat> keys) {
    for (std::size_t i = 1; i < keys.size(); ++i)
        if (quat_dot(keys[i - 1], keys[i]) < 0.0) keys[i] = scaled(keys[i], -1.0);
    return keys;
}

Quat squad_control(const Quat& prev, const Quat& q, const Quat& next) {
    const Quat inv = quat_conjugate(q);
    const Quat a = quat_log(quat_multiply(inv, next)), b = quat_log(quat_multiply(inv, prev));
    return quat_normalize(quat_multiply(q, quat_exp(scaled(sum(a, b), -0.25))));
}

Quat squad(const Quat& q0, const Quat& q1, const Quat& s0, const Quat& s1, double t) {
    return quat_normalize(slerp(slerp(q0, q1, t), slerp(s0, s1, t), 2.0 * t * (1.0 - t)));
}

glm::dmat3 matrix_from_quat(const Quat& q) {
    const double w = q.w, x = q.x, y = q.y, z = q.z;
    glm::dmat3 m;  // m[column][row]
    m[0] = {1 - 2 * (y * y + z * z), 2 * (x * y + w * z), 2 * (x * z - w * y)};
    m[1] = {2 * (x * y - w * z), 1 - 2 * (x * x + z * z), 2 * (y * z + w * x)};
    m[2] = {2 * (x * z + w * y), 2 * (y * z - w * x), 1 - 2 * (x * x + y * y)};
    return m;
}

Quat quat_from_matrix(const glm::dmat3& m) {
    // r(i, j): row i, column j.
    const auto r = [&m](int i, int j) { return m[j][i]; };
    const double trace = r(0, 0) + r(1, 1) + r(2, 2);
    Quat q;
    if (trace >= r(0, 0) && trace >= r(1, 1) && trace >= r(2, 2)) {
        const double s = 2.0 * std::sqrt(std::max(1.0 + trace, 0.0));  // 4w
        q = Quat(0.25 * s, (r(2, 1) - r(1, 2)) / s, (r(0, 2) - r(2, 0)) / s, (r(1, 0) - r(0, 1)) / s);
    } else if (r(0, 0) >= r(1, 1) && r(0, 0) >= r(2, 2)) {
        const double s = 2.0 * std::sqrt(std::max(1.0 + r(0, 0) - r(1, 1) - r(2, 2), 0.0));  // 4x
        q = Quat((r(2, 1) - r(1, 2)) / s, 0.25 * s, (r(0, 1) + r(1, 0)) / s, (r(0, 2) + r(2, 0)) / s);
    } else if (r(1, 1) >= r(2, 2)) {
        const double s = 2.0 * std::sqrt(std::max(1.0 - r(0, 0) + r(1, 1) - r(2, 2), 0.0));  // 4y
        q = Quat((r(0, 2) - r(2, 0)) / s, (r(0, 1) + r(1, 0)) / s, 0.25 * s, (r(1, 2) + r(2, 1)) / s);
    } else {
        const double s = 2.0 * std::sqrt(std::max(1.0 - r(0, 0) - r(1, 1) + r(2, 2), 0.0));  // 4z
        q = Quat((r(1, 0) - r(0, 1)) / s, (r(0, 2) + r(2, 0)) / s, (r(1, 2) + r(2, 1)) / s, 0.25 * s);
    }
    q = quat_normalize(q);
    return q.w < 0.0 ? scaled(q, -1.0) : q;
}

}  // namespace splinelab
