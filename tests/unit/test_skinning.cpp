// Planar skinning: the falloff weights are a partition of unity (and never
// negative), a vertex with all its weight on one bone moves rigidly under
// both blends, the planar dual quaternion of a single motion is that motion,
// and at the presets' strong bends dual-quaternion blending keeps the
// strip's area better than linear blend skinning (measured).
#include <doctest/doctest.h>

#include <cmath>

#include "math/skinning.hpp"

using namespace splinelab;

namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;

glm::dvec2 rotate(double a, glm::dvec2 v) { return {std::cos(a) * v.x - std::sin(a) * v.y, std::sin(a) * v.x + std::cos(a) * v.y}; }

}  // namespace

TEST_CASE("falloff weights are a partition of unity, non-negative, and one-hot far from the joints") {
    for (const std::vector<double>& lengths : {std::vector<double>{3, 2}, std::vector<double>{2, 1.5, 1}}) {
        double total = 0.0;
        for (double l : lengths) total += l;
        const StripMesh strip = make_strip(total, 0.4, 61);
        for (double falloff : {0.0, 0.2, 0.5, 5.0}) {
            const auto w = falloff_weights(strip.rest, lengths, falloff);
            REQUIRE(w.size() == strip.rest.size());
            for (const auto& wv : w) {
                double sum = 0.0;
                for (double x : wv) {
                    CHECK(x >= 0.0);
                    sum += x;
                }
                CHECK(sum == doctest::Approx(1.0).epsilon(1e-15));
            }
        }
        const auto w = falloff_weights(strip.rest, lengths, 0.2);
        CHECK(w.front()[0] == 1.0);  // the shoulder end belongs to the first bone
        CHECK(w.back().back() == 1.0);  // the tip to the last
    }
}

TEST_CASE("all weight on one bone moves the vertex rigidly, under both blends") {
    const std::vector<double> lengths{3, 2, 1.5};
    const std::vector<double> angles{20 * kDeg, 100 * kDeg, -70 * kDeg};
    const auto motions = bone_motions(lengths, angles);
    const StripMesh strip = make_strip(6.5, 0.5, 14);
    for (std::size_t bone = 0; bone < 3; ++bone) {
        std::vector<std::vector<double>> w(strip.rest.size(), std::vector<double>(3, 0.0));
        for (auto& wv : w) wv[bone] = 1.0;
        for (SkinningMethod m : {SkinningMethod::LinearBlend, SkinningMethod::DualQuaternion}) {
            const auto posed = skin_vertices(strip.rest, w, motions, m);
            // Distances between every pair of vertices are kept: a rigid motion.
            for (std::size_t a = 0; a < posed.size(); a += 5)
                for (std::size_t b = 0; b < posed.size(); b += 3)
                    CHECK(glm::length(posed[a] - posed[b]) ==
                          doctest::Approx(glm::length(strip.rest[a] - strip.rest[b])).epsilon(1e-12));
            CHECK(mesh_area(posed, strip.triangles) == doctest::Approx(mesh_area(strip.rest, strip.triangles)));
        }
    }
    // Bone 1's motion, written out: it turns by 120 degrees about the posed
    // elbow p_1 = R(20°)(3, 0), and its rest start (3, 0) lands there.
    const glm::dvec2 elbow = rotate(20 * kDeg, {3, 0});
    CHECK(glm::length(motions[1].apply({3, 0}) - elbow) < 1e-14);
    CHECK(glm::length(motions[1].apply({4, 0}) - (elbow + rotate(120 * kDeg, {1, 0}))) < 1e-14);
    // The planar dual quaternion of one motion (and of its half-and-half with itself) is that motion.
    for (const auto& m : motions) {
        const RigidMotion2 q = dual_quaternion_blend({m, m}, {0.5, 0.5});
        CHECK(std::remainder(q.angle - m.angle, 2 * 3.14159265358979323846) == doctest::Approx(0.0).epsilon(1e-12));
        CHECK(glm::length(q.translation - m.translation) < 1e-12);
    }
}

TEST_CASE("at a strong bend dual-quaternion blending keeps the area better than linear blending") {
    struct Case {
        std::vector<double> lengths, angles_deg;
        double falloff;
    };
    // The skinning demo's presets with a blend zone, at their strongest bend
    // (falloff: the preset's fraction times the shorter bone), and a mild bend.
    for (const Case& c : {Case{{3, 3}, {0, 120}, 0.27 * 3}, Case{{3, 3}, {0, 150}, 0.4 * 3},
                          Case{{2.5, 2, 1.5}, {10, 80, 70}, 0.3 * 1.5}, Case{{3, 3}, {0, 60}, 0.27 * 3}}) {
        double total = 0.0;
        for (double l : c.lengths) total += l;
        const StripMesh strip = make_strip(total, 0.5, 41);
        const auto w = falloff_weights(strip.rest, c.lengths, c.falloff);
        std::vector<double> angles;
        for (double a : c.angles_deg) angles.push_back(a * kDeg);
        const auto motions = bone_motions(c.lengths, angles);
        const double rest = mesh_area(strip.rest, strip.triangles);
        const double lbs = mesh_area(skin_vertices(strip.rest, w, motions, SkinningMethod::LinearBlend), strip.triangles);
        const double dqs = mesh_area(skin_vertices(strip.rest, w, motions, SkinningMethod::DualQuaternion), strip.triangles);
        CAPTURE(rest);
        CAPTURE(lbs);
        CAPTURE(dqs);
        CHECK(lbs < rest);  // the collapsing elbow loses area
        CHECK(std::abs(dqs - rest) < std::abs(lbs - rest));
    }
}
