#include "skinning.hpp"

#include <algorithm>
#include <cmath>

namespace splinelab {
namespace {

glm::dvec2 rotate(double angle, glm::dvec2 v) {
    const double c = std::cos(angle), s = std::sin(angle);
    return {c * v.x - s * v.y, s * v.x + c * v.y};
}

double smoothstep(double x) {
    const double t = std::clamp(x, 0.0, 1.0);
    return t * t * (3.0 - 2.0 * t);
}

// A planar dual quaternion: real part (c, 0, 0, s), dual part (0, dx, dy, 0).
struct PlanarDualQuaternion {
    double c = 0.0, s = 0.0;
    glm::dvec2 d{0.0};
};

PlanarDualQuaternion to_dual_quaternion(const RigidMotion2& m) {
    const double c = std::cos(0.5 * m.angle), s = std::sin(0.5 * m.angle);
    // d = (1/2) t (x) r, with t = (0, tx, ty, 0) and r = (c, 0, 0, s).
    return {c, s, 0.5 * glm::dvec2(c * m.translation.x + s * m.translation.y, c * m.translation.y - s * m.translation.x)};
}

}  // namespace

glm::dvec2 RigidMotion2::apply(glm::dvec2 x) const { return rotate(angle, x) + translation; }

std::vector<glm::dvec2> posed_joints(const std::vector<double>& lengths, const std::vector<double>& angles) {
    std::vector<glm::dvec2> joints{{0.0, 0.0}};
    double phi = 0.0;
    for (std::size_t j = 0; j < lengths.size(); ++j) {
        phi += j < angles.size() ? angles[j] : 0.0;
        joints.push_back(joints.back() + rotate(phi, {lengths[j], 0.0}));
    }
    return joints;
}

std::vector<RigidMotion2> bone_motions(const std::vector<double>& lengths, const std::vector<double>& angles) {
    const auto joints = posed_joints(lengths, angles);
    std::vector<RigidMotion2> motions;
    double phi = 0.0, start = 0.0;
    for (std::size_t j = 0; j < lengths.size(); ++j) {
        phi += j < angles.size() ? angles[j] : 0.0;
        // T(x) = p_j + R (x - (s_j, 0)) = R x + (p_j - R (s_j, 0)).
        motions.push_back({phi, joints[j] - rotate(phi, {start, 0.0})});
        start += lengths[j];
    }
    return motions;
}

StripMesh make_strip(double length, double half_width, std::size_t rows) {
    StripMesh m;
    m.rows = std::max<std::size_t>(rows, 2);
    for (std::size_t r = 0; r < m.rows; ++r) {
        const double x = length * double(r) / double(m.rows - 1);
        for (double y : {-half_width, 0.0, half_width}) m.rest.push_back({x, y});
    }
    for (std::size_t r = 0; r + 1 < m.rows; ++r)
        for (std::size_t k = 0; k < 2; ++k) {
            const std::size_t a = 3 * r + k, b = a + 3;  // a, a+1 on this row; b, b+1 on the next
            m.triangles.push_back({a, b, b + 1});
            m.triangles.push_back({a, b + 1, a + 1});
        }
    return m;
}

std::vector<glm::dvec2> strip_outline(const StripMesh& strip, const std::vector<glm::dvec2>& vertices) {
    std::vector<glm::dvec2> out;
    for (std::size_t r = 0; r < strip.rows; ++r) out.push_back(vertices[3 * r]);
    for (std::size_t r = strip.rows; r-- > 0;) out.push_back(vertices[3 * r + 2]);
    out.push_back(out.front());
    return out;
}

std::vector<std::vector<double>> falloff_weights(const std::vector<glm::dvec2>& rest, const std::vector<double>& lengths,
                                                 double falloff) {
    const double shortest = lengths.empty() ? 0.0 : *std::min_element(lengths.begin(), lengths.end());
    const double f = std::clamp(falloff, 0.0, 0.5 * shortest);
    std::vector<double> joint_at;  // s_1 .. s_{n-1}
    double s = 0.0;
    for (std::size_t j = 0; j + 1 < lengths.size(); ++j) joint_at.push_back(s += lengths[j]);
    std::vector<std::vector<double>> weights;
    weights.reserve(rest.size());
    for (const auto& v : rest) {
        // b[k]: how far past joint k the vertex is, 0 before its blend zone and 1 after.
        std::vector<double> b{1.0};
        for (double at : joint_at) b.push_back(f > 0.0 ? smoothstep((v.x - (at - f)) / (2 * f)) : (v.x >= at ? 1.0 : 0.0));
        b.push_back(0.0);
        std::vector<double> w(lengths.size());
        for (std::size_t j = 0; j < w.size(); ++j) w[j] = b[j] - b[j + 1];
        weights.push_back(std::move(w));
    }
    return weights;
}

glm::dvec2 linear_blend(const std::vector<RigidMotion2>& motions, const std::vector<double>& weights, glm::dvec2 x) {
    glm::dvec2 out{0.0};
    for (std::size_t j = 0; j < motions.size(); ++j) out += weights[j] * motions[j].apply(x);
    return out;
}

RigidMotion2 dual_quaternion_blend(const std::vector<RigidMotion2>& motions, const std::vector<double>& weights) {
    PlanarDualQuaternion sum;
    PlanarDualQuaternion first;
    for (std::size_t j = 0; j < motions.size(); ++j) {
        PlanarDualQuaternion q = to_dual_quaternion(motions[j]);
        if (j == 0) first = q;
        // q and -q are the same motion: take the one on first's side of the double cover.
        const double sign = q.c * first.c + q.s * first.s < 0.0 ? -1.0 : 1.0;
        sum.c += sign * weights[j] * q.c;
        sum.s += sign * weights[j] * q.s;
        sum.d += sign * weights[j] * q.d;
    }
    const double norm = std::hypot(sum.c, sum.s);
    if (!(norm > 1e-300)) return {};
    const double c = sum.c / norm, s = sum.s / norm;
    const glm::dvec2 d = sum.d / norm;
    // t = 2 d (x) conj(r).
    return {2.0 * std::atan2(s, c), 2.0 * glm::dvec2(c * d.x - s * d.y, c * d.y + s * d.x)};
}

std::vector<glm::dvec2> skin_vertices(const std::vector<glm::dvec2>& rest, const std::vector<std::vector<double>>& weights,
                                      const std::vector<RigidMotion2>& motions, SkinningMethod method) {
    std::vector<glm::dvec2> out;
    out.reserve(rest.size());
    for (std::size_t v = 0; v < rest.size(); ++v)
        out.push_back(method == SkinningMethod::LinearBlend ? linear_blend(motions, weights[v], rest[v])
                                                            : dual_quaternion_blend(motions, weights[v]).apply(rest[v]));
    return out;
}

double mesh_area(const std::vector<glm::dvec2>& vertices, const std::vector<std::array<std::size_t, 3>>& triangles) {
    double twice = 0.0;
    for (const auto& t : triangles) {
        const glm::dvec2 a = vertices[t[0]], b = vertices[t[1]], c = vertices[t[2]];
        twice += (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
    }
    return 0.5 * twice;
}

}  // namespace splinelab
