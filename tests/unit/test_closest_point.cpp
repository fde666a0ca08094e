// Closest point on a curve: circle arcs against the radial projection, ends
// for queries beyond them, and spline queries against brute-force sampling.
#include <doctest/doctest.h>

#include <cmath>

#include "math/closest_point.hpp"
#include "math/natural_cubic.hpp"
#include "test_helpers.hpp"

using namespace splinelab;
using splinelab::test::distance;

namespace {

const double kPi = std::acos(-1.0);

// Unit-speed circle arc of radius r from angle 0 to `end`, with and without p''.
auto arc(double r, double end) {
    return function_curve([r](double u) { return r * glm::dvec2(std::cos(u), std::sin(u)); },
                          [r](double u) { return r * glm::dvec2(-std::sin(u), std::cos(u)); },
                          [r](double u) { return -r * glm::dvec2(std::cos(u), std::sin(u)); }, 0.0, end);
}
auto arc_without_second(double r, double end) {
    return function_curve([r](double u) { return r * glm::dvec2(std::cos(u), std::sin(u)); },
                          [r](double u) { return r * glm::dvec2(-std::sin(u), std::cos(u)); }, 0.0, end);
}

template <class Curve, class P>
ClosestPoint<P> brute_force(const Curve& curve, const P& q, int n) {
    ClosestPoint<P> best{0, curve.position(curve.domain_start()), 1e300};
    for (int k = 0; k <= n; ++k) {
        const double u = curve.domain_start() + (curve.domain_end() - curve.domain_start()) * k / n;
        const P p = curve.position(u);
        if (distance(p, q) < best.distance) best = {u, p, distance(p, q)};
    }
    return best;
}

}  // namespace

TEST_CASE("a point near a circle arc projects radially") {
    const double r = 2.0;
    const auto c = arc(r, 1.5 * kPi);
    const auto c_gn = arc_without_second(r, 1.5 * kPi);
    for (double angle = 0.05; angle < 1.5 * kPi; angle += 0.3) {
        for (double radius : {0.3, 1.9, 2.0, 2.2, 7.0}) {
            const glm::dvec2 q = radius * glm::dvec2(std::cos(angle), std::sin(angle));
            for (const auto& hit : {closest_point(c, q), closest_point(c_gn, q)}) {
                CHECK(hit.parameter == doctest::Approx(angle).epsilon(1e-10));
                CHECK(hit.distance == doctest::Approx(std::abs(radius - r)).epsilon(1e-10).scale(1));
                CHECK(distance(hit.point, c.position(hit.parameter)) == 0.0);
            }
        }
    }
    // The centre is equally far from every point.
    CHECK(closest_point(c, glm::dvec2(0, 0)).distance == doctest::Approx(r));
}

TEST_CASE("a point beyond an end gets the end") {
    const auto c = arc(1.0, kPi / 2);
    // Below the x axis, outside the quarter arc: the start (1, 0) is nearest.
    const auto below = closest_point(c, glm::dvec2(1.5, -2.0));
    CHECK(below.parameter == 0.0);
    CHECK(distance(below.point, glm::dvec2(1, 0)) < 1e-15);
    CHECK(below.distance == doctest::Approx(std::sqrt(0.25 + 4.0)));
    // Left of the y axis: the end (0, 1).
    const auto left = closest_point(c, glm::dvec2(-3.0, 1.2));
    CHECK(left.parameter == doctest::Approx(kPi / 2));
    CHECK(distance(left.point, glm::dvec2(0, 1)) < 1e-12);
}

TEST_CASE_TEMPLATE("spline queries agree with brute-force dense sampling", P, glm::dvec2, glm::dvec3) {
    const auto pts = splinelab::test::random_points<P>(8, 17);
    const auto spline = natural_cubic_spline(pts, Parameterization::ChordLength).value();
    const auto curve = spline_curve(spline);
    const auto queries = splinelab::test::random_points<P>(40, 99);
    for (const P& q : queries) {
        const auto hit = closest_point(curve, 1.5 * q);
        const auto brute = brute_force(curve, 1.5 * q, 200000);
        // Never worse than the dense samples, and at most the sample spacing's effect better.
        CHECK(hit.distance <= brute.distance + 1e-12);
        CHECK(hit.distance >= brute.distance - 1e-8);
        CHECK(hit.parameter >= spline.domain_start());
        CHECK(hit.parameter <= spline.domain_end());
        CHECK(hit.distance == doctest::Approx(distance(spline.evaluate(hit.parameter), 1.5 * q)));
        // At an interior minimum, p - q is perpendicular to the tangent.
        if (hit.parameter > spline.domain_start() && hit.parameter < spline.domain_end()) {
            const P t = glm::normalize(spline.derivative(hit.parameter));
            CHECK(std::abs(glm::dot(hit.point - 1.5 * q, t)) < 1e-9);
        }
    }
}

TEST_CASE("few samples are raised to two, a NaN query does not crash") {
    const auto c = arc(1.0, kPi);
    const auto hit = closest_point(c, glm::dvec2(0.0, 3.0), 0);
    CHECK(hit.parameter == doctest::Approx(kPi / 2));
    const auto nan = closest_point(c, glm::dvec2(std::nan(""), 0.0));
    CHECK(nan.parameter == 0.0);
    CHECK(std::isnan(nan.distance));
}
