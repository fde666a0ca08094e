// Forward differencing against direct Horner evaluation: exact where all the
// arithmetic is exact (dyadic steps and coefficients), bounded drift otherwise,
// and the stepping object's differences are the differences of p.
#include <doctest/doctest.h>

#include <cmath>
#include <limits>

#include "math/bezier.hpp"
#include "math/forward_difference.hpp"
#include "test_helpers.hpp"

using namespace splinelab;
using splinelab::test::distance;

TEST_CASE_TEMPLATE("Bezier input: the power basis agrees with de Casteljau", P, glm::dvec2, glm::dvec3) {
    const auto pts = splinelab::test::random_points<P>(4, 21);
    const auto cubic = CubicPowerBasis<P>::from_bezier({pts[0], pts[1], pts[2], pts[3]});
    const auto bez = BezierCurve<P>::from_points(pts).value();
    for (double t : splinelab::test::parameters(17)) CHECK(distance(cubic.evaluate(t), bez.evaluate(t)) < 1e-14);
}

TEST_CASE("exact arithmetic: dyadic steps and small integer coefficients give the exact points") {
    // h = 1/16: every product and sum below is a short binary fraction, so no rounding happens
    // and forward differencing must equal Horner bit for bit (a wrong start difference cannot).
    const CubicPowerBasis<glm::dvec2> linear{{0, 0}, {0, 0}, {3, -5}, {1, 2}};
    const CubicPowerBasis<glm::dvec2> quadratic{{0, 0}, {7, -2}, {3, 1}, {-1, 4}};
    const CubicPowerBasis<glm::dvec2> cubic{{5, -3}, {7, -2}, {3, 1}, {-1, 4}};
    for (const auto& c : {linear, quadratic, cubic}) {
        const auto pts = forward_difference_points(c, 16).value();
        REQUIRE(pts.size() == 17);
        for (std::size_t k = 0; k <= 16; ++k) CHECK(pts[k] == c.evaluate(double(k) / 16.0));
        CHECK(forward_difference_drift(c, 16).value().max_error == 0.0);
    }
}

TEST_CASE_TEMPLATE("drift from direct evaluation stays within a bound that grows with the steps", P, glm::dvec2,
                   glm::dvec3) {
    const auto pts = splinelab::test::random_points<P>(4, 5);
    const auto cubic = CubicPowerBasis<P>::from_bezier({pts[0], pts[1], pts[2], pts[3]});
    const double scale = glm::length(cubic.a) + glm::length(cubic.b) + glm::length(cubic.c) + glm::length(cubic.d);
    const double eps = std::numeric_limits<double>::epsilon();
    for (std::size_t n : {3u, 10u, 100u, 1000u, 100000u}) {
        const auto drift = forward_difference_drift(cubic, n).value();
        // Rounding errors of p, D1, D2 each feed p about n times.
        CHECK(drift.max_error <= 10.0 * double(n) * eps * scale);
        CHECK(drift.final_error <= drift.max_error);
        CHECK(drift.worst_step <= n);
        // And the last point still lands on p(1) = the last control point.
        CHECK(distance(forward_difference_points(cubic, n).value().back(), pts[3]) <= 10.0 * double(n) * eps * scale);
    }
}

TEST_CASE("the stepping object reports differences that are the differences of p") {
    const CubicPowerBasis<glm::dvec3> c{{0.3, -1, 2}, {1, 0.5, -0.2}, {-2, 1, 1}, {0.1, 0.2, 0.3}};
    auto w = ForwardDifferencer<glm::dvec3>::create(c, 10).value();
    const double h = 0.1;
    const glm::dvec3 d3 = w.third_difference();
    CHECK(distance(d3, 6.0 * h * h * h * c.a) < 1e-15);
    while (!w.done()) {
        const double t = w.t();
        CHECK(t == doctest::Approx(double(w.step_index()) * h));
        // D1 = p(t+h) - p(t), D2 = p(t+2h) - 2 p(t+h) + p(t), D3 constant.
        CHECK(distance(w.first_difference(), c.evaluate(t + h) - c.evaluate(t)) < 1e-13);
        const glm::dvec3 second = c.evaluate(t + 2 * h) - 2.0 * c.evaluate(t + h) + c.evaluate(t);
        CHECK(distance(w.second_difference(), second) < 1e-13);
        CHECK(w.third_difference() == d3);
        CHECK(distance(w.point(), c.evaluate(t)) < 1e-13);
        w.step();
    }
    CHECK(w.step_index() == 10);
    CHECK(w.t() == doctest::Approx(1.0));
    const glm::dvec3 last = w.point();
    w.step();  // no-op once done
    CHECK(w.step_index() == 10);
    CHECK(w.point() == last);
}

TEST_CASE("invalid walks are rejected with a message") {
    const CubicPowerBasis<glm::dvec2> c{{1, 0}, {0, 1}, {1, 1}, {0, 0}};
    CHECK(ForwardDifferencer<glm::dvec2>::create(c, 0).error() == "need at least 1 forward-difference step, got 0");
    CHECK(forward_difference_points(c, 0).error() == "need at least 1 forward-difference step, got 0");
    CHECK(forward_difference_drift(c, 0).error() == "need at least 1 forward-difference step, got 0");
    const CubicPowerBasis<glm::dvec2> bad{{1, 0}, {0, std::nan("")}, {1, 1}, {0, 0}};
    CHECK(ForwardDifferencer<glm::dvec2>::create(bad, 4).error() == "cubic coefficient[1] is not a finite number");
    CHECK(ForwardDifferencer<glm::dvec2>::create(c, 1).ok());
}

TEST_CASE("the precision walk: double mode is the plain walk, float mode is float arithmetic") {
    const auto cubic = CubicPowerBasis<glm::dvec2>::from_bezier({{{-3, -1.5}, {-2, 1.5}, {1, 2}, {3, -1}}});
    auto plain = ForwardDifferencer<glm::dvec2>::create(cubic, 300).value();
    auto twin = PrecisionForwardDifferencer::create(cubic, 300, Precision::Double).value();
    auto single = PrecisionForwardDifferencer::create(cubic, 300, Precision::Float).value();
    // An independent float walk written out here: start values rounded once, then float additions.
    glm::vec2 p(plain.point()), d1(plain.first_difference()), d2(plain.second_difference());
    const glm::vec2 d3(plain.third_difference());
    while (!plain.done()) {
        plain.step();
        twin.step();
        single.step();
        p += d1;
        d1 += d2;
        d2 += d3;
        CHECK(twin.point() == plain.point());
        CHECK(single.point() == glm::dvec2(p));
        CHECK(single.first_difference() == glm::dvec2(d1));
    }
    CHECK(single.done());
    CHECK(single.t() == doctest::Approx(1.0));
}

TEST_CASE("single precision drifts far more than double, and more than float Horner") {
    const auto cubic = CubicPowerBasis<glm::dvec2>::from_bezier({{{-3, -1.5}, {-2, 1.5}, {1, 2}, {3, -1}}});
    const auto max_error = [&](Precision precision, std::size_t steps, bool horner) {
        auto w = PrecisionForwardDifferencer::create(cubic, steps, precision).value();
        double worst = 0;
        for (;;) {
            const glm::dvec2 exact = cubic.evaluate(w.t());
            const glm::dvec2 got = horner ? evaluate_horner(cubic, w.t(), precision) : w.point();
            worst = std::max(worst, glm::length(got - exact));
            if (w.done()) break;
            w.step();
        }
        return worst;
    };
    const double fd_float = max_error(Precision::Float, 2000, false);
    const double fd_double = max_error(Precision::Double, 2000, false);
    const double horner_float = max_error(Precision::Float, 2000, true);
    CHECK(fd_double < 1e-11);
    CHECK(horner_float < 1e-5);        // a few float roundings of values of size ~3
    CHECK(fd_float > 1e-5);            // thousands of accumulated roundings
    CHECK(fd_float > 10.0 * horner_float);
    CHECK(evaluate_horner(cubic, 0.25, Precision::Double) == cubic.evaluate(0.25));
    CHECK(PrecisionForwardDifferencer::create(cubic, 0, Precision::Float).error() ==
          "need at least 1 forward-difference step, got 0");
    const CubicPowerBasis<glm::dvec2> huge{{1e300, 0}, {0, 0}, {0, 0}, {0, 0}};
    CHECK(!PrecisionForwardDifferencer::create(huge, 4, Precision::Float));
    CHECK(PrecisionForwardDifferencer::create(huge, 4, Precision::Double));
}

TEST_CASE("a recorded walk: one sample per step, exact on dyadic steps, drifting more in float") {
    // Third differences of p(t) = a t^3 + ... are 6 a h^3: constant, as the walk adds them.
    const CubicPowerBasis<glm::dvec2> cubic{{5, -3}, {7, -2}, {3, 1}, {-1, 4}};
    const auto exact = record_forward_difference_walk(cubic, 16, Precision::Double).value();
    REQUIRE(exact.samples.size() == 17);
    for (std::size_t k = 0; k <= 16; ++k) {
        CHECK(exact.samples[k].direct == cubic.evaluate(double(k) / 16.0));
        CHECK(exact.samples[k].error == 0.0);
    }
    CHECK(exact.samples[3].d3 == 6.0 * cubic.a / (16.0 * 16.0 * 16.0));
    CHECK(exact.max_error == 0.0);
    // With 1000 steps of h = 1/1000 float additions round; double ones (almost) do not.
    const auto in_double = record_forward_difference_walk(cubic, 1000, Precision::Double).value();
    const auto in_float = record_forward_difference_walk(cubic, 1000, Precision::Float).value();
    CHECK(in_float.max_error > 1000.0 * in_double.max_error);
    CHECK(in_float.max_horner_error > 0.0);
    CHECK_FALSE(record_forward_difference_walk(cubic, 0, Precision::Double).ok());
}
