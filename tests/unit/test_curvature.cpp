// Curvature: circles (1/r, any speed, any orientation in 3D), a helix and a
// sine graph against their closed forms, lines, and the curvature comb.
#include <doctest/doctest.h>

#include <cmath>

#include "math/arc_length.hpp"
#include "math/curvature.hpp"
#include "math/natural_cubic.hpp"
#include "test_helpers.hpp"

using namespace splinelab;
using splinelab::test::distance;

TEST_CASE("a circle of radius r has curvature 1/r, signed by its direction, at any speed") {
    for (double r : {0.25, 1.0, 40.0}) {
        for (double u = 0.1; u < 3.0; u += 0.37) {
            // Angle u^2: derivatives by the chain rule.
            const double a = u * u, da = 2 * u, dda = 2;
            const glm::dvec2 dir(std::cos(a), std::sin(a)), perp(-std::sin(a), std::cos(a));
            const glm::dvec2 d1 = r * da * perp;
            const glm::dvec2 d2 = r * (dda * perp - da * da * dir);
            CHECK(signed_curvature(d1, d2) == doctest::Approx(1.0 / r).epsilon(1e-12));
            CHECK(signed_curvature(-d1, d2) == doctest::Approx(-1.0 / r).epsilon(1e-12));  // clockwise
            CHECK(curvature(-d1, d2) == doctest::Approx(1.0 / r).epsilon(1e-12));
        }
    }
}

TEST_CASE("3D: a tilted circle has 1/r, a helix r / (r^2 + c^2)") {
    const glm::dvec3 e1 = glm::normalize(glm::dvec3(1, 2, 2)), e2 = glm::normalize(glm::cross(e1, {0, 0, 1}));
    const double r = 3.0, c = 0.7;
    for (double u = 0.0; u < 6.0; u += 0.5) {
        const glm::dvec3 d1 = r * (-std::sin(u) * e1 + std::cos(u) * e2);
        const glm::dvec3 d2 = -r * (std::cos(u) * e1 + std::sin(u) * e2);
        CHECK(curvature(d1, d2) == doctest::Approx(1.0 / r).epsilon(1e-12));
        const glm::dvec3 h1(-r * std::sin(u), r * std::cos(u), c), h2(-r * std::cos(u), -r * std::sin(u), 0);
        CHECK(curvature(h1, h2) == doctest::Approx(r / (r * r + c * c)).epsilon(1e-12));
    }
}

TEST_CASE("straight lines have zero curvature, stationary points give 0 instead of NaN") {
    // A line traversed with acceleration: p'' parallel to p'.
    const glm::dvec3 dir(1, -2, 0.5);
    CHECK(curvature(3.0 * dir, -7.0 * dir) == 0.0);
    CHECK(signed_curvature(glm::dvec2(2, 1), glm::dvec2(6, 3)) == 0.0);
    CHECK(signed_curvature(glm::dvec2(0, 0), glm::dvec2(1, 0)) == 0.0);
    CHECK(curvature(glm::dvec3(0.0), glm::dvec3(1, 0, 0)) == 0.0);
    CHECK(signed_curvature(glm::dvec2(1e-120, 0), glm::dvec2(0, 1)) == 0.0);
}

TEST_CASE("an S curve: curvature follows the closed form and flips sign at the inflection") {
    // p(u) = (u, sin u): kappa = -sin u / (1 + cos^2 u)^(3/2).
    const auto s = function_curve([](double u) { return glm::dvec2(u, std::sin(u)); },
                                  [](double u) { return glm::dvec2(1, std::cos(u)); },
                                  [](double u) { return glm::dvec2(0, -std::sin(u)); }, -3.0, 3.0);
    for (double u = -3.0; u <= 3.0; u += 0.25) {
        CHECK(signed_curvature_at(s, u) ==
              doctest::Approx(-std::sin(u) / std::pow(1 + std::cos(u) * std::cos(u), 1.5)).epsilon(1e-12));
        CHECK(curvature_at(s, u) == doctest::Approx(std::abs(signed_curvature_at(s, u))));
    }
    CHECK(signed_curvature_at(s, -1.0) > 0.0);
    CHECK(signed_curvature_at(s, 1.0) < 0.0);

    // The same on an interpolating spline through an S: the comb changes side.
    const std::vector<glm::dvec2> pts{{0, 0}, {1, 1}, {2, 0}, {3, -1}, {4, 0}};
    const auto spline = natural_cubic_spline(pts, Parameterization::Uniform).value();
    const auto comb = curvature_comb(spline_curve(spline), {0.8, 2.0, 3.2}, 0.5);
    REQUIRE(comb.size() == 3);
    CHECK(comb[0].curvature < 0.0);  // the hump turns right
    CHECK(std::abs(comb[1].curvature) < 1e-12);  // inflection, by symmetry
    CHECK(comb[2].curvature > 0.0);
    CHECK(comb[0].tip.y < comb[0].foot.y);  // the tooth points to the side the curve turns to
    CHECK(comb[2].tip.y > comb[2].foot.y);
}

TEST_CASE("comb teeth: unit normal perpendicular to the tangent, tip at scale * kappa") {
    const double r = 2.0, scale = 3.0;
    for (double a = 0.0; a < 6.0; a += 0.7) {
        const glm::dvec2 p = r * glm::dvec2(std::cos(a), std::sin(a));
        const glm::dvec2 d1 = r * glm::dvec2(-std::sin(a), std::cos(a)), d2 = -p;
        const CombTooth t = comb_tooth(p, d1, d2, scale);
        CHECK(t.foot == p);
        CHECK(glm::length(t.normal) == doctest::Approx(1.0));
        CHECK(std::abs(glm::dot(t.normal, d1)) < 1e-14);
        // Counter-clockwise: the left normal points to the centre, the tooth has length scale / r.
        CHECK(distance(t.tip, p - p / r * (scale / r)) < 1e-14);
    }
    const CombTooth stationary = comb_tooth({1, 2}, {0, 0}, {1, 1}, 5.0);
    CHECK(stationary.tip == glm::dvec2(1, 2));
    CHECK(stationary.normal == glm::dvec2(0, 0));
    CHECK(stationary.curvature == 0.0);
}
