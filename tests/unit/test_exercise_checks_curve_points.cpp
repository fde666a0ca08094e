// The exercise checks of where a curve is: a point at u, the closest
// approach, the tangent, the box, the circle, the length, loops; each on a
// curve whose answer is worked out by hand or by a second computation.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <vector>

#include <glm/gtc/constants.hpp>

#include "exercise_check_helpers.hpp"

using namespace splinelab;
using namespace splinelab::test;

namespace {

// P0 = (0, 0), P1 - P0 = (1, 2): p'(0) = 3(P1 - P0) = (3, 6), p'(1) = 3(P3 - P2) = (6, -3),
// C(0.5) = (P0 + 3 P1 + 3 P2 + P3) / 8 = (2.625, 1.125).
const char* kCubic = R"({"version": 1, "demo": "bezier", "points": [[0, 0], [1, 2], [4, 1], [6, 0]]})";

glm::dvec2 bernstein_cubic(const glm::dvec2 (&p)[4], double t) {
    const double s = 1.0 - t;
    return s * s * s * p[0] + 3.0 * s * s * t * p[1] + 3.0 * s * t * t * p[2] + t * t * t * p[3];
}

}  // namespace

TEST_CASE("point_at measures the distance from C(u) to the target") {
    const auto scene = scene_of(kCubic);
    const auto on = check_on(scene, R"({"check": "point_at", "u": 0.5, "target": [2.625, 1.125], "tolerance": 1e-9})");
    CHECK(on.pass);
    CHECK(on.measured == doctest::Approx(0.0).epsilon(1e-12));
    const auto off = check_on(scene, R"({"check": "point_at", "u": 0.5, "target": [2.625, 1.435], "tolerance": 0.05})");
    CHECK_FALSE(off.pass);
    CHECK(off.measured == doctest::Approx(0.31));
    CHECK(off.measured_text == "0.31");
    CHECK(contains(off.feedback, "C(0.5) is (2.625, 1.125), 0.31 from the target (2.625, 1.435) (tolerance 0.05)."));
}

TEST_CASE("passes_through finds the closest point of the curve") {
    // Equally spaced control points on a line: C(u) = (3u, 0), so (1.5, 0.4) is 0.4 away.
    const auto line = scene_of(R"({"version": 1, "demo": "bezier", "points": [[0, 0], [1, 0], [2, 0], [3, 0]]})");
    const auto near = check_on(line, R"({"check": "passes_through", "target": [1.5, 0.4], "tolerance": 0.5})");
    CHECK(near.pass);
    CHECK(near.measured == doctest::Approx(0.4).epsilon(1e-12));
    CHECK_FALSE(check_on(line, R"({"check": "passes_through", "target": [1.5, -0.4], "tolerance": 0.3})").pass);

    // A second computation: the nearest of 10^5 samples of the Bernstein form.
    const glm::dvec2 p[4] = {{0, 0}, {1, 2}, {4, 1}, {6, 0}};
    const glm::dvec2 target{3.0, 2.0};
    double nearest = 1e300;
    for (int k = 0; k <= 100000; ++k) nearest = std::min(nearest, glm::length(bernstein_cubic(p, k / 1e5) - target));
    const auto curved = check_on(scene_of(kCubic), R"({"check": "passes_through", "target": [3, 2], "tolerance": 1})");
    CHECK(curved.measured == doctest::Approx(nearest).epsilon(1e-6));
    CHECK(curved.measured <= nearest + 1e-12);
}

TEST_CASE("tangent compares the vector, the direction or the length") {
    const auto scene = scene_of(kCubic);
    CHECK(check_on(scene, R"({"check": "tangent", "u": 0, "equals": [3, 6], "tolerance": 1e-9})").pass);
    const auto off = check_on(scene, R"({"check": "tangent", "u": 0, "equals": [3, 5], "tolerance": 0.15})");
    CHECK_FALSE(off.pass);
    CHECK(off.measured == doctest::Approx(1.0));
    CHECK(contains(off.feedback, "The tangent at u = 0 is (3, 6)"));
    CHECK(check_on(scene, R"({"check": "tangent", "u": 1, "equals": [6, -3], "tolerance": 1e-9})").pass);

    CHECK(check_on(scene, R"({"check": "tangent", "u": 0, "direction": [1, 2]})").pass);
    const auto turned = check_on(scene, R"({"check": "tangent", "u": 0, "direction": [1, 0], "angle_tolerance": 5})");
    CHECK_FALSE(turned.pass);
    CHECK(turned.measured == doctest::Approx(std::atan2(2.0, 1.0) * 180.0 / glm::pi<double>()));
    CHECK(turned.measured_text == "63.4\u00b0");

    const double length = std::sqrt(45.0);
    CHECK(check_on(scene, R"({"check": "tangent", "u": 0, "length": true, "at_least": 6.7})").pass);
    const auto short_one = check_on(scene, R"({"check": "tangent", "u": 0, "length": true, "at_least": 7})");
    CHECK_FALSE(short_one.pass);
    CHECK(short_one.measured == doctest::Approx(length));
    CHECK(contains(short_one.feedback, "The goal needs at least 7."));
}

TEST_CASE("tangent at a joint takes the side asked for") {
    // Two cubic segments meeting at (1, 0): left tangent 3((1, 0) - (2/3, 0)) = (1, 0),
    // right tangent 3((5/3, 0) - (1, 0)) = (2, 0).
    const auto path = scene_of(R"({"version": 1, "demo": "bezier", "spline": true,
        "points": [[0, 0], [0.5, 1], [0.6666666666666666, 0], [1, 0], [1.6666666666666667, 0], [2.5, 1], [3, 0]]})");
    const auto left = check_on(path, R"({"check": "tangent", "joint": 1, "side": "left", "equals": [1, 0], "tolerance": 1e-9})");
    CHECK(left.pass);
    CHECK(check_on(path, R"({"check": "tangent", "joint": 1, "equals": [2, 0], "tolerance": 1e-9})").pass);
    CHECK(check_on(path, R"({"check": "tangent", "u": 1, "side": "left", "length": true, "equals": 1, "tolerance": 1e-9})").pass);
    CHECK(measure_on(path, R"({"measure": "tangent", "joint": 1, "component": "x"})").get<double>() == doctest::Approx(2.0));
}

TEST_CASE("inside measures how far the curve leaves the box") {
    // The quadratic through (0, 0), (1, 2), (2, 0) peaks at y = 1 at u = 0.5.
    const auto arch = scene_of(R"({"version": 1, "demo": "bezier", "points": [[0, 0], [1, 2], [2, 0]]})");
    const auto out = check_on(arch, R"({"check": "inside", "min": [-1, -1], "max": [3, 0.5]})");
    CHECK_FALSE(out.pass);
    CHECK(out.measured == doctest::Approx(0.5).epsilon(1e-9));
    CHECK(contains(out.feedback, "leaves the box from (\u22121, \u22121) to (3, 0.5) by 0.5 near u = 0.5"));
    const auto in = check_on(arch, R"({"check": "inside", "min": [-1, -1], "max": [3, 1]})");
    CHECK(in.pass);
    CHECK(in.measured == 0.0);
}

TEST_CASE("on_circle passes the exact arc of a NURBS with w = cos 45 degrees") {
    const auto arc = scene_of(R"({"version": 1, "demo": "nurbs", "degree": 2, "points": [[1, 0], [1, 1], [0, 1]],
        "weights": [1, 0.7071067811865476, 1]})");
    const auto exact = check_on(arc, R"({"check": "on_circle", "center": [0, 0], "radius": 1, "tolerance": 1e-9})");
    CHECK(exact.pass);
    CHECK(exact.measured < 1e-12);
    // With w = 1 it is the parabola's arc: its midpoint (0.75, 0.75) is 1.5/sqrt(2) - 1 from the centre's circle.
    const auto parabola = scene_of(R"({"version": 1, "demo": "nurbs", "degree": 2, "points": [[1, 0], [1, 1], [0, 1]],
        "weights": [1, 1, 1]})");
    const auto off = check_on(parabola, R"({"check": "on_circle", "center": [0, 0], "radius": 1, "tolerance": 0.01})");
    CHECK_FALSE(off.pass);
    CHECK(off.measured >= 1.5 / std::sqrt(2.0) - 1.0 - 1e-12);
}

TEST_CASE("arc_length agrees with a polyline of 10^5 samples") {
    const glm::dvec2 p[4] = {{0, 0}, {1, 2}, {4, 1}, {6, 0}};
    double polyline = 0.0;
    for (int k = 0; k < 100000; ++k) polyline += glm::length(bernstein_cubic(p, (k + 1) / 1e5) - bernstein_cubic(p, k / 1e5));
    const auto scene = scene_of(kCubic);
    const double measured = measure_on(scene, R"({"measure": "arc_length"})").get<double>();
    // The inscribed polyline is shorter by O(h^2): well below 1e-8 here.
    CHECK(measured == doctest::Approx(polyline).epsilon(1e-8));
    CHECK(measured >= polyline);
    CHECK(check_on(scene, R"({"check": "arc_length", "at_least": 6})").pass);
    const auto line = scene_of(R"({"version": 1, "demo": "bezier", "points": [[0, 0], [1, 0], [2, 0], [3, 0]]})");
    CHECK(check_on(line, R"({"check": "arc_length", "equals": 3, "tolerance": 1e-9})").pass);
    CHECK_FALSE(check_on(line, R"({"check": "arc_length", "equals": 3.5, "tolerance": 0.1})").pass);
}

TEST_CASE("no_self_loop finds the loop of a cubic whose polygon folds back") {
    const auto loop = scene_of(R"({"version": 1, "demo": "bezier", "points": [[0, 0], [3, 2], [-1, 2], [2, 0]]})");
    const auto looped = check_on(loop, R"({"check": "no_self_loop"})");
    CHECK_FALSE(looped.pass);
    CHECK(looped.measured == 1.0);
    CHECK(contains(looped.feedback, "Segment 1 crosses itself"));
    CHECK(check_on(scene_of(kCubic), R"({"check": "no_self_loop"})").pass);
    // The same loop as the second segment of a path, the first one plain.
    const auto path = scene_of(R"({"version": 1, "demo": "bezier", "spline": true,
        "points": [[-3, 0], [-2, 0], [-1, 0], [0, 0], [3, 2], [-1, 2], [2, 0]]})");
    CHECK(check_on(path, R"({"check": "no_self_loop", "segment": 1})").pass);
    CHECK_FALSE(check_on(path, R"({"check": "no_self_loop", "segment": 2})").pass);
}

TEST_CASE("segment_count skips a segment collapsed to a point") {
    const auto path = scene_of(R"({"version": 1, "demo": "bezier", "spline": true,
        "points": [[0, 0], [1, 1], [2, 1], [3, 0], [3, 0], [3, 0], [3, 0]]})");
    CHECK(check_on(path, R"({"check": "segment_count", "equals": 1})").pass);
    CHECK_FALSE(check_on(path, R"({"check": "segment_count", "at_least": 2})").pass);
    CHECK(measure_on(path, R"({"measure": "segment_count"})").get<double>() == 1.0);
}

TEST_CASE("inside agrees with the farthest of 10^5 samples of a wiggly B-spline") {
    const auto scene = scene_of(R"({"version": 1, "demo": "bspline", "degree": 3,
        "points": [[0, 0], [1, 3], [2, -2], [3, 3], [4, -1], [5, 2]]})");
    const auto r = check_on(scene, R"({"check": "inside", "min": [-1, -0.5], "max": [6, 1]})");
    // The same curve by the Cox-de Boor recursion written out here: open-uniform knots of 6 points.
    const std::vector<double> t = {0, 0, 0, 0, 1.0 / 3, 2.0 / 3, 1, 1, 1, 1};
    const double y[] = {0, 3, -2, 3, -1, 2};
    std::function<double(int, int, double)> basis = [&](int i, int p, double u) -> double {
        const auto at = [&](int k) { return t[std::size_t(k)]; };
        if (p == 0) return (at(i) <= u && u < at(i + 1)) || (u == 1.0 && at(i) < 1.0 && at(i + 1) == 1.0) ? 1.0 : 0.0;
        double sum = 0.0;
        if (at(i + p) > at(i)) sum += (u - at(i)) / (at(i + p) - at(i)) * basis(i, p - 1, u);
        if (at(i + p + 1) > at(i + 1)) sum += (at(i + p + 1) - u) / (at(i + p + 1) - at(i + 1)) * basis(i + 1, p - 1, u);
        return sum;
    };
    double farthest = 0.0;
    for (int k = 0; k <= 100000; ++k) {
        double value = 0.0;
        for (int i = 0; i < 6; ++i) value += y[i] * basis(i, 3, k / 1e5);
        farthest = std::max({farthest, value - 1.0, -0.5 - value});
    }
    CHECK_FALSE(r.pass);
    CHECK(r.measured >= farthest - 1e-12);
    CHECK(r.measured == doctest::Approx(farthest).epsilon(1e-8));
}

TEST_CASE("the full NURBS circle of the state format lies on the unit circle") {
    const auto circle = scene_of(R"({"version": 1, "demo": "nurbs",
        "points": [[1, 0], [1, 1], [0, 1], [-1, 1], [-1, 0], [-1, -1], [0, -1], [1, -1], [1, 0]], "degree": 2,
        "knots": [0, 0, 0, 0.25, 0.25, 0.5, 0.5, 0.75, 0.75, 1, 1, 1],
        "weights": [1, 0.7071067811865476, 1, 0.7071067811865476, 1, 0.7071067811865476, 1, 0.7071067811865476, 1]})");
    const auto on = check_on(circle, R"({"check": "on_circle", "center": [0, 0], "radius": 1, "tolerance": 1e-12})");
    CHECK(on.pass);
    CHECK_FALSE(check_on(circle, R"({"check": "on_circle", "center": [0.1, 0], "radius": 1, "tolerance": 0.05})").pass);
    // Its length is 2 pi.
    CHECK(check_on(circle, R"({"check": "arc_length", "equals": 6.283185307179586, "tolerance": 1e-8})").pass);
}

TEST_CASE("a Lagrange scene with the runge switch is measured on Runge's samples") {
    // Three equispaced samples of 1 / (1 + 25 x^2) at x = -1, 0, 1: the middle one is (0, 1).
    const auto runge = scene_of(R"({"version": 1, "demo": "lagrange", "runge": true, "points": [[5, 5], [6, 6], [7, 5]]})");
    CHECK(check_on(runge, R"({"check": "passes_through", "target": [0, 1], "tolerance": 1e-12})").pass);
    CHECK(check_on(runge, R"({"check": "value", "field": "points[1][0]", "equals": 0})").pass);
}

TEST_CASE("a zero tangent has no direction") {
    // P1 on P0: p'(0) = 3 (P1 - P0) = 0.
    const auto stop = scene_of(R"({"version": 1, "demo": "bezier", "points": [[0, 0], [0, 0], [4, 1], [6, 0]]})");
    const auto r = check_on(stop, R"({"check": "tangent", "u": 0, "direction": [1, 0], "angle_tolerance": 90})");
    CHECK_FALSE(r.pass);
    CHECK(contains(r.feedback, "The tangent at u = 0 is zero, so it has no direction"));
    CHECK(check_on(stop, R"({"check": "tangent", "u": 0, "length": true, "at_most": 0})").feedback ==
          "The tangent's length at u = 0 is 0, as the goal needs (at most 0).");
    CHECK(check_on(stop, R"({"check": "point_count", "equals": 4})").feedback == "The number of points is 4, as the goal needs.");
}
