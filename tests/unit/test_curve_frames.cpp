// Frenet and rotation-minimizing frames: the Frenet frame of a helix in
// closed form, the double-reflection frame's orthonormality and its small
// twist about the tangent next to Frenet's on a helix and on a planar S
// curve; and the camera path built on them.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <numeric>

#include "math/camera_path.hpp"
#include "math/curve_frames.hpp"

using namespace splinelab;

namespace {

constexpr double kPi = 3.14159265358979323846;

struct Sampled {
    std::vector<glm::dvec3> points, tangents;
    std::vector<Frame> frenet;
};

// p(s), p'(s), p''(s) at n + 1 equal steps of s in [0, length].
template <class P, class D1, class D2>
Sampled sample(P p, D1 d1, D2 d2, double length, int n) {
    Sampled out;
    for (int k = 0; k <= n; ++k) {
        const double s = length * k / n;
        out.points.push_back(p(s));
        out.tangents.push_back(glm::normalize(d1(s)));
        out.frenet.push_back(frenet_frame(d1(s), d2(s), {0, 0, 1}));
    }
    return out;
}

double total_twist(const std::vector<Frame>& frames) {
    double sum = 0.0;
    for (std::size_t i = 0; i + 1 < frames.size(); ++i) sum += std::abs(twist_about_tangent(frames[i], frames[i + 1]));
    return sum;
}

void check_orthonormal(const Frame& f) {
    CHECK(std::abs(glm::length(f.tangent) - 1.0) < 1e-12);
    CHECK(std::abs(glm::length(f.normal) - 1.0) < 1e-12);
    CHECK(std::abs(glm::dot(f.tangent, f.normal)) < 1e-12);
    CHECK(glm::length(glm::cross(f.tangent, f.normal) - f.binormal) < 1e-12);
}

// The helix (a cos s, a sin s, b s): curvature a/c², torsion b/c², c² = a² + b².
constexpr double ha = 2.0, hb = 0.5;
glm::dvec3 helix(double s) { return {ha * std::cos(s), ha * std::sin(s), hb * s}; }
glm::dvec3 helix1(double s) { return {-ha * std::sin(s), ha * std::cos(s), hb}; }
glm::dvec3 helix2(double s) { return {-ha * std::cos(s), -ha * std::sin(s), 0.0}; }

// A planar S: a sine wave in the xy plane from phase 0.3, with its inflection at phase π.
glm::dvec3 wave(double s) { return {s, std::sin(s + 0.3), 0.0}; }
glm::dvec3 wave1(double s) { return {1.0, std::cos(s + 0.3), 0.0}; }
glm::dvec3 wave2(double s) { return {0.0, -std::sin(s + 0.3), 0.0}; }

}  // namespace

TEST_CASE("Frenet frame of a helix matches the closed form") {
    const double c = std::sqrt(ha * ha + hb * hb);
    for (double s : {0.0, 0.7, 2.0, 5.5}) {
        const Frame f = frenet_frame(helix1(s), helix2(s), {0, 0, 1});
        CHECK(f.defined);
        check_orthonormal(f);
        CHECK(glm::length(f.tangent - helix1(s) / c) < 1e-14);
        CHECK(glm::length(f.normal - glm::dvec3(-std::cos(s), -std::sin(s), 0.0)) < 1e-14);
        CHECK(glm::length(f.binormal - glm::dvec3(hb * std::sin(s), -hb * std::cos(s), ha) / c) < 1e-14);
    }
    // A straight line has no Frenet frame; the fallback is still a frame.
    const Frame line = frenet_frame({1, 1, 0}, {2, 2, 0}, {0, 0, 1});
    CHECK(!line.defined);
    check_orthonormal(line);
    CHECK(!frenet_frame({1, 0, 0}, {0, 0, 0}, {0, 0, 1}).defined);
}

TEST_CASE("rotation-minimizing frames on a helix: orthonormal, on the tangent, and far less twist than Frenet") {
    const double turns = 2.0 * 2.0 * kPi;
    const Sampled h = sample(helix, helix1, helix2, turns, 400);
    const auto rmf = rotation_minimizing_frames(h.points, h.tangents, {0, 0, 1});
    REQUIRE(rmf.size() == h.points.size());
    for (std::size_t k = 0; k < rmf.size(); ++k) {
        check_orthonormal(rmf[k]);
        CHECK(glm::length(rmf[k].tangent - h.tangents[k]) < 1e-15);
    }
    // Frenet turns about the tangent at the torsion rate: τ times the arc length.
    const double c2 = ha * ha + hb * hb;
    const double frenet = total_twist(h.frenet);
    CHECK(frenet == doctest::Approx(hb / c2 * std::sqrt(c2) * turns).epsilon(1e-3));
    const double rmf_twist = total_twist(rmf);
    CAPTURE(frenet);
    CAPTURE(rmf_twist);
    CHECK(rmf_twist < 1e-3 * frenet);
}

TEST_CASE("on a planar S curve the Frenet frame flips at each inflection; the rotation-minimizing one stays put") {
    const Sampled w = sample(wave, wave1, wave2, 2.0 * kPi - 0.6, 501);
    // Half a turn about the tangent at the inflection s = π.
    const double frenet = total_twist(w.frenet);
    CHECK(frenet == doctest::Approx(kPi).epsilon(1e-6));
    const auto rmf = rotation_minimizing_frames(w.points, w.tangents, {0, 0, 1});
    CHECK(total_twist(rmf) < 1e-9);
    for (const Frame& f : rmf) CHECK(glm::length(f.normal - glm::dvec3(0, 0, 1)) < 1e-9);
    // Started in the plane instead, the normal stays in the plane.
    for (const Frame& f : rotation_minimizing_frames(w.points, w.tangents, {0, 1, 0})) CHECK(std::abs(f.normal.z) < 1e-9);
}

TEST_CASE("camera path: through the keys, on the tangent, keyed orientations at the keys") {
    const std::vector<glm::dvec3> keys = {{-4, 0, 0}, {-2, 1, 0.5}, {0, -1, 1}, {2, 1, 0.5}, {4, 0, 0}};
    const std::vector<EulerAngles> looks = {{0, 0, 0}, {0.5, 0.3, 0}, {1.0, -0.2, 0.4}, {-0.5, 1.2, 0}, {0, 0, 0}};
    auto built = CameraPath::build(keys, looks);
    REQUIRE(built);
    const CameraPath& cam = built.value();
    CHECK(cam.segments() == 4);
    for (std::size_t i = 0; i < keys.size(); ++i) {
        for (int m = 0; m < kOrientationModeCount; ++m)
            CHECK(glm::length(cam.pose(double(i), OrientationMode(m)).position - keys[i]) < 1e-12);
        const glm::dmat3 want = matrix_from_euler(looks[i]);
        for (auto mode : {OrientationMode::Slerp, OrientationMode::Squad, OrientationMode::EulerAngles})
            CHECK(glm::length(cam.pose(double(i), mode).forward - want[0]) < 1e-9);
    }
    for (double u = 0.05; u < 4.0; u += 0.37) {
        const glm::dvec3 t = glm::normalize(cam.path().evaluate(u).first);
        for (auto mode : {OrientationMode::Frenet, OrientationMode::RotationMinimizing}) {
            const CameraPose p = cam.pose(u, mode);
            CHECK(glm::length(p.forward - t) < 1e-6);
            CHECK(std::abs(glm::dot(p.up, p.forward)) < 1e-9);
            CHECK(glm::length(glm::cross(p.forward, p.up) - p.right) < 1e-9);
        }
    }
    CHECK(!CameraPath::build(keys, {looks.begin(), looks.end() - 1}));
    CHECK(!CameraPath::build({keys[0]}, {looks[0]}));
}

TEST_CASE("camera path: componentwise Euler angles wobble and detour where slerp turns at a constant rate") {
    // Two looks 10° apart near the zenith, written with pitch 85° both times:
    // as angles they differ by half a turn in yaw and in roll (gimbal lock is near).
    const std::vector<glm::dvec3> keys = {{0, 0, 0}, {1, 0, 0}};
    const double up = 85.0 * kPi / 180.0;
    const std::vector<EulerAngles> looks = {{0, up, 0}, {kPi, up, kPi}};
    auto cam = CameraPath::build(keys, looks);
    REQUIRE(cam);
    const auto steps = [&](OrientationMode mode) {
        std::vector<double> out;
        for (int k = 0; k < 100; ++k)
            out.push_back(rotation_angle_between(cam->pose(k / 100.0, mode).orientation,
                                                 cam->pose((k + 1) / 100.0, mode).orientation));
        return out;
    };
    const auto slerp = steps(OrientationMode::Slerp), euler = steps(OrientationMode::EulerAngles);
    const auto [smin, smax] = std::minmax_element(slerp.begin(), slerp.end());
    const auto [emin, emax] = std::minmax_element(euler.begin(), euler.end());
    const double direct = rotation_angle_between(cam->key_orientations()[0], cam->key_orientations()[1]);
    CAPTURE(direct);
    CHECK(*smax - *smin < 1e-9);
    CHECK(std::accumulate(slerp.begin(), slerp.end(), 0.0) == doctest::Approx(direct));
    CHECK(std::accumulate(euler.begin(), euler.end(), 0.0) > 3.0 * direct);  // the detour
    CHECK(*emax - *emin < 1e-6);  // here at a constant rate, the long way round
    // Yaw and roll together while the pitch swings through level: the rate of turn
    // |ω|² = ψ'² + θ'² + φ'² + 2ψ'φ' sin θ varies along the segment (the wobble), by √(22.5 / 7.05).
    auto tilted = CameraPath::build(keys, {{0, -1.3, 0}, {2.0, 1.3, 2.0}});
    REQUIRE(tilted);
    cam = tilted;
    const auto wobble = steps(OrientationMode::EulerAngles);
    const auto [wmin, wmax] = std::minmax_element(wobble.begin(), wobble.end());
    CHECK(*wmax > 1.5 * *wmin);
    const auto even = steps(OrientationMode::Slerp);
    const auto [lo, hi] = std::minmax_element(even.begin(), even.end());
    CHECK(*hi - *lo < 1e-9);
}
