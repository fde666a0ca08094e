// Quaternions: the Hamilton product against GLM's, unit norm, slerp's
// constant angular speed and shortest arc, the double cover, log/exp,
// squad through its keys with a continuous angular velocity, and the
// matrix and Euler-angle conversions against formulas written out here.
#include <doctest/doctest.h>

#include <cmath>
#include <random>

#include <glm/gtc/matrix_transform.hpp>

#include "math/euler_angles.hpp"
#include "math/quaternion.hpp"

using namespace splinelab;

namespace {

constexpr double kPi = 3.14159265358979323846;

std::vector<Quat> random_unit_quats(std::size_t n, unsigned seed) {
    std::mt19937 rng(seed);
    std::normal_distribution<double> g(0.0, 1.0);
    std::vector<Quat> out;
    for (std::size_t i = 0; i < n; ++i) out.push_back(quat_normalize(Quat(g(rng), g(rng), g(rng), g(rng))));
    return out;
}

double matrix_distance(const glm::dmat3& a, const glm::dmat3& b) {
    double d = 0.0;
    for (int c = 0; c < 3; ++c) d = std::max(d, glm::length(a[c] - b[c]));
    return d;
}

// Rodrigues' formula R = I + sin θ K + (1 − cos θ) K², K the cross-product matrix of the unit axis.
glm::dmat3 rodrigues(glm::dvec3 axis, double angle) {
    axis = glm::normalize(axis);
    glm::dmat3 k(0.0);
    k[1][0] = -axis.z; k[2][0] = axis.y;
    k[0][1] = axis.z;  k[2][1] = -axis.x;
    k[0][2] = -axis.y; k[1][2] = axis.x;
    return glm::dmat3(1.0) + std::sin(angle) * k + (1.0 - std::cos(angle)) * (k * k);
}

// The angular velocity of q(t) at t, one-sided: 2 log(q(t)* q(t ± h)) / h.
glm::dvec3 angular_velocity(const Quat& here, const Quat& there, double h) {
    const Quat l = quat_log(quat_multiply(quat_conjugate(here), there));
    return 2.0 * glm::dvec3(l.x, l.y, l.z) / h;
}

}  // namespace

TEST_CASE("quaternion: the Hamilton product, conjugate and rotation agree with GLM's") {
    const auto qs = random_unit_quats(20, 1);
    for (std::size_t i = 0; i + 1 < qs.size(); ++i) {
        const Quat mine = quat_multiply(qs[i], qs[i + 1]), glms = qs[i] * qs[i + 1];
        CHECK(std::abs(mine.w - glms.w) + glm::length(glm::dvec3(mine.x - glms.x, mine.y - glms.y, mine.z - glms.z)) <
              1e-14);
        const glm::dvec3 v(0.3, -1.2, 2.0);
        CHECK(glm::length(quat_rotate(qs[i], v) - glm::mat3_cast(qs[i]) * v) < 1e-13);
        const Quat c = quat_multiply(qs[i], quat_conjugate(qs[i]));
        CHECK(std::abs(c.w - 1.0) + std::abs(c.x) + std::abs(c.y) + std::abs(c.z) < 1e-14);
    }
}

TEST_CASE("quaternion: q and −q are the same rotation") {
    for (const Quat& q : random_unit_quats(20, 2)) {
        const Quat minus(-q.w, -q.x, -q.y, -q.z);
        CHECK(matrix_distance(matrix_from_quat(q), matrix_from_quat(minus)) < 1e-15);
        CHECK(glm::length(quat_rotate(q, {1, 2, 3}) - quat_rotate(minus, {1, 2, 3})) < 1e-14);
        CHECK(rotation_angle_between(q, minus) < 1e-7);
    }
}

TEST_CASE("quaternion: matrix round trips, also at half turns (every branch of Shepperd's method)") {
    const std::vector<std::pair<glm::dvec3, double>> rotations = {
        {{1, 0, 0}, kPi}, {{0, 1, 0}, kPi}, {{0, 0, 1}, kPi}, {{1, 1, 0}, kPi}, {{0.2, -0.5, 0.9}, 2.0},
        {{1, 0, 0}, 1e-9}, {{0, 0, 1}, 0.0}, {{-0.3, 0.8, 0.1}, 3.1}, {{1, 2, 3}, -1.0}};
    for (const auto& rotation : rotations) {
        const glm::dvec3 axis = rotation.first;
        const double angle = rotation.second;  // a plain variable: CAPTURE's lambda cannot take a binding (clang)
        CAPTURE(angle);
        const glm::dmat3 r = rodrigues(axis, angle);
        const Quat q = quat_from_matrix(r);
        CHECK(std::abs(quat_norm(q) - 1.0) < 1e-14);
        CHECK(q.w >= 0.0);
        CHECK(matrix_distance(matrix_from_quat(q), r) < 1e-13);
        CHECK(rotation_angle_between(q, quat_from_axis_angle(axis, angle)) < 1e-7);
    }
    for (const Quat& q : random_unit_quats(50, 3)) {
        const Quat back = quat_from_matrix(matrix_from_quat(q));
        CHECK(std::abs(std::abs(quat_dot(back, q)) - 1.0) < 1e-13);
    }
}

TEST_CASE("quaternion: log and exp are inverse, and exp(log q)^2 = q^2") {
    for (const Quat& q : random_unit_quats(30, 4)) {
        const Quat back = quat_exp(quat_log(q));
        CHECK(std::abs(quat_dot(back, q) - 1.0) < 1e-13);
        const Quat l = quat_log(q);
        CHECK(l.w == 0.0);
        // |log q| is half the rotation angle.
        CHECK(std::abs(2.0 * std::sqrt(l.x * l.x + l.y * l.y + l.z * l.z) - 2.0 * std::acos(std::min(1.0, q.w))) < 1e-7);
    }
    CHECK(quat_dot(quat_exp(quat_log(Quat(1, 0, 0, 0))), Quat(1, 0, 0, 0)) == doctest::Approx(1.0));
}

TEST_CASE("slerp: unit norm and constant angular speed along the arc") {
    const auto qs = random_unit_quats(12, 5);
    for (std::size_t i = 0; i + 1 < qs.size(); ++i) {
        const Quat a = qs[i], b = qs[i + 1];
        const double whole = rotation_angle_between(a, b);
        constexpr int kSteps = 16;
        for (int k = 0; k <= kSteps; ++k) {
            const double t = double(k) / kSteps;
            const Quat q = slerp_shortest(a, b, t);
            CHECK(std::abs(quat_norm(q) - 1.0) < 1e-14);
            // Equal steps in t turn by equal angles: the angle from a is t times the whole.
            CHECK(std::abs(rotation_angle_between(a, q) - t * whole) < 1e-7);
        }
    }
    // Against a rotation about one axis written out: slerp from I to a turn of 2 about z.
    const Quat turn = quat_from_axis_angle({0, 0, 1}, 2.0);
    CHECK(matrix_distance(matrix_from_quat(slerp(Quat(1, 0, 0, 0), turn, 0.25)), rodrigues({0, 0, 1}, 0.5)) < 1e-14);
}

TEST_CASE("slerp_shortest takes the short arc whichever sign the key has") {
    const Quat a = quat_from_axis_angle({0, 0, 1}, 0.0), b = quat_from_axis_angle({0, 0, 1}, 2.5);
    const Quat minus_b(-b.w, -b.x, -b.y, -b.z);
    for (double t : {0.1, 0.5, 0.9}) {
        CHECK(matrix_distance(matrix_from_quat(slerp_shortest(a, b, t)), matrix_from_quat(slerp_shortest(a, minus_b, t))) <
              1e-13);
        CHECK(rotation_angle_between(a, slerp_shortest(a, minus_b, t)) == doctest::Approx(2.5 * t));
    }
    // The naive slerp to −b turns the long way: 2π − 2.5 in all.
    CHECK(rotation_angle_between(a, slerp(a, minus_b, 0.5)) == doctest::Approx(kPi - 1.25));
    // Opposite quaternions (the same rotation) stay unit.
    CHECK(std::abs(quat_norm(slerp(a, Quat(-1, 0, 0, 0), 0.5)) - 1.0) < 1e-14);
    const auto chain = same_hemisphere({a, minus_b, b});
    CHECK(quat_dot(chain[0], chain[1]) >= 0.0);
    CHECK(quat_dot(chain[1], chain[2]) >= 0.0);
}

TEST_CASE("squad passes through its keys with a continuous angular velocity there; slerp does not") {
    const auto keys = same_hemisphere(random_unit_quats(6, 6));
    std::vector<Quat> s;
    for (std::size_t i = 0; i < keys.size(); ++i)
        s.push_back(i == 0 || i + 1 == keys.size() ? keys[i] : squad_control(keys[i - 1], keys[i], keys[i + 1]));
    const auto at = [&](std::size_t seg, double t) { return squad(keys[seg], keys[seg + 1], s[seg], s[seg + 1], t); };
    double slerp_jump = 0.0;
    for (std::size_t i = 0; i + 1 < keys.size(); ++i) {
        CHECK(rotation_angle_between(at(i, 0.0), keys[i]) < 1e-7);
        CHECK(rotation_angle_between(at(i, 1.0), keys[i + 1]) < 1e-7);
        for (double t : {0.13, 0.5, 0.77}) CHECK(std::abs(quat_norm(at(i, t)) - 1.0) < 1e-14);
        if (i == 0) continue;
        constexpr double h = 1e-6;
        const glm::dvec3 before = -angular_velocity(keys[i], at(i - 1, 1.0 - h), h);
        const glm::dvec3 after = angular_velocity(keys[i], at(i, h), h);
        CAPTURE(i);
        CHECK(glm::length(after - before) < 1e-4 * std::max(1.0, glm::length(after)));
        const glm::dvec3 sb = -angular_velocity(keys[i], slerp(keys[i - 1], keys[i], 1.0 - h), h);
        const glm::dvec3 sa = angular_velocity(keys[i], slerp(keys[i], keys[i + 1], h), h);
        slerp_jump = std::max(slerp_jump, glm::length(sa - sb));
    }
    CHECK(slerp_jump > 0.1);  // random keys: piecewise slerp has a corner at every key
}

TEST_CASE("Euler angles: the matrix is Rz(yaw) Ry(−pitch) Rx(roll), and angles round trip, also in gimbal lock") {
    const std::vector<EulerAngles> cases = {{0.3, 0.2, -0.4}, {2.5, -1.2, 3.0}, {-3.0, 0.0, 0.0},
                                            {1.0, kPi / 2, 0.7}, {-0.4, -kPi / 2, 1.9}, {0.0, 1.5707, 0.0}};
    for (const EulerAngles& e : cases) {
        CAPTURE(e.pitch);
        const glm::dmat3 r = matrix_from_euler(e);
        const glm::dmat3 composed =
            rodrigues({0, 0, 1}, e.yaw) * rodrigues({0, 1, 0}, -e.pitch) * rodrigues({1, 0, 0}, e.roll);
        CHECK(matrix_distance(r, composed) < 1e-14);
        // Forward (the camera's x) rises by the pitch and turns by the yaw.
        const glm::dvec3 forward = r[0];
        CHECK(forward.z == doctest::Approx(std::sin(e.pitch)));
        CHECK(matrix_distance(matrix_from_euler(euler_from_matrix(r)), r) < 1e-9);
    }
    CHECK(gimbal_margin({0.0, kPi / 2, 0.0}) < 1e-15);
    // In gimbal lock yaw and roll turn about the same axis: only their difference matters.
    CHECK(matrix_distance(matrix_from_euler({0.5, -kPi / 2, 0.2}), matrix_from_euler({0.8, -kPi / 2, 0.5})) < 1e-14);
}
