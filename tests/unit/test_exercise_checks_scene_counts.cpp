// Degree, point counts, knot properties, the points that act at u, and a
// number of the document: each against the lecture's rule for the scene.
#include <doctest/doctest.h>

#include "exercise_check_helpers.hpp"

using namespace splinelab;
using namespace splinelab::test;

namespace {

std::string bspline(const std::string& knots, int degree = 3) {
    return R"({"version": 1, "demo": "bspline", "degree": )" + std::to_string(degree) + R"(, "knots": )" + knots +
           R"(, "points": [[0, 0], [1, 2], [2, -1], [3, 2], [4, 0], [5, 2], [6, -1]]})";
}

}  // namespace

TEST_CASE("degree: n - 1 for one Bezier curve and Lagrange, the scene's for a B-spline") {
    CHECK(check_on(scene_of(R"({"version": 1, "demo": "bezier", "points": [[0, 0], [1, 1], [2, 0], [3, 1], [4, 0]]})"),
                   R"({"check": "degree", "equals": 4})").pass);
    CHECK(check_on(scene_of(R"({"version": 1, "demo": "lagrange", "points": [[0, 0], [1, 1], [2, 0]]})"),
                   R"({"check": "degree", "equals": 2})").pass);
    const auto low = check_on(scene_of(bspline("\"open-uniform\"", 2)), R"({"check": "degree", "at_least": 3})");
    CHECK_FALSE(low.pass);
    CHECK(low.feedback == "The degree is 2. The goal needs at least 3.");
    CHECK(check_on(scene_of(R"({"version": 1, "demo": "subdivision", "scheme": "chaikin", "points": [[0, 0], [1, 1], [2, 0]]})"),
                   R"({"check": "degree", "equals": 2})").pass);
    const auto compare = scene_of(R"({"version": 1, "demo": "compare", "points": [[0, 0], [1, 1], [2, 0], [3, 1], [4, 0]]})");
    CHECK(check_on(compare, R"({"check": "degree", "family": "lagrange", "equals": 4})").pass);
    CHECK(check_on(compare, R"({"check": "degree", "family": "bspline", "equals": 3})").pass);
    const auto four_point = scene_of(R"({"version": 1, "demo": "subdivision", "scheme": "four-point", "points": [[0, 0], [1, 1], [2, 0], [1, -1]]})");
    CHECK(check_error(four_point, R"({"check": "degree", "equals": 3})").field == "check");
}

TEST_CASE("point_count counts points, keys or links") {
    CHECK(check_on(scene_of(bspline("\"open-uniform\"")), R"({"check": "point_count", "equals": 7})").pass);
    CHECK_FALSE(check_on(scene_of(bspline("\"open-uniform\"")), R"({"check": "point_count", "at_most": 6})").pass);
    CHECK(check_on(scene_of(R"({"version": 1, "demo": "animation", "points": [[0, 0], [1, 0], [3, 0]]})"),
                   R"({"check": "point_count", "equals": 3})").pass);
    CHECK(measure_on(scene_of(R"({"version": 1, "demo": "forward-differencing", "points": [[0, 0], [1, 1], [2, 1], [3, 0]]})"),
                     R"({"measure": "point_count"})") == 4.0);
}

TEST_CASE("knots: clamped, uniform and a knot's multiplicity") {
    const auto open = scene_of(bspline("\"open-uniform\""));
    CHECK(check_on(open, R"({"check": "knots", "property": "clamped"})").pass);
    CHECK(check_on(open, R"({"check": "knots", "property": "uniform"})").pass);
    const auto uniform = scene_of(bspline("\"uniform\""));
    const auto unclamped = check_on(uniform, R"({"check": "knots", "property": "clamped"})");
    CHECK_FALSE(unclamped.pass);
    CHECK(unclamped.measured == 0.0);
    CHECK(contains(unclamped.feedback, "needs its first 4 and its last 4 knots equal"));
    CHECK(check_on(uniform, R"({"check": "knots", "property": "uniform"})").pass);

    const auto triple = scene_of(bspline("[0, 0, 0, 0, 1, 1, 1, 2, 2, 2, 2]"));
    CHECK(check_on(triple, R"({"check": "knots", "property": "multiplicity", "knot": 1, "equals": 3})").pass);
    const auto not_double = check_on(triple, R"({"check": "knots", "property": "multiplicity", "knot": 1, "at_most": 2})");
    CHECK_FALSE(not_double.pass);
    CHECK(not_double.measured == 3.0);
    CHECK(contains(not_double.feedback, "makes a curve of degree 3 C0 there"));
    // Spans 1, 0, 0, 1 over the domain [0, 2]: not uniform.
    const auto uneven = check_on(triple, R"({"check": "knots", "property": "uniform"})");
    CHECK_FALSE(uneven.pass);
    CHECK(measure_on(triple, R"({"measure": "knot_multiplicity", "knot": 2})") == 4.0);
    CHECK(measure_on(triple, R"({"measure": "knot_multiplicity", "knot": 0.5})") == 0.0);
}

TEST_CASE("active_points: the p + 1 points of the span, fewer at a knot") {
    // Open-uniform cubic on 7 points: knots 0 0 0 0 .25 .5 .75 1 1 1 1.
    const auto open = scene_of(bspline("\"open-uniform\""));
    CHECK(measure_on(open, R"({"measure": "active_points", "u": 0.4})") == json("[1, 2, 3, 4]"));
    // At the simple knot 0.5, N_5 (support [0.5, 1)) starts from zero.
    CHECK(measure_on(open, R"({"measure": "active_points", "u": 0.5})") == json("[2, 3, 4]"));
    CHECK(measure_on(open, R"({"measure": "active_points", "u": 0})") == json("[0]"));
    const auto bezier = scene_of(R"({"version": 1, "demo": "bezier", "points": [[0, 0], [1, 2], [4, 1], [6, 0]]})");
    CHECK(measure_on(bezier, R"({"measure": "active_points", "u": 0.3})") == json("[0, 1, 2, 3]"));
    CHECK(measure_on(bezier, R"({"measure": "active_points", "u": 1})") == json("[3]"));
    // A path: the four points of u's segment; at a joint only the anchor acts.
    const auto path = scene_of(R"({"version": 1, "demo": "bezier", "spline": true,
        "points": [[0, 0], [1, 1], [2, 1], [3, 0], [4, 1], [5, 1], [6, 0]]})");
    CHECK(measure_on(path, R"({"measure": "active_points", "u": 1.5})") == json("[3, 4, 5, 6]"));
    CHECK(measure_on(path, R"({"measure": "active_points", "u": 1})") == json("[3]"));
}

TEST_CASE("value reads a number of the normalized document") {
    const auto cr = scene_of(R"({"version": 1, "demo": "catmull-rom", "points": [[0, 0], [1, 1], [2, 0]], "tension": 0.25})");
    CHECK(check_on(cr, R"({"check": "value", "field": "tension", "equals": 0.25})").pass);
    CHECK(check_on(cr, R"({"check": "value", "field": "points[1][1]", "at_least": 1})").pass);
    const auto far = check_on(cr, R"({"check": "value", "field": "points[2][0]", "equals": 3, "tolerance": 0.5})");
    CHECK_FALSE(far.pass);
    CHECK(far.feedback == "The scene's points[2][0] is 2. The goal needs 3 (tolerance 0.5).");
    CHECK(check_error(cr, R"({"check": "value", "field": "points[5]", "equals": 1})").field == "field");
    CHECK(check_error(cr, R"({"check": "value", "field": "tensoin", "equals": 1})").field == "field");
}
