// Cubic Hermite segments and splines: the basis against its defining
// constraints, the matrix form, Bezier conversion against de Casteljau,
// non-uniform knots through cubic reproduction, C1 at knots, errors.
#include <doctest/doctest.h>

#include <cmath>

#include "math/bezier.hpp"
#include "math/hermite.hpp"
#include "test_helpers.hpp"

using namespace splinelab;
using splinelab::test::distance;
using splinelab::test::parameters;
using splinelab::test::random_points;

TEST_CASE("Hermite basis meets the four constraints it was derived from") {
    // Value at 0, value at 1, slope at 0, slope at 1 of H0..H3 form the identity.
    const auto b0 = hermite_basis(0.0), b1 = hermite_basis(1.0);
    const auto d0 = hermite_basis_derivative(0.0), d1 = hermite_basis_derivative(1.0);
    for (std::size_t k = 0; k < 4; ++k) {
        CHECK(b0[k] == (k == 0 ? 1.0 : 0.0));
        CHECK(b1[k] == (k == 1 ? 1.0 : 0.0));
        CHECK(d0[k] == (k == 2 ? 1.0 : 0.0));
        CHECK(d1[k] == (k == 3 ? 1.0 : 0.0));
    }
    // The position weights sum to one (a translation moves the curve rigidly).
    for (double t : parameters(17)) {
        const auto b = hermite_basis(t);
        CHECK(b[0] + b[1] == doctest::Approx(1.0).epsilon(1e-15));
    }
}

TEST_CASE("Hermite basis derivatives agree with finite differences") {
    const double h = 1e-6;
    for (double t : parameters(13)) {
        const auto d = hermite_basis_derivative(t), dd = hermite_basis_second_derivative(t);
        const auto plus = hermite_basis(t + h), minus = hermite_basis(t - h);
        const auto dplus = hermite_basis_derivative(t + h), dminus = hermite_basis_derivative(t - h);
        for (std::size_t k = 0; k < 4; ++k) {
            CHECK(d[k] == doctest::Approx((plus[k] - minus[k]) / (2 * h)).epsilon(1e-7));
            CHECK(dd[k] == doctest::Approx((dplus[k] - dminus[k]) / (2 * h)).epsilon(1e-7));
        }
    }
}

TEST_CASE("Hermite matrix inverts the lecture's constraint matrix") {
    // Rows: p(0) = d, p(1) = a+b+c+d, p'(0) = c, p'(1) = 3a+2b+c, on (a b c d).
    const double c[4][4] = {{0, 0, 0, 1}, {1, 1, 1, 1}, {0, 0, 1, 0}, {3, 2, 1, 0}};
    const auto m = hermite_matrix();
    for (std::size_t i = 0; i < 4; ++i) {
        for (std::size_t j = 0; j < 4; ++j) {
            double sum = 0;
            for (std::size_t k = 0; k < 4; ++k) sum += c[i][k] * m[k][j];
            CHECK(sum == doctest::Approx(i == j ? 1.0 : 0.0));
        }
    }
}

TEST_CASE_TEMPLATE("Hermite segment: matrix form, end conditions, Bezier conversion", P, glm::dvec2, glm::dvec3) {
    const auto r = random_points<P>(4, 21);
    const CubicHermite<P> seg{r[0], r[1], r[2], r[3]};
    CHECK(distance(seg.evaluate(0.0), r[0]) < 1e-15);
    CHECK(distance(seg.evaluate(1.0), r[1]) < 1e-15);
    CHECK(distance(seg.derivative(0.0), r[2]) < 1e-14);
    CHECK(distance(seg.derivative(1.0), r[3]) < 1e-14);

    const auto control = seg.to_bezier();
    const auto bez = BezierCurve<P>::from_points({control.begin(), control.end()}).value();
    for (double t : parameters(21)) {
        CHECK(distance(seg.evaluate(t), evaluate_hermite_matrix_form<P>({r[0], r[1], r[2], r[3]}, t)) < 1e-14);
        CHECK(distance(seg.evaluate(t), bez.evaluate(t)) < 1e-14);
        CHECK(distance(seg.derivative(t), bez.tangent(t)) < 1e-13);
        CHECK(distance(seg.second_derivative(t), bez.derivative().tangent(t)) < 1e-12);
    }
    const auto back = CubicHermite<P>::from_bezier(seg.to_bezier());
    CHECK(distance(back.m0, seg.m0) < 1e-14);
    CHECK(distance(back.m1, seg.m1) < 1e-14);
    CHECK(distance(back.p1, seg.p1) == 0.0);
}

TEST_CASE("Hermite segment clamps its parameter and survives NaN") {
    const CubicHermite<glm::dvec2> seg{{0, 0}, {1, 0}, {0, 1}, {0, -1}};
    CHECK(distance(seg.evaluate(-3.0), seg.p0) == 0.0);
    CHECK(distance(seg.evaluate(7.0), seg.p1) == 0.0);
    CHECK(distance(seg.evaluate(std::nan("")), seg.p0) == 0.0);
}

TEST_CASE("a segment on an interval of length h has global tangents g0, g1") {
    const glm::dvec2 p0{0, 0}, p1{2, 1}, g0{1, 3}, g1{-2, 0.5};
    const double h = 0.25;
    const auto seg = hermite_on_interval(p0, p1, g0, g1, h);
    // du = h dt, so dp/du = (dp/dt) / h at the ends.
    CHECK(distance(seg.derivative(0.0) / h, g0) < 1e-14);
    CHECK(distance(seg.derivative(1.0) / h, g1) < 1e-14);
}

// A cubic in u, its derivatives written by hand: any Hermite spline fed its
// values and slopes at arbitrary knots must reproduce it exactly.
static glm::dvec3 cubic_q(double u) { return {u * u * u - 2 * u, 0.5 * u * u + 1, 3 - u * u * u}; }
static glm::dvec3 cubic_dq(double u) { return {3 * u * u - 2, u, -3 * u * u}; }
static glm::dvec3 cubic_ddq(double u) { return {6 * u, 1, -6 * u}; }

TEST_CASE("Hermite spline with non-uniform knots reproduces a cubic") {
    const std::vector<double> knots{-1.0, -0.7, 0.1, 0.15, 1.3, 2.0};
    std::vector<glm::dvec3> pts, tans;
    for (double u : knots) {
        pts.push_back(cubic_q(u));
        tans.push_back(cubic_dq(u));
    }
    const auto s = HermiteSpline<glm::dvec3>::from_tangents(pts, tans, knots).value();
    CHECK(s.segment_count() == 5);
    CHECK(s.domain_start() == -1.0);
    CHECK(s.domain_end() == 2.0);
    for (int k = 0; k <= 300; ++k) {
        const double u = -1.0 + 3.0 * k / 300.0;
        CHECK(distance(s.evaluate(u), cubic_q(u)) < 1e-12);
        CHECK(distance(s.derivative(u), cubic_dq(u)) < 1e-11);
        CHECK(distance(s.second_derivative(u), cubic_ddq(u)) < 1e-9);
    }
}

TEST_CASE_TEMPLATE("Hermite spline interpolates and is C1 at the knots", P, glm::dvec2, glm::dvec3) {
    const auto pts = random_points<P>(6, 3);
    const auto tans = random_points<P>(6, 4);
    const std::vector<double> knots{0.0, 0.5, 2.0, 2.2, 3.0, 4.5};
    const auto s = HermiteSpline<P>::from_tangents(pts, tans, knots).value();
    const double h = 1e-5;
    for (std::size_t i = 0; i < pts.size(); ++i) {
        CHECK(distance(s.evaluate(knots[i]), pts[i]) < 1e-14);
        CHECK(distance(s.derivative(knots[i]), tans[i]) < 1e-12);
        // Second-order one-sided differences from both sides of an interior
        // knot agree with the tangent: each sees only its own segment.
        if (i == 0 || i + 1 == pts.size()) continue;
        const double u = knots[i];
        const P left = (3.0 * s.evaluate(u) - 4.0 * s.evaluate(u - h) + s.evaluate(u - 2 * h)) / (2 * h);
        const P right = (-3.0 * s.evaluate(u) + 4.0 * s.evaluate(u + h) - s.evaluate(u + 2 * h)) / (2 * h);
        CHECK(distance(left, tans[i]) < 1e-7);
        CHECK(distance(right, tans[i]) < 1e-7);
    }
}

TEST_CASE("Hermite spline: Bezier segments trace the same curve") {
    const auto pts = random_points<glm::dvec2>(5, 8);
    const auto tans = random_points<glm::dvec2>(5, 9);
    const std::vector<double> knots{0.0, 0.3, 1.0, 2.5, 2.6};
    const auto s = HermiteSpline<glm::dvec2>::from_tangents(pts, tans, knots).value();
    const auto segs = s.to_bezier_segments();
    REQUIRE(segs.size() == 4);
    for (std::size_t i = 0; i < segs.size(); ++i) {
        const auto bez = BezierCurve<glm::dvec2>::from_points({segs[i].begin(), segs[i].end()}).value();
        for (double t : parameters(11)) {
            const double u = knots[i] + t * (knots[i + 1] - knots[i]);
            CHECK(distance(bez.evaluate(t), s.evaluate(u)) < 1e-13);
        }
    }
}

TEST_CASE("Hermite spline: uniform knots, location, clamping, NaN") {
    const auto pts = random_points<glm::dvec2>(4, 1);
    const auto s = HermiteSpline<glm::dvec2>::from_tangents(pts, random_points<glm::dvec2>(4, 2)).value();
    CHECK(s.params() == std::vector<double>{0, 1, 2, 3});
    CHECK(s.locate(1.0).index == 1);
    CHECK(s.locate(1.0).t == 0.0);
    CHECK(s.locate(1.25).index == 1);
    CHECK(s.locate(1.25).t == doctest::Approx(0.25));
    CHECK(s.locate(3.0).index == 2);
    CHECK(s.locate(3.0).t == 1.0);
    CHECK(distance(s.evaluate(-1.0), pts.front()) == 0.0);
    CHECK(distance(s.evaluate(9.0), pts.back()) < 1e-15);
    CHECK(distance(s.evaluate(std::nan("")), pts.front()) == 0.0);
    CHECK(s.locate(-HUGE_VAL).index == 0);
    CHECK(s.locate(HUGE_VAL).index == 2);
}

TEST_CASE("invalid Hermite splines are rejected with a message") {
    using S = HermiteSpline<glm::dvec2>;
    const std::vector<glm::dvec2> two{{0, 0}, {1, 1}};
    CHECK(S::from_tangents({{0, 0}}, {{1, 0}}).error() ==
          "need at least 2 points, got 1 (a segment joins two points)");
    CHECK(S::from_tangents(two, {{1, 0}}).error() == "need one tangent per point: 2 points, 1 tangents");
    CHECK(S::from_tangents(two, two, {0.0}).error() == "need one parameter per point: 2 points, 1 parameters");
    CHECK(S::from_tangents({{0, 0}, {1, HUGE_VAL}}, two).error() == "point[1] is not a finite number");
    CHECK(S::from_tangents(two, {{std::nan(""), 0}, {1, 1}}).error() == "tangent[0] is not a finite number");
    CHECK(S::from_tangents(two, two, {0.0, std::nan("")}).error() == "parameter[1] is not a finite number");
    CHECK(S::from_tangents(two, two, {1.0, 1.0}).error() ==
          "parameters must be strictly increasing: parameter[1] is not greater than parameter[0]");
    CHECK(S::from_tangents(two, two, {1.0, 0.0}).error() ==
          "parameters must be strictly increasing: parameter[1] is not greater than parameter[0]");
    CHECK(S::from_tangents(two, two, {0.0, 1.0}).ok());
}

TEST_CASE("a segment's self-crossing: the loop of a Bezier polygon whose inner points swap sides") {
    // b0 (0,0), b1 (2,1), b2 (-1,1), b3 (1,0): the curve runs right, back left and right again,
    // crossing itself on the axis of symmetry x = 1/2 (the polygon is symmetric about it).
    const auto looped = CubicHermite<glm::dvec2>::from_bezier({{{0, 0}, {2, 1}, {-1, 1}, {1, 0}}});
    const auto at = segment_self_crossing(looped);
    REQUIRE(at.has_value());
    CHECK(at->x == doctest::Approx(0.5).epsilon(0.02));
    // A convex arc and a straight segment do not cross themselves.
    CHECK_FALSE(segment_self_crossing(CubicHermite<glm::dvec2>::from_bezier({{{0, 0}, {0, 1}, {1, 1}, {1, 0}}})));
    CHECK_FALSE(segment_self_crossing(CubicHermite<glm::dvec2>{{0, 0}, {3, 0}, {1, 0}, {1, 0}}));
}
