// Arc length: adaptive Gauss-Legendre against closed forms (circle arcs, a
// line at non-uniform speed) and against a fine polyline; the arc-length
// table's s(u) / u(s) round trip and evenly spaced points.
#include <doctest/doctest.h>

#include <cmath>

#include "math/arc_length.hpp"
#include "math/natural_cubic.hpp"
#include "test_helpers.hpp"

using namespace splinelab;
using splinelab::test::distance;

namespace {

const double kPi = std::acos(-1.0);

// Circle of radius r traversed at angle u^2 (non-uniform speed 2 r u).
auto accelerating_circle(double r, double end) {
    return function_curve([r](double u) { return r * glm::dvec2(std::cos(u * u), std::sin(u * u)); },
                          [r](double u) { return 2.0 * r * u * glm::dvec2(-std::sin(u * u), std::cos(u * u)); },
                          0.0, end);
}

// A + (B - A) w(u) with w(u) = (u + u^3) / 2 on [0, 1]: a straight segment, s(u) = |B - A| w(u).
const glm::dvec3 kA{1, 2, -1}, kB{4, -2, 11};
auto slow_fast_line() {
    return function_curve([](double u) { return kA + (kB - kA) * (0.5 * (u + u * u * u)); },
                          [](double u) { return (kB - kA) * (0.5 * (1.0 + 3.0 * u * u)); }, 0.0, 1.0);
}

HermiteSpline<glm::dvec2> sample_spline() {
    const std::vector<glm::dvec2> pts{{0, 0}, {1, 2}, {3, 2.5}, {4, 0}, {6, -1}, {7, 1}};
    return natural_cubic_spline(pts, Parameterization::ChordLength).value();
}

}  // namespace

TEST_CASE("a circle arc has length r times its angle") {
    for (double r : {0.5, 1.0, 7.0}) {
        for (double angle : {0.3, kPi / 2, 2 * kPi}) {
            const auto uniform = function_curve([r](double u) { return r * glm::dvec2(std::cos(u), std::sin(u)); },
                                                [r](double u) { return r * glm::dvec2(-std::sin(u), std::cos(u)); },
                                                0.0, angle);
            CHECK(arc_length(uniform) == doctest::Approx(r * angle).epsilon(1e-13));
            const auto accelerating = accelerating_circle(r, std::sqrt(angle));
            CHECK(arc_length(accelerating) == doctest::Approx(r * angle).epsilon(1e-12));
        }
    }
}

TEST_CASE("a straight line at non-uniform speed: length and s(u) are the closed form") {
    const auto line = slow_fast_line();
    const double length = glm::length(kB - kA);
    CHECK(arc_length(line) == doctest::Approx(length).epsilon(1e-14));
    for (double u : splinelab::test::parameters(11)) {
        CHECK(arc_length(line, 0.0, u) == doctest::Approx(length * 0.5 * (u + u * u * u)).epsilon(1e-13));
    }
    // Reversed limits give the negative, limits outside the domain are clamped.
    CHECK(arc_length(line, 1.0, 0.0) == doctest::Approx(-length));
    CHECK(arc_length(line, -5.0, 9.0) == doctest::Approx(length));
    CHECK(arc_length(line, std::nan(""), 1.0) == doctest::Approx(length));
    CHECK(arc_length(line, 0.4, 0.4) == 0.0);

    const auto table = ArcLengthTable::build(line, 5).value();
    CHECK(table.total_length() == doctest::Approx(length).epsilon(1e-14));
    for (double s = 0.0; s <= length; s += length / 37) {
        // Invert s = L (u + u^3) / 2 independently by bisection.
        double lo = 0.0, hi = 1.0;
        for (int k = 0; k < 200; ++k) {
            const double mid = 0.5 * (lo + hi);
            (length * 0.5 * (mid + mid * mid * mid) < s ? lo : hi) = mid;
        }
        CHECK(table.parameter_at(line, s) == doctest::Approx(lo).epsilon(1e-11));
        // On a straight line the point at distance s is s along the direction.
        CHECK(distance(point_at_distance(line, table, s), kA + (kB - kA) * (s / length)) < 1e-10);
    }
}

TEST_CASE("spline length agrees with a fine polyline, piecewise table agrees with one integral") {
    const auto spline = sample_spline();
    const auto curve = spline_curve(spline);
    // The polyline converges from below with error O(h^2); 2e5 chords are within 1e-8 here.
    double polyline = 0.0;
    const int chords = 200000;
    const double u0 = spline.domain_start(), u1 = spline.domain_end();
    for (int k = 0; k < chords; ++k) {
        polyline += distance(spline.evaluate(u0 + (u1 - u0) * k / chords),
                             spline.evaluate(std::min(u0 + (u1 - u0) * (k + 1) / chords, u1)));
    }
    const double length = arc_length(curve);
    CHECK(length == doctest::Approx(polyline).epsilon(1e-8));
    CHECK(length >= polyline);
    const auto table = ArcLengthTable::build(curve, spline.params(), 3).value();
    CHECK(table.breakpoints().size() == 3 * spline.segment_count() + 1);
    for (std::size_t i = 1; i < table.cumulative_lengths().size(); ++i) {
        CHECK(table.cumulative_lengths()[i] > table.cumulative_lengths()[i - 1]);
    }
    // Composite Simpson on each knot interval, where |p'| is smooth: error ~ h^4, about 1e-14 here.
    double simpson = 0.0;
    const auto& u = spline.params();
    for (std::size_t i = 0; i + 1 < u.size(); ++i) {
        const int m = 2000;
        const double h = (u[i + 1] - u[i]) / m;
        for (int k = 0; k < m; k += 2) {
            const double x = u[i] + k * h;
            simpson += h / 3 * (glm::length(spline.derivative(x)) + 4 * glm::length(spline.derivative(x + h)) +
                                glm::length(spline.derivative(std::min(x + 2 * h, std::nextafter(u[i + 1], 0.0)))));
        }
    }
    CHECK(table.total_length() == doctest::Approx(simpson).epsilon(1e-13));
    // One integral across the knots is less accurate: |p'| has kinks in its second derivative
    // there, which the halving error estimate can miss, hence the table's breakpoints.
    CHECK(length == doctest::Approx(simpson).epsilon(1e-10));
}

TEST_CASE("u(s(u)) and s(u(s)) round trips") {
    const auto spline = sample_spline();
    const auto curve = spline_curve(spline);
    const auto table = ArcLengthTable::build(curve, spline.params(), 2).value();
    for (double u = spline.domain_start(); u <= spline.domain_end(); u += 0.173) {
        CHECK(table.parameter_at(curve, table.length_at(curve, u)) == doctest::Approx(u).epsilon(1e-10));
    }
    for (double s = 0.0; s <= table.total_length(); s += 0.31) {
        CHECK(table.length_at(curve, table.parameter_at(curve, s)) == doctest::Approx(s).epsilon(1e-11).scale(1));
    }
    // Clamping at both ends, NaN to the start.
    CHECK(table.parameter_at(curve, -3.0) == spline.domain_start());
    CHECK(table.parameter_at(curve, 1e9) == doctest::Approx(spline.domain_end()));
    CHECK(table.parameter_at(curve, std::nan("")) == spline.domain_start());
    CHECK(table.length_at(curve, 1e9) == doctest::Approx(table.total_length()));
    CHECK(table.length_at(curve, std::nan("")) == 0.0);
}

TEST_CASE("evenly spaced points: equal chords on a circle, equal arcs on a spline") {
    // Equal arcs on a circle have equal chords 2 r sin(dtheta / 2), whatever the speed.
    const double r = 2.0;
    const auto circle = accelerating_circle(r, std::sqrt(1.5 * kPi));
    const auto table = ArcLengthTable::build(circle, 16).value();
    const std::size_t count = 25;
    const auto pts = evenly_spaced_points(circle, table, count);
    REQUIRE(pts.size() == count);
    const double chord = 2 * r * std::sin(1.5 * kPi / double(count - 1) / 2);
    for (std::size_t i = 1; i < count; ++i) {
        CHECK(distance(pts[i], pts[i - 1]) == doctest::Approx(chord).epsilon(1e-10));
    }

    const auto spline = sample_spline();
    const auto curve = spline_curve(spline);
    const auto spline_table = ArcLengthTable::build(curve, spline.params()).value();
    const auto us = evenly_spaced_parameters(curve, spline_table, 40);
    CHECK(us.front() == spline.domain_start());
    CHECK(us.back() == doctest::Approx(spline.domain_end()));
    const double step = spline_table.total_length() / 39;
    for (std::size_t i = 1; i < us.size(); ++i) {
        CHECK(arc_length(curve, us[i - 1], us[i]) == doctest::Approx(step).epsilon(1e-9));
        // Chords are a little shorter than the arcs but close for a fine spacing.
        const double c = distance(spline.evaluate(us[i]), spline.evaluate(us[i - 1]));
        CHECK(c <= step * (1 + 1e-12));
        CHECK(c > 0.98 * step);
    }
    CHECK(evenly_spaced_parameters(curve, spline_table, 0).empty());
    CHECK(evenly_spaced_parameters(curve, spline_table, 1) == std::vector<double>{spline.domain_start()});
}

TEST_CASE("a stationary stretch (zero speed) does not break the inverse") {
    // p(u) = (u^3, 0) has p'(0) = 0.
    const auto cusp = function_curve([](double u) { return glm::dvec2(u * u * u, 0); },
                                     [](double u) { return glm::dvec2(3 * u * u, 0); }, -1.0, 1.0);
    const auto table = ArcLengthTable::build(cusp, 4).value();
    CHECK(table.total_length() == doctest::Approx(2.0));
    for (double s : {0.1, 0.9, 1.0, 1.3}) {
        CHECK(cusp.position(table.parameter_at(cusp, s)).x == doctest::Approx(s - 1.0).epsilon(1e-10));
    }
}

TEST_CASE("invalid tables are rejected with a message") {
    const auto line = slow_fast_line();
    CHECK(ArcLengthTable::build(line, 0).error() == "need at least 1 arc-length piece, got 0");
    CHECK(ArcLengthTable::build(line, std::vector<double>{0, 1}, 0).error() ==
          "need at least 1 arc-length subdivision per knot interval, got 0");
    CHECK(ArcLengthTable::build(line, std::vector<double>{0}).error() ==
          "need at least 2 knots, got 1 (an arc-length table spans at least one interval)");
    CHECK(ArcLengthTable::build(line, std::vector<double>{0, 0.5, 0.5, 1}).error() ==
          "knots must be strictly increasing: knot[2] is not greater than knot[1]");
    CHECK(ArcLengthTable::build(line, std::vector<double>{0, std::nan(""), 1}).error() ==
          "knot[1] is not a finite number");
    CHECK(ArcLengthTable::build(line, std::vector<double>{0, 0.5}).error().find("knots must start and end at") == 0);
}
