// Bezier curves: de Casteljau against the Bernstein sum and the matrix form,
// basis properties, derivative against finite differences, split, elevation.
#include <doctest/doctest.h>

#include <cmath>

#include "math/bezier.hpp"
#include "test_helpers.hpp"

using namespace splinelab;
using splinelab::test::distance;
using splinelab::test::parameters;
using splinelab::test::random_points;

TEST_CASE("Bernstein basis: partition of unity, non-negativity, closed form") {
    for (int n = 0; n <= 12; ++n) {
        for (double t : parameters(23)) {
            const auto b = bernstein_basis(n, t);
            REQUIRE(b.size() == std::size_t(n + 1));
            double sum = 0;
            for (int i = 0; i <= n; ++i) {
                CHECK(b[std::size_t(i)] >= 0.0);
                sum += b[std::size_t(i)];
                // Closed form C(n,i) t^i (1-t)^(n-i), computed independently.
                double binom = 1;
                for (int k = 1; k <= i; ++k) binom = binom * double(n - i + k) / double(k);
                const double closed = binom * std::pow(t, i) * std::pow(1 - t, n - i);
                CHECK(b[std::size_t(i)] == doctest::Approx(closed).epsilon(1e-12));
            }
            CHECK(sum == doctest::Approx(1.0).epsilon(1e-14));
        }
    }
    CHECK(bernstein(3, -1, 0.5) == 0.0);
    CHECK(bernstein(3, 4, 0.5) == 0.0);
}

TEST_CASE_TEMPLATE("de Casteljau agrees with the Bernstein sum", P, glm::dvec2, glm::dvec3) {
    for (std::size_t n = 1; n <= 10; ++n) {
        const auto curve = BezierCurve<P>::from_points(random_points<P>(n, unsigned(n)));
        REQUIRE(curve.ok());
        for (double t : parameters(31)) {
            CHECK(distance(curve->evaluate(t), curve->evaluate_bernstein(t)) < 1e-13);
        }
    }
}

TEST_CASE_TEMPLATE("end points are interpolated and the curve stays in its bounds", P, glm::dvec2, glm::dvec3) {
    const auto pts = random_points<P>(6, 7);
    const auto curve = BezierCurve<P>::from_points(pts).value();
    CHECK(distance(curve.evaluate(0.0), pts.front()) < 1e-15);
    CHECK(distance(curve.evaluate(1.0), pts.back()) < 1e-15);
    const auto box = curve.control_bounds();
    for (double t : parameters(101)) CHECK(box.contains(curve.evaluate(t), 1e-14));
}

TEST_CASE("convex hull property in 2D") {
    for (unsigned seed = 1; seed <= 5; ++seed) {
        const auto pts = random_points<glm::dvec2>(7, seed);
        const auto hull = convex_hull(pts);
        const auto curve = BezierCurve<glm::dvec2>::from_points(pts).value();
        for (double t : parameters(64)) CHECK(convex_polygon_contains(hull, curve.evaluate(t), 1e-12));
    }
    // And the hull test is not vacuous: a point far outside is rejected.
    const auto hull = convex_hull(random_points<glm::dvec2>(7, 1));
    CHECK_FALSE(convex_polygon_contains(hull, glm::dvec2(5, 5)));
}

TEST_CASE("convex hull of a square with interior and duplicate points") {
    const std::vector<glm::dvec2> pts{{0, 0}, {1, 0}, {1, 1}, {0, 1}, {0.5, 0.5}, {1, 0}, {0.5, 0}};
    const auto hull = convex_hull(pts);
    CHECK(hull.size() == 4);
}

TEST_CASE("affine invariance: transforming control points transforms the curve") {
    const auto pts = random_points<glm::dvec2>(5, 3);
    const glm::dmat2 a{1.3, 0.4, -0.7, 0.9};
    const glm::dvec2 shift{2.0, -1.0};
    std::vector<glm::dvec2> moved;
    for (const auto& p : pts) moved.push_back(a * p + shift);
    const auto c1 = BezierCurve<glm::dvec2>::from_points(pts).value();
    const auto c2 = BezierCurve<glm::dvec2>::from_points(moved).value();
    for (double t : parameters(17)) CHECK(distance(a * c1.evaluate(t) + shift, c2.evaluate(t)) < 1e-13);
}

TEST_CASE("de Casteljau levels shrink by one and end in p(t)") {
    const auto curve = BezierCurve<glm::dvec2>::from_points(random_points<glm::dvec2>(5, 11)).value();
    const auto levels = curve.de_casteljau_levels(0.3);
    REQUIRE(levels.size() == 5);
    for (std::size_t k = 0; k < levels.size(); ++k) CHECK(levels[k].size() == 5 - k);
    CHECK(distance(levels.back()[0], curve.evaluate(0.3)) < 1e-15);
}

TEST_CASE_TEMPLATE("derivative agrees with central finite differences", P, glm::dvec2, glm::dvec3) {
    const auto curve = BezierCurve<P>::from_points(random_points<P>(6, 5)).value();
    const auto d = curve.derivative();
    CHECK(d.degree() == curve.degree() - 1);
    const double h = 1e-5;
    for (double t : parameters(11)) {
        const P fd = (curve.evaluate(t + h) - curve.evaluate(t - h)) / (2 * h);
        CHECK(distance(curve.tangent(t), fd) < 1e-8);
    }
    // End tangents are n (P1 - P0) and n (Pn - Pn-1), as in the lecture.
    const auto& c = curve.control();
    CHECK(distance(curve.tangent(0.0), 5.0 * (c[1] - c[0])) < 1e-13);
    CHECK(distance(curve.tangent(1.0), 5.0 * (c[5] - c[4])) < 1e-13);
}

TEST_CASE("derivative of a single point is zero") {
    const auto c = BezierCurve<glm::dvec2>::from_points({{1, 2}}).value();
    CHECK(c.degree() == 0);
    CHECK(glm::length(c.tangent(0.5)) == 0.0);
}

TEST_CASE("split at t reproduces both halves of the curve") {
    const auto curve = BezierCurve<glm::dvec2>::from_points(random_points<glm::dvec2>(5, 9)).value();
    const double t0 = 0.35;
    const auto [left, right] = curve.split(t0);
    CHECK(left.degree() == curve.degree());
    CHECK(right.degree() == curve.degree());
    for (double s : parameters(21)) {
        CHECK(distance(left.evaluate(s), curve.evaluate(s * t0)) < 1e-13);
        CHECK(distance(right.evaluate(s), curve.evaluate(t0 + s * (1 - t0))) < 1e-13);
    }
}

TEST_CASE("degree elevation keeps the curve and adds one point") {
    const auto curve = BezierCurve<glm::dvec3>::from_points(random_points<glm::dvec3>(4, 2)).value();
    auto e = curve.elevated();
    for (int k = 0; k < 3; ++k) e = e.elevated();
    CHECK(e.degree() == curve.degree() + 4);
    for (double t : parameters(25)) CHECK(distance(e.evaluate(t), curve.evaluate(t)) < 1e-13);
}

TEST_CASE_TEMPLATE("cubic matrix form agrees with de Casteljau", P, glm::dvec2, glm::dvec3) {
    const auto pts = random_points<P>(4, 13);
    const auto curve = BezierCurve<P>::from_points(pts).value();
    const std::array<P, 4> g{pts[0], pts[1], pts[2], pts[3]};
    for (double t : parameters(19)) CHECK(distance(evaluate_cubic_matrix_form(g, t), curve.evaluate(t)) < 1e-13);
}

TEST_CASE("invalid control points are rejected with a message") {
    const auto empty = BezierCurve<glm::dvec2>::from_points({});
    CHECK_FALSE(empty.ok());
    CHECK(empty.error() == "need at least 1 control points, got 0");
    const auto nan = BezierCurve<glm::dvec2>::from_points({{0, 0}, {std::nan(""), 1}});
    CHECK_FALSE(nan.ok());
    CHECK(nan.error() == "control point[1] is not a finite number");
    const auto inf = BezierCurve<glm::dvec3>::from_points({{0, 0, HUGE_VAL}});
    CHECK_FALSE(inf.ok());
}
