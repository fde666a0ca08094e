// Lagrange interpolation: barycentric evaluation against the product formula,
// interpolation at nodes, partition of unity, node choices, the lecture's
// three-point quadratic, the Runge phenomenon, errors.
#include <doctest/doctest.h>

#include <algorithm>
#include <array>
#include <cmath>

#include "math/lagrange.hpp"
#include "math/lagrange_derivatives.hpp"
#include "test_helpers.hpp"

using namespace splinelab;
using splinelab::test::distance;
using splinelab::test::parameters;
using splinelab::test::random_points;

// L_i(t) straight from the definition prod_{k != i} (t - t_k) / (t_i - t_k).
static double product_cardinal(const std::vector<double>& nodes, std::size_t i, double t) {
    double l = 1.0;
    for (std::size_t k = 0; k < nodes.size(); ++k) {
        if (k != i) l *= (t - nodes[k]) / (nodes[i] - nodes[k]);
    }
    return l;
}

// Unordered, unevenly spaced, distinct parameters.
static std::vector<double> uneven_nodes(std::size_t n) {
    std::vector<double> nodes;
    for (std::size_t i = 0; i < n; ++i) nodes.push_back(std::sin(double(i) * 2.3) + 0.1 * double(i));
    return nodes;
}

TEST_CASE_TEMPLATE("barycentric form agrees with the Lagrange product formula", P, glm::dvec2, glm::dvec3) {
    for (std::size_t n = 2; n <= 9; ++n) {
        const auto pts = random_points<P>(n, unsigned(n));
        const auto nodes = uneven_nodes(n);
        const auto curve = LagrangeCurve<P>::from_points(pts, nodes).value();
        CHECK(curve.degree() == int(n) - 1);
        CHECK(curve.domain_start() == *std::min_element(nodes.begin(), nodes.end()));
        CHECK(curve.domain_end() == *std::max_element(nodes.begin(), nodes.end()));
        for (double s : parameters(29)) {
            const double t = curve.domain_start() + (0.001 + 0.998 * s) * (curve.domain_end() - curve.domain_start());
            P direct(0.0);
            for (std::size_t i = 0; i < n; ++i) direct += product_cardinal(nodes, i, t) * pts[i];
            CHECK(distance(curve.evaluate(t), direct) < 1e-10);
            const auto l = curve.cardinal_functions(t);
            REQUIRE(l.size() == n);
            for (std::size_t i = 0; i < n; ++i) CHECK(std::abs(l[i] - product_cardinal(nodes, i, t)) < 1e-10);
        }
    }
}

TEST_CASE_TEMPLATE("the curve passes through every point at its parameter", P, glm::dvec2, glm::dvec3) {
    for (const auto spacing : {NodeSpacing::Equispaced, NodeSpacing::Chebyshev, NodeSpacing::ChordLength}) {
        const auto pts = random_points<P>(8, 5);
        const auto curve = LagrangeCurve<P>::from_points(pts, spacing).value();
        for (std::size_t i = 0; i < pts.size(); ++i) {
            CHECK(distance(curve.evaluate(curve.params()[i]), pts[i]) == 0.0);
            // Just off the node the value is continuous, not a special case.
            CHECK(distance(curve.evaluate(curve.params()[i] + 1e-9 * (i == 7 ? -1 : 1)), pts[i]) < 1e-6);
        }
    }
}

TEST_CASE("cardinal functions: Kronecker delta at nodes, partition of unity elsewhere") {
    const auto pts = random_points<glm::dvec2>(7, 2);
    const auto curve = LagrangeCurve<glm::dvec2>::from_points(pts, NodeSpacing::Chebyshev).value();
    for (std::size_t i = 0; i < pts.size(); ++i) {
        const auto l = curve.cardinal_functions(curve.params()[i]);
        for (std::size_t k = 0; k < l.size(); ++k) CHECK(l[k] == (k == i ? 1.0 : 0.0));
    }
    std::vector<double> reused;
    for (double t : parameters(41)) {
        curve.cardinal_functions(t * 0.999 + 0.0005, reused);
        double sum = 0;
        for (double l : reused) sum += l;
        CHECK(sum == doctest::Approx(1.0).epsilon(1e-13));
    }
}

TEST_CASE("node choices") {
    CHECK(equispaced_nodes(0).empty());
    CHECK(equispaced_nodes(1) == std::vector<double>{0.0});
    const auto e = equispaced_nodes(5, -1.0, 3.0);
    CHECK(e == std::vector<double>{-1.0, 0.0, 1.0, 2.0, 3.0});

    CHECK(chebyshev_nodes(1, 2.0, 4.0) == std::vector<double>{3.0});
    const auto c = chebyshev_nodes(9, -1.0, 1.0);
    REQUIRE(c.size() == 9);
    CHECK(c.front() == -1.0);
    CHECK(c.back() == 1.0);
    CHECK(std::abs(c[4]) < 1e-15);
    for (std::size_t k = 0; k < c.size(); ++k) {
        CHECK(c[k] == doctest::Approx(-std::cos(double(k) * std::acos(-1.0) / 8.0)));
        if (k > 0) CHECK(c[k] > c[k - 1]);
    }
    // Clustered at the ends: the outer gap is smaller than the middle one.
    CHECK(c[1] - c[0] < c[5] - c[4]);

    // Chord length: a 3-4-5 walk gives cumulative lengths 0, 3, 7 of 7.
    const std::vector<glm::dvec2> walk{{0, 0}, {3, 0}, {3, 4}};
    const auto t = chord_length_nodes(walk).value();
    CHECK(t[0] == 0.0);
    CHECK(t[1] == doctest::Approx(3.0 / 7.0));
    CHECK(t[2] == 1.0);
    const auto curve = LagrangeCurve<glm::dvec2>::from_points(walk, NodeSpacing::ChordLength).value();
    CHECK(curve.params() == t);
}

TEST_CASE_TEMPLATE("the lecture's three-point quadratic is the degree-2 Lagrange curve", P, glm::dvec2,
                   glm::dvec3) {
    const auto pts = random_points<P>(3, 17);
    const auto curve = LagrangeCurve<P>::from_points(pts, {0.0, 0.5, 1.0}).value();
    CHECK(distance(evaluate_three_point_quadratic(pts[0], pts[1], pts[2], 0.0), pts[0]) == 0.0);
    CHECK(distance(evaluate_three_point_quadratic(pts[0], pts[1], pts[2], 0.5), pts[1]) == 0.0);
    CHECK(distance(evaluate_three_point_quadratic(pts[0], pts[1], pts[2], 1.0), pts[2]) == 0.0);
    for (double t : parameters(21)) {
        CHECK(distance(evaluate_three_point_quadratic(pts[0], pts[1], pts[2], t), curve.evaluate(t)) < 1e-14);
        const auto b = three_point_quadratic_basis(t);
        CHECK(b[0] + b[1] + b[2] == doctest::Approx(1.0));
    }
}

TEST_CASE("a polynomial of degree <= n is reproduced exactly") {
    // Points on the parabola y = x^2 - x at any 4 parameters x: degree 3 fits it.
    const std::vector<double> x{-0.5, 0.2, 1.1, 2.0};
    std::vector<glm::dvec2> pts;
    for (double xi : x) pts.push_back({xi, xi * xi - xi});
    const auto curve = LagrangeCurve<glm::dvec2>::from_points(pts, x).value();
    for (double s : parameters(30)) {
        const double u = -0.5 + 2.5 * s;
        CHECK(distance(curve.evaluate(u), glm::dvec2(u, u * u - u)) < 1e-13);
    }
}

// Max |f - p| of the interpolant of Runge's f(x) = 1/(1+25x^2) on [-1,1].
static double runge_error(const std::vector<double>& nodes) {
    auto f = [](double x) { return 1.0 / (1.0 + 25.0 * x * x); };
    std::vector<glm::dvec2> pts;
    for (double x : nodes) pts.push_back({x, f(x)});
    const auto curve = LagrangeCurve<glm::dvec2>::from_points(pts, nodes).value();
    double worst = 0;
    for (int k = 0; k <= 2000; ++k) {
        const double x = -1.0 + 2.0 * k / 2000.0;
        worst = std::max(worst, std::abs(curve.evaluate(x).y - f(x)));
    }
    return worst;
}

TEST_CASE("Runge: equispaced nodes diverge, Chebyshev nodes converge") {
    double prev_equi = 0, prev_cheb = HUGE_VAL;
    for (std::size_t n : {std::size_t{6}, std::size_t{11}, std::size_t{16}, std::size_t{21}}) {
        const double equi = runge_error(equispaced_nodes(n, -1.0, 1.0));
        const double cheb = runge_error(chebyshev_nodes(n, -1.0, 1.0));
        CHECK(equi > prev_equi);
        CHECK(cheb < prev_cheb);
        prev_equi = equi;
        prev_cheb = cheb;
    }
    CHECK(prev_equi > 10.0);   // wild oscillation near the ends
    CHECK(prev_cheb < 0.05);
}

TEST_CASE("many nodes stay representable thanks to weight scaling") {
    const auto nodes = chebyshev_nodes(400, 0.0, 1000.0);
    std::vector<glm::dvec2> pts;
    for (double t : nodes) pts.push_back({t, std::sin(t / 100.0)});
    const auto curve = LagrangeCurve<glm::dvec2>::from_points(pts, nodes);
    REQUIRE(curve.ok());
    CHECK(curve->evaluate(333.3).y == doctest::Approx(std::sin(3.333)).epsilon(1e-9));
}

TEST_CASE("parameters are clamped to the node range; NaN maps to the start") {
    const auto pts = random_points<glm::dvec2>(4, 3);
    const auto curve = LagrangeCurve<glm::dvec2>::from_points(pts, {0.0, 1.0, 2.0, 3.0}).value();
    CHECK(distance(curve.evaluate(-5.0), pts[0]) == 0.0);
    CHECK(distance(curve.evaluate(5.0), pts[3]) == 0.0);
    CHECK(distance(curve.evaluate(std::nan("")), pts[0]) == 0.0);
    CHECK(curve.cardinal_functions(std::nan(""))[0] == 1.0);
}

TEST_CASE("coincident points are fine, duplicate parameters are not") {
    using C = LagrangeCurve<glm::dvec2>;
    const std::vector<glm::dvec2> same{{1, 1}, {1, 1}, {1, 1}};
    const auto flat = C::from_points(same, NodeSpacing::Equispaced);
    REQUIRE(flat.ok());
    CHECK(distance(flat->evaluate(0.3), glm::dvec2(1, 1)) < 1e-15);

    CHECK(C::from_points(same, {0.0, 0.5, 0.0}).error() ==
          "parameter[2] equals parameter[0] (duplicate parameters make the interpolation singular)");
    CHECK(C::from_points(same, NodeSpacing::ChordLength).error() ==
          "chord-length parameters need distinct consecutive points: point[1] equals point[0]");
}

TEST_CASE("invalid Lagrange input is rejected with a message") {
    using C = LagrangeCurve<glm::dvec3>;
    const std::vector<glm::dvec3> two{{0, 0, 0}, {1, 0, 0}};
    for (const auto spacing : {NodeSpacing::Equispaced, NodeSpacing::Chebyshev, NodeSpacing::ChordLength}) {
        CHECK(C::from_points({{0, 0, 0}}, spacing).error() ==
              "need at least 2 points, got 1 (a polynomial curve needs two or more)");
    }
    CHECK(C::from_points(two, {0.0}).error() == "need one parameter per point: 2 points, 1 parameters");
    CHECK(C::from_points({{0, 0, 0}, {0, std::nan(""), 0}}, NodeSpacing::Chebyshev).error() ==
          "point[1] is not a finite number");
    CHECK(C::from_points(two, {0.0, HUGE_VAL}).error() == "parameter[1] is not a finite number");
    CHECK(chord_length_nodes(std::vector<glm::dvec2>{{0, 0}}).error() == "need at least 2 points, got 1");
    // Weights that cannot be represented are reported, not returned as inf.
    const auto crowded = equispaced_nodes(2000);
    std::vector<glm::dvec2> pts(crowded.size(), glm::dvec2(0.0));
    const auto r = LagrangeCurve<glm::dvec2>::from_points(pts, crowded);
    CHECK_FALSE(r.ok());
    CHECK(r.error().find("out of double range") != std::string::npos);
}

// The same polynomial in Newton form, p(t) = c0 + (t - t0)(c1 + (t - t1)(c2 + ...)),
// with its coefficients from the divided-difference table and the value and
// two derivatives carried through Horner's rule: an independent computation.
template <class P>
static std::array<P, 3> newton_jet(const std::vector<double>& nodes, const std::vector<P>& points, double t) {
    std::vector<P> c = points;
    for (std::size_t level = 1; level < c.size(); ++level)
        for (std::size_t i = c.size() - 1; i >= level; --i)
            c[i] = (c[i] - c[i - 1]) / (nodes[i] - nodes[i - level]);
    P v = c.back(), d1(0.0), d2(0.0);
    for (std::size_t k = c.size() - 1; k-- > 0;) {
        d2 = d2 * (t - nodes[k]) + 2.0 * d1;
        d1 = d1 * (t - nodes[k]) + v;
        v = v * (t - nodes[k]) + c[k];
    }
    return {v, d1, d2};
}

TEST_CASE_TEMPLATE("analytic p' and p'' agree with the Newton form, at the ends and the nodes too", P, glm::dvec2,
                   glm::dvec3) {
    const auto points = random_points<P>(7, 11);
    const auto nodes = uneven_nodes(7);
    const auto curve = LagrangeCurve<P>::from_points(points, nodes).value();
    const double a = curve.domain_start(), b = curve.domain_end();
    std::vector<double> ts = {a, b, a + 1e-9 * (b - a), b - 3e-7 * (b - a)};  // both ends and just inside
    for (int k = 1; k < 10; ++k) ts.push_back(a + (b - a) * k / 10.0);       // interior
    for (double node : nodes) {
        ts.push_back(node);  // the node formula
        for (double d : {1e-12, 2e-6}) ts.push_back(std::clamp(node + d * (b - a), a, b));  // just beside it
    }
    for (double t : ts) {
        CAPTURE(t);
        const auto jet = lagrange_derivatives(curve, t);
        const auto ref = newton_jet(nodes, points, t);
        const double scale1 = 1.0 + glm::length(ref[1]), scale2 = 1.0 + glm::length(ref[2]);
        CHECK(distance(jet.point, ref[0]) < 1e-9 * (1.0 + glm::length(ref[0])));
        CHECK(distance(jet.first, ref[1]) < 1e-8 * scale1);
        CHECK(distance(jet.second, ref[2]) < 1e-6 * scale2);
    }
}

TEST_CASE("central differences are wrong at the ends; the analytic derivatives are not") {
    // p(t) = (t, t^3) through 4 nodes on [0,1]: p'(1) = (1, 3), p''(1) = (0, 6).
    std::vector<glm::dvec2> pts;
    const auto nodes = equispaced_nodes(4);
    for (double t : nodes) pts.push_back({t, t * t * t});
    const auto curve = LagrangeCurve<glm::dvec2>::from_points(pts, nodes).value();
    for (double t : {0.0, 1.0}) {
        const auto jet = lagrange_derivatives(curve, t);
        CHECK(distance(jet.first, glm::dvec2(1.0, 3.0 * t * t)) < 1e-12);
        CHECK(distance(jet.second, glm::dvec2(0.0, 6.0 * t)) < 1e-10);
        // The clamped central difference the plots used to take halves p' at an end.
        const double h = 1e-4;
        const glm::dvec2 central = (curve.evaluate(t + h) - curve.evaluate(t - h)) / (2 * h);
        CHECK(distance(central, jet.first) > 0.4);
    }
}
