// Fast sampling: the piecewise power-basis form of a B-spline against de Boor,
// at uniform and random parameters, on uniform, clamped, non-uniform and
// clustered knots; plus piecewise polynomials given directly.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "math/bspline.hpp"
#include "math/bspline_sampling.hpp"
#include "test_helpers.hpp"

using namespace splinelab;
using splinelab::test::distance;
using splinelab::test::random_points;

namespace {

// Clamped knots with random interior steps and some repeated knots.
std::vector<double> nonuniform_knots(int p, std::size_t total, unsigned seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> step(0.05, 3.0);
    const auto pu = static_cast<std::size_t>(p);
    std::vector<double> t(pu + 1, 0.0);
    double v = 0.0;
    while (t.size() + pu + 1 < total) {
        v += step(rng);
        const std::size_t copies = std::min<std::size_t>(total - pu - 1 - t.size(), 1 + rng() % pu);
        t.insert(t.end(), copies, v);
    }
    t.insert(t.end(), pu + 1, v + step(rng));
    return t;
}

// Most pieces crammed into a tiny interval, the rest long: one bucket then
// holds many pieces, which exercises the binary-search fallback.
std::vector<double> clustered_knots(int p, std::size_t n) {
    const auto pu = static_cast<std::size_t>(p);
    std::vector<double> t(pu + 1, 0.0);
    const std::size_t interior = n - pu - 1;
    for (std::size_t i = 1; i <= interior; ++i) t.push_back(i + 3 < interior ? 1e-3 * double(i) : double(i));
    t.insert(t.end(), pu + 1, double(interior) + 1.0);
    return t;
}

template <class P>
std::vector<BSpline<P>> test_curves(int p) {
    const std::size_t n = std::size_t(p) + 40;
    std::vector<BSpline<P>> curves{
        BSpline<P>::uniform(random_points<P>(n, unsigned(p)), p).value(),
        BSpline<P>::open_uniform(random_points<P>(n, unsigned(p) + 1), p).value(),
        BSpline<P>::from_knots(random_points<P>(n, unsigned(p) + 2), p, nonuniform_knots(p, n + std::size_t(p) + 1, 9))
            .value(),
        BSpline<P>::from_knots(random_points<P>(n, unsigned(p) + 3), p, clustered_knots(p, n)).value(),
    };
    return curves;
}

}  // namespace

TEST_CASE_TEMPLATE("uniform sampling agrees with de Boor, end points included", P, glm::dvec2, glm::dvec3) {
    for (int p = 1; p <= kMaxDegree; ++p) {
        for (const auto& curve : test_curves<P>(p)) {
            const auto poly = PiecewisePolynomial<P>::from_bspline(curve);
            CHECK(poly.degree() == p);
            CHECK(poly.piece_count() == curve.knots().interior_breakpoints().size() + 1);
            const double a = curve.domain_begin(), b = curve.domain_end();
            for (std::size_t count : {std::size_t(2), std::size_t(3), std::size_t(97), std::size_t(1001)}) {
                std::vector<P> out(count, P(1e300));
                poly.sample_uniform(count, out.data());
                for (std::size_t i = 0; i < count; ++i) {
                    const double u = a + (b - a) * double(i) / double(count - 1);
                    const P expected = curve.evaluate(u);
                    CHECK(distance(out[i], expected) < 1e-11 * (1 + glm::length(expected)));
                }
                CHECK(distance(out.front(), curve.evaluate(a)) < 1e-12);
                CHECK(distance(out.back(), curve.evaluate(b)) < 1e-12);
            }
        }
    }
}

TEST_CASE_TEMPLATE("evaluation at random parameters agrees with de Boor", P, glm::dvec2, glm::dvec3) {
    std::mt19937 rng(17);
    for (int p = 1; p <= kMaxDegree; ++p) {
        for (const auto& curve : test_curves<P>(p)) {
            const auto poly = PiecewisePolynomial<P>::from_bspline(curve);
            std::uniform_real_distribution<double> uni(curve.domain_begin(), curve.domain_end());
            std::vector<double> us;
            for (int i = 0; i < 500; ++i) us.push_back(uni(rng));
            // Breakpoints themselves, where an off-by-one piece would show first.
            for (double k : poly.breaks()) us.push_back(k);
            std::vector<P> many(us.size());
            poly.evaluate_many(us.data(), us.size(), many.data());
            for (std::size_t i = 0; i < us.size(); ++i) {
                const P expected = curve.evaluate(us[i]);
                CHECK(distance(poly.evaluate(us[i]), expected) < 1e-11 * (1 + glm::length(expected)));
                CHECK(many[i] == poly.evaluate(us[i]));
            }
        }
    }
}

TEST_CASE("sampling clamps out-of-domain and NaN parameters; small counts") {
    const auto curve = BSpline<glm::dvec2>::open_uniform(random_points<glm::dvec2>(9, 4), 3).value();
    const auto poly = PiecewisePolynomial<glm::dvec2>::from_bspline(curve);
    CHECK(distance(poly.evaluate(-3.0), curve.evaluate(0.0)) < 1e-15);
    CHECK(distance(poly.evaluate(7.0), curve.evaluate(1.0)) < 1e-14);
    CHECK(distance(poly.evaluate(std::nan("")), curve.evaluate(0.0)) < 1e-15);
    glm::dvec2 one(99.0);
    poly.sample_uniform(1, &one);
    CHECK(distance(one, curve.evaluate(0.0)) < 1e-15);
    poly.sample_uniform(0, nullptr);  // writes nothing
}

TEST_CASE("a large uniform cubic: a million samples agree with de Boor") {
    // The benchmark's configuration, checked for correctness at a stride.
    const auto curve = BSpline<glm::dvec2>::uniform(random_points<glm::dvec2>(1000, 5), 3).value();
    const auto poly = PiecewisePolynomial<glm::dvec2>::from_bspline(curve);
    CHECK(poly.piece_count() == 997);
    const std::size_t count = 1000000;
    std::vector<glm::dvec2> out(count);
    poly.sample_uniform(count, out.data());
    const double b = curve.domain_end();
    for (std::size_t i = 0; i < count; i += 997) {
        CHECK(distance(out[i], curve.evaluate(b * double(i) / double(count - 1))) < 1e-12);
    }
    CHECK(distance(out.back(), curve.evaluate(b)) < 1e-13);
}

TEST_CASE("piecewise polynomials from power coefficients: any piecewise cubic") {
    // Two cubics given as polynomials of u, rewritten here in the local
    // parameter s by expanding u = b_k + s L_k by hand.
    //   piece 0 on [0, 2]: f(u) = (u^3, 1 - u)        -> f(2s) = (8 s^3, 1 - 2s)
    //   piece 1 on [2, 3]: g(u) = (8 + 12(u-2), -1 + (u-2)^2) -> (8 + 12 s, -1 + s^2)
    const std::vector<double> breaks{0, 2, 3};
    const std::vector<glm::dvec2> coefficients{{0, 1}, {0, -2}, {0, 0}, {8, 0},
                                               {8, -1}, {12, 0}, {0, 1}, {0, 0}};
    const auto poly = PiecewisePolynomial<glm::dvec2>::from_power_coefficients(breaks, 3, coefficients);
    REQUIRE(poly.ok());
    for (double u : {0.0, 0.5, 1.0, 1.999, 2.0, 2.5, 3.0}) {
        const glm::dvec2 expected = u < 2 ? glm::dvec2(u * u * u, 1 - u)
                                          : glm::dvec2(8 + 12 * (u - 2), -1 + (u - 2) * (u - 2));
        CHECK(distance(poly->evaluate(u), expected) < 1e-13);
    }
    std::vector<glm::dvec2> out(7);
    poly->sample_uniform(out.size(), out.data());
    for (std::size_t i = 0; i < out.size(); ++i) CHECK(distance(out[i], poly->evaluate(0.5 * double(i))) < 1e-13);
}

TEST_CASE("invalid piecewise polynomials are rejected with a message") {
    using PP = PiecewisePolynomial<glm::dvec3>;
    const std::vector<glm::dvec3> four(4, glm::dvec3(0.0));
    CHECK(PP::from_power_coefficients({0, 1}, 8, four).error() == "degree must be between 0 and 7, got 8");
    CHECK(PP::from_power_coefficients({0}, 3, four).error() == "need at least 2 breakpoints, got 1");
    CHECK(PP::from_power_coefficients({0, std::nan("")}, 3, four).error() == "breakpoint[1] is not a finite number");
    CHECK(PP::from_power_coefficients({0, 1, 1}, 1, four).error() ==
          "breakpoints must be strictly increasing, but breakpoint[2] <= breakpoint[1]");
    CHECK(PP::from_power_coefficients({0, 1, 2}, 3, four).error() ==
          "expected 8 coefficients (pieces * (degree + 1)), got 4");
    std::vector<glm::dvec3> bad = four;
    bad[3].z = HUGE_VAL;
    CHECK(PP::from_power_coefficients({0, 1}, 3, bad).error() == "coefficient[3] is not a finite number");
}
