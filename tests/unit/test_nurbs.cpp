// NURBS: exact circles (9- and 7-point) and ellipse arcs, unit weights equal
// to the plain B-spline, invariance under scaling all weights, the rational
// basis sum against homogeneous de Boor, the quotient-rule tangent, errors.
#include <doctest/doctest.h>

#include <cmath>
#include <random>

#include "math/bspline.hpp"
#include "math/nurbs.hpp"
#include "test_helpers.hpp"

using namespace splinelab;
using splinelab::test::distance;
using splinelab::test::random_points;

namespace {

constexpr double kPi = 3.14159265358979323846;

std::vector<double> random_weights(std::size_t n, unsigned seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> uni(0.2, 3.0);
    std::vector<double> w(n);
    for (auto& x : w) x = uni(rng);
    return w;
}

std::vector<double> dense_parameters(double a, double b, int count) {
    std::vector<double> us;
    for (int i = 0; i < count; ++i) us.push_back(a + (b - a) * double(i) / double(count - 1));
    return us;
}

}  // namespace

TEST_CASE("the 9-point circle has the textbook knots and weights and is exact") {
    const glm::dvec2 center{1.5, -2.0};
    const double radius = 3.0;
    const auto circle = nurbs_circle_9_point(center, radius);
    REQUIRE(circle.ok());
    CHECK(circle->degree() == 2);
    const std::vector<double> knots{0, 0, 0, 0.25, 0.25, 0.5, 0.5, 0.75, 0.75, 1, 1, 1};
    CHECK(circle->knots().values() == knots);
    REQUIRE(circle->weights().size() == 9);
    for (std::size_t i = 0; i < 9; ++i) {
        const double expected = i % 2 == 0 ? 1.0 : std::sqrt(2.0) / 2.0;
        CHECK(circle->weights()[i] == doctest::Approx(expected).epsilon(1e-15));
    }
    // The odd control points are the corners of the circumscribed square.
    CHECK(distance(circle->control()[1], center + glm::dvec2(radius, radius)) < 1e-14);
    for (double u : dense_parameters(0.0, 1.0, 1001)) {
        CHECK(std::abs(distance(circle->evaluate(u), center) - radius) < 1e-12);
    }
    CHECK(distance(circle->evaluate(0.0), circle->evaluate(1.0)) < 1e-14);
    CHECK(distance(circle->evaluate(0.25), center + glm::dvec2(0, radius)) < 1e-14);
}

TEST_CASE("the 7-point circle on a circumscribed triangle is exact") {
    const glm::dvec2 center{-0.5, 0.25};
    const double radius = 0.75;
    const auto circle = nurbs_circle_7_point(center, radius);
    REQUIRE(circle.ok());
    CHECK(circle->knots().values() == std::vector<double>{0, 0, 0, 1.0 / 3, 1.0 / 3, 2.0 / 3, 2.0 / 3, 1, 1, 1});
    REQUIRE(circle->weights().size() == 7);
    for (std::size_t i = 0; i < 7; ++i) CHECK(circle->weights()[i] == doctest::Approx(i % 2 == 0 ? 1.0 : 0.5));
    // The corners of an equilateral triangle around a circle of radius r sit at 2r.
    for (std::size_t i = 1; i < 7; i += 2) CHECK(distance(circle->control()[i], center) == doctest::Approx(2 * radius));
    for (double u : dense_parameters(0.0, 1.0, 1001)) {
        CHECK(std::abs(distance(circle->evaluate(u), center) - radius) < 1e-12);
    }
}

TEST_CASE("circles in a tilted plane in 3D are exact") {
    const glm::dvec3 center{0.3, -1.0, 2.0};
    const glm::dvec3 axis_u = glm::normalize(glm::dvec3(1, 2, 2)) * 1.7;
    const glm::dvec3 axis_v = glm::normalize(glm::cross(glm::dvec3(1, 2, 2), glm::dvec3(0, 0, 1))) * 1.7;
    const glm::dvec3 normal = glm::normalize(glm::cross(axis_u, axis_v));
    for (const auto& circle : {nurbs_circle_9_point(center, axis_u, axis_v).value(),
                               nurbs_circle_7_point(center, axis_u, axis_v).value()}) {
        for (double u : dense_parameters(0.0, 1.0, 501)) {
            const glm::dvec3 q = circle.evaluate(u);
            CHECK(std::abs(glm::length(q - center) - 1.7) < 1e-12);
            CHECK(std::abs(glm::dot(q - center, normal)) < 1e-12);
        }
    }
}

TEST_CASE("ellipse arcs of any span satisfy the implicit equation and hit their end angles") {
    const glm::dvec2 center{2.0, 1.0};
    const double a = 3.0, b = 1.25;
    const std::vector<std::pair<double, double>> spans{
        {0.0, 0.3}, {0.2, kPi / 2}, {-1.0, 1.5}, {0.5, 0.5 + kPi}, {1.0, 1.0 + 1.5 * kPi + 0.1},
        {0.0, 2 * kPi}, {3.0, -1.0}, {0.0, -2 * kPi}};
    for (const auto& [start, end] : spans) {
        const auto arc = nurbs_ellipse_arc(center, glm::dvec2(a, 0), glm::dvec2(0, b), start, end);
        REQUIRE(arc.ok());
        // Arcs of at most 90 degrees: 2 * ceil(|sweep| / 90deg) + 1 control points.
        const auto arcs = static_cast<std::size_t>(std::ceil(std::abs(end - start) / (kPi / 2) - 1e-9));
        CHECK(arc->control().size() == 2 * std::max<std::size_t>(1, arcs) + 1);
        for (double w : arc->weights()) CHECK(w >= std::sqrt(2.0) / 2 - 1e-15);
        for (double u : dense_parameters(0.0, 1.0, 401)) {
            const glm::dvec2 q = arc->evaluate(u) - center;
            CHECK(std::abs((q.x / a) * (q.x / a) + (q.y / b) * (q.y / b) - 1.0) < 1e-12);
        }
        CHECK(distance(arc->evaluate(0.0), center + glm::dvec2(a * std::cos(start), b * std::sin(start))) < 1e-14);
        CHECK(distance(arc->evaluate(1.0), center + glm::dvec2(a * std::cos(end), b * std::sin(end))) < 1e-14);
        // The arc stays on the swept side: the angle at the middle lies between the ends.
        const glm::dvec2 mid = arc->evaluate(0.5) - center;
        const double mid_angle = (start + end) / 2;
        CHECK(distance(mid, glm::dvec2(a * std::cos(mid_angle), b * std::sin(mid_angle))) < 0.5 * a);
    }
}

TEST_CASE("ellipses from conjugate (non-orthogonal) axes are exact") {
    // c + cos t U + sin t V with skewed U, V: an affine image of the unit
    // circle, so M^-1 (q - c) must lie on the unit circle.
    const glm::dvec2 center{0.0, 0.0}, axis_u{2.0, 0.5}, axis_v{-0.7, 1.1};
    const glm::dmat2 m{axis_u, axis_v};
    const glm::dmat2 inverse = glm::inverse(m);
    const auto ellipse = nurbs_ellipse_arc(center, axis_u, axis_v, 0.0, 2 * kPi).value();
    for (double u : dense_parameters(0.0, 1.0, 301)) {
        CHECK(std::abs(glm::length(inverse * (ellipse.evaluate(u) - center)) - 1.0) < 1e-12);
    }
}

TEST_CASE_TEMPLATE("with all weights 1 a NURBS curve is the plain B-spline", P, glm::dvec2, glm::dvec3) {
    for (int p = 1; p <= kMaxDegree; ++p) {
        const auto pts = random_points<P>(std::size_t(p) + 5, unsigned(p));
        const auto nurbs = NurbsCurve<P>::open_uniform(pts, std::vector<double>(pts.size(), 1.0), p).value();
        const auto plain = BSpline<P>::open_uniform(pts, p).value();
        for (double u : dense_parameters(0.0, 1.0, 37)) {
            CHECK(distance(nurbs.evaluate(u), plain.evaluate(u)) < 1e-14);
            CHECK(distance(nurbs.tangent(u), plain.tangent(u)) < 1e-11 * (1 + glm::length(plain.tangent(u))));
        }
    }
}

TEST_CASE_TEMPLATE("scaling all weights by one factor leaves the curve unchanged", P, glm::dvec2, glm::dvec3) {
    for (int p = 1; p <= kMaxDegree; ++p) {
        const auto pts = random_points<P>(std::size_t(p) + 4, unsigned(p) + 9);
        const auto w = random_weights(pts.size(), unsigned(p));
        const auto c1 = NurbsCurve<P>::open_uniform(pts, w, p).value();
        for (double factor : {0.001, 3.5, 1000.0}) {
            std::vector<double> scaled = w;
            for (auto& x : scaled) x *= factor;
            const auto c2 = NurbsCurve<P>::open_uniform(pts, scaled, p).value();
            for (double u : dense_parameters(0.0, 1.0, 29)) {
                CHECK(distance(c1.evaluate(u), c2.evaluate(u)) < 1e-13);
                CHECK(distance(c1.tangent(u), c2.tangent(u)) < 1e-10 * (1 + glm::length(c1.tangent(u))));
            }
        }
    }
}

TEST_CASE_TEMPLATE("homogeneous de Boor agrees with the rational basis sum", P, glm::dvec2, glm::dvec3) {
    for (int p = 1; p <= kMaxDegree; ++p) {
        const auto pts = random_points<P>(std::size_t(p) + 6, unsigned(p) + 3);
        const auto kv = KnotVector::uniform(p, pts.size()).value();
        const auto curve = NurbsCurve<P>::create(pts, random_weights(pts.size(), unsigned(p) + 1), kv).value();
        for (double u : dense_parameters(curve.domain_begin(), curve.domain_end(), 53)) {
            CHECK(distance(curve.evaluate(u), curve.evaluate_rational_basis(u)) < 1e-13);
        }
        // The end points of an open-uniform NURBS are still P_0 and P_(n-1).
        const auto clamped = NurbsCurve<P>::open_uniform(pts, random_weights(pts.size(), 2), p).value();
        CHECK(distance(clamped.evaluate(0.0), pts.front()) < 1e-14);
        CHECK(distance(clamped.evaluate(1.0), pts.back()) < 1e-14);
    }
}

TEST_CASE_TEMPLATE("the quotient-rule tangent agrees with finite differences", P, glm::dvec2, glm::dvec3) {
    const double h = 1e-6;
    for (int p = 1; p <= kMaxDegree; ++p) {
        const auto pts = random_points<P>(std::size_t(p) + 5, unsigned(p) + 60);
        const auto curve = NurbsCurve<P>::open_uniform(pts, random_weights(pts.size(), unsigned(p) + 5), p).value();
        const double knot_step = 1.0 / 5.0;
        for (double u : dense_parameters(0.01, 0.99, 25)) {
            const double offset = std::fmod(u, knot_step);
            if (offset < 2 * h || knot_step - offset < 2 * h) continue;  // off the knots
            const P fd = (curve.evaluate(u + h) - curve.evaluate(u - h)) / (2 * h);
            CHECK(distance(curve.tangent(u), fd) < 1e-6 * (1 + glm::length(fd)));
        }
    }
}

TEST_CASE("a circle's tangent is perpendicular to its radius") {
    const auto circle = nurbs_circle_9_point(glm::dvec2(0.5, 0.5), 2.0).value();
    for (double u : dense_parameters(0.0, 1.0, 101)) {
        const glm::dvec2 radial = circle.evaluate(u) - glm::dvec2(0.5, 0.5);
        const glm::dvec2 t = circle.tangent(u);
        CHECK(std::abs(glm::dot(radial, t)) < 1e-12 * glm::length(t));
        CHECK(glm::length(t) > 0.0);
    }
}

TEST_CASE("invalid NURBS input is rejected with a message naming the problem") {
    using N = NurbsCurve<glm::dvec2>;
    const auto pts = random_points<glm::dvec2>(4, 1);
    CHECK(N::open_uniform(pts, {1, 1, 1}, 2).error() == "got 3 weights for 4 control points");
    CHECK(N::open_uniform(pts, {1, 0, 1, 1}, 2).error() == "weight[1] must be positive, got 0");
    CHECK(N::open_uniform(pts, {1, 1, -0.5, 1}, 2).error() == "weight[2] must be positive, got -0.5");
    CHECK(N::open_uniform(pts, {1, 1, 1, std::nan("")}, 2).error() == "weight[3] is not a finite number");
    CHECK(N::open_uniform(pts, {HUGE_VAL, 1, 1, 1}, 2).error() == "weight[0] is not a finite number");
    CHECK(N::open_uniform(pts, {1, 1, 1, 1}, 0).error() == "degree must be between 1 and 7, got 0");
    CHECK(N::from_knots(pts, {1, 1, 1, 1}, 8, {}).error() == "degree must be between 1 and 7, got 8");
    CHECK(N::open_uniform(pts, {1, 1, 1, 1}, 4).error() == "need at least 5 control points, got 4 (degree 4)");
    CHECK(N::from_knots(pts, {1, 1, 1, 1}, 1, {0, 1, 1, 1, 2, 3}).error() ==
          "knot 1 has multiplicity 3, more than degree + 1 = 2");
    CHECK(N::create(pts, {1, 1, 1, 1}, KnotVector::uniform(1, 5).value()).error() ==
          "knot vector is for 5 control points, got 4");
    CHECK(N::create({{0, 0}, {std::nan(""), 0}}, {1, 1}, KnotVector::uniform(1, 2).value()).error() ==
          "control point[1] is not a finite number");
}

TEST_CASE("invalid conic input is rejected with a message") {
    const glm::dvec2 c{0, 0};
    CHECK(nurbs_circle_9_point(c, 0.0).error() == "circle radius must be positive, got 0");
    CHECK(nurbs_circle_7_point(c, -1.0).error() == "circle radius must be positive, got -1");
    CHECK(nurbs_circle_9_point(c, std::nan("")).error() == "circle radius is not a finite number");
    CHECK(nurbs_circle_9_point(glm::dvec2(HUGE_VAL, 0), 1.0).error() == "conic center is not a finite number");
    CHECK(nurbs_circle_7_point(c, glm::dvec2(1, 1), glm::dvec2(2, 2)).error() ==
          "conic axes are zero or parallel: the conic would be degenerate");
    CHECK(nurbs_ellipse_arc(glm::dvec3(0.0), glm::dvec3(0.0), glm::dvec3(0, 1, 0), 0.0, 1.0).error() ==
          "conic axes are zero or parallel: the conic would be degenerate");
    CHECK(nurbs_ellipse_arc(c, glm::dvec2(1, 0), glm::dvec2(0, std::nan("")), 0.0, 1.0).error() ==
          "conic axis is not a finite number");
    CHECK(nurbs_ellipse_arc(c, glm::dvec2(1, 0), glm::dvec2(0, 1), 0.0, std::nan("")).error() ==
          "arc angle is not a finite number");
    CHECK(nurbs_ellipse_arc(c, glm::dvec2(1, 0), glm::dvec2(0, 1), 1.0, 1.0).error() == "arc has a zero angle span");
    CHECK(nurbs_ellipse_arc(c, glm::dvec2(1, 0), glm::dvec2(0, 1), 0.0, 7.0).error() ==
          "arc spans more than a full turn");
}
