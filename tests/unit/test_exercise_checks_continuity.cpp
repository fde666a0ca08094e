// The continuity check and the joint_class measure on joints built to be
// G1 but not C1, corners, and B-spline joints whose knot multiplicity
// lowers the continuity (C^(p-k) at a knot of multiplicity k).
#include <doctest/doctest.h>

#include <cmath>

#include <glm/gtc/constants.hpp>

#include "exercise_check_helpers.hpp"

using namespace splinelab;
using namespace splinelab::test;

namespace {

// Left tangent at joint 1: (1, 0); right: (2, 0). Parallel, not equal.
const char* kG1Path = R"({"version": 1, "demo": "bezier", "spline": true,
    "points": [[0, 0], [0.5, 1], [0.6666666666666666, 0], [1, 0], [1.6666666666666667, 0], [2.5, 1], [3, 0]]})";

std::string bspline(const std::string& knots) {
    return R"({"version": 1, "demo": "bspline", "degree": 3, "knots": )" + knots +
           R"(, "points": [[0, 0], [1, 2], [2, -1], [3, 2], [4, 0], [5, 2], [6, -1]]})";
}

}  // namespace

TEST_CASE("a joint with parallel tangents of different lengths is G1 and not C1") {
    const auto path = scene_of(kG1Path);
    CHECK(check_on(path, R"({"check": "continuity", "joint": 1, "at_least": "G1"})").pass);
    CHECK(check_on(path, R"({"check": "continuity", "joint": 1, "exactly": "G1"})").pass);
    CHECK(check_on(path, R"({"check": "continuity", "joint": 1, "not": "C1"})").pass);
    const auto c1 = check_on(path, R"({"check": "continuity", "joint": 1, "at_least": "C1"})");
    CHECK_FALSE(c1.pass);
    CHECK(c1.measured_text == "G1");
    CHECK(contains(c1.feedback, "point the same way but differ in length (the right one is 2 times the left)"));
    CHECK(measure_on(path, R"({"measure": "joint_class", "joint": 1})") == "G1");
}

TEST_CASE("a corner fails G1 by its angle") {
    // The right tangent turned by 12 degrees: 3 (h - a) = 2 (cos 12°, sin 12°).
    const double a = 12.0 * glm::pi<double>() / 180.0;
    const std::string h = "[" + std::to_string(1.0 + 2.0 / 3.0 * std::cos(a)) + ", " + std::to_string(2.0 / 3.0 * std::sin(a)) + "]";
    const auto corner = scene_of(R"({"version": 1, "demo": "bezier", "spline": true,
        "points": [[0, 0], [0.5, 1], [0.6666666666666666, 0], [1, 0], )" + h + R"(, [2.5, 1], [3, 0]]})");
    const auto g1 = check_on(corner, R"({"check": "continuity", "joint": 1, "at_least": "G1"})");
    CHECK_FALSE(g1.pass);
    CHECK(g1.measured == doctest::Approx(12.0).epsilon(1e-5));
    CHECK(g1.feedback == "The tangents at joint 1 differ in direction by 12.0\u00b0. G1 needs them parallel.");
    CHECK(g1.measured_text == "C0");
    CHECK(check_on(corner, R"({"check": "continuity", "joint": 1, "exactly": "C0"})").pass);
    CHECK(check_on(corner, R"({"check": "continuity", "joint": 1, "at_least": "G1", "angle_tolerance": 12.5})").pass);
    CHECK(measure_on(corner, R"({"measure": "joint_class", "joint": 1})") == "C0");
}

TEST_CASE("a knot of multiplicity k makes a cubic B-spline C^(3-k)") {
    const auto simple = scene_of(bspline("[0, 0, 0, 0, 1, 2, 3, 4, 4, 4, 4]"));
    CHECK(check_on(simple, R"({"check": "continuity", "joint": "all", "at_least": "C2"})").pass);
    CHECK(measure_on(simple, R"({"measure": "joint_class", "joint": 2})") == "C2");
    const auto double_knot = scene_of(bspline("[0, 0, 0, 0, 1, 1, 2, 3, 3, 3, 3]"));
    CHECK(measure_on(double_knot, R"({"measure": "joint_class", "joint": 1})") == "C1");
    const auto c2 = check_on(double_knot, R"({"check": "continuity", "joint": 1, "at_least": "C2"})");
    CHECK_FALSE(c2.pass);
    CHECK(contains(c2.feedback, "The second derivatives at joint 1 differ by"));
    CHECK(check_on(double_knot, R"({"check": "continuity", "joint": 1, "exactly": "C1"})").pass);
    const auto triple = scene_of(bspline("[0, 0, 0, 0, 1, 1, 1, 2, 2, 2, 2]"));
    CHECK(measure_on(triple, R"({"measure": "joint_class", "joint": 1})") == "C0");
    CHECK(check_on(triple, R"({"check": "continuity", "joint": 1, "exactly": "C0"})").pass);
    const auto all = check_on(triple, R"({"check": "continuity", "joint": "all", "at_least": "C1"})");
    CHECK_FALSE(all.pass);
    CHECK(contains(all.feedback, "joint 1"));
}

TEST_CASE("exactly and not fail on a joint stronger than asked") {
    const auto natural = scene_of(R"({"version": 1, "demo": "natural-cubic", "points": [[0, 0], [1, 1], [2, 0], [3, 1]]})");
    CHECK(check_on(natural, R"({"check": "continuity", "joint": "all", "at_least": "C2"})").pass);
    const auto exactly = check_on(natural, R"({"check": "continuity", "joint": 2, "exactly": "C1"})");
    CHECK_FALSE(exactly.pass);
    CHECK(exactly.feedback == "Joint 2 is C2, more than C1. Exactly C1 needs it not to be C2.");
    const auto not_c2 = check_on(natural, R"({"check": "continuity", "joint": 1, "not": "C2"})");
    CHECK_FALSE(not_c2.pass);
    CHECK(contains(not_c2.feedback, "The goal needs it not to be C2."));
}

TEST_CASE("a refined polygon's corners are only C0, and one piece is C-infinity") {
    const auto gap = scene_of(R"({"version": 1, "demo": "subdivision", "scheme": "chaikin", "levels": 0, "closed": false,
        "points": [[0, 0], [1, 0], [1, 1]]})");
    CHECK(check_on(gap, R"({"check": "continuity", "joint": 1, "exactly": "C0"})").pass);
    const auto one = scene_of(R"({"version": 1, "demo": "bezier", "points": [[0, 0], [1, 2], [4, 1], [6, 0]]})");
    const auto smooth = check_on(one, R"({"check": "continuity", "joint": "all", "at_least": "C2"})");
    CHECK(smooth.pass);
    CHECK(smooth.measured_text == "C\u221e");
    CHECK_FALSE(check_on(one, R"({"check": "continuity", "joint": "all", "not": "C2"})").pass);
}

TEST_CASE("G2: equal curvature, however long the tangents") {
    // On a line both curvatures are 0: G2 holds while the tangents (3, 0) and (6, 0) differ.
    const auto line = scene_of(R"({"version": 1, "demo": "bezier", "spline": true,
        "points": [[0, 0], [1, 0], [2, 0], [3, 0], [5, 0], [7, 0], [9, 0]]})");
    CHECK(measure_on(line, R"({"measure": "joint_class", "joint": 1})") == "G2");
    CHECK(check_on(line, R"({"check": "continuity", "joint": 1, "exactly": "G2"})").pass);
    CHECK_FALSE(check_on(line, R"({"check": "continuity", "joint": 1, "at_least": "C1"})").pass);
    // kG1Path: p'' = 6 (1/6, 1) on both sides, |p'| = 1 and 2, so the
    // curvatures are 6 / 1^2 and 6 / 2^2.
    const auto g2 = check_on(scene_of(kG1Path), R"({"check": "continuity", "joint": 1, "at_least": "G2"})");
    CHECK_FALSE(g2.pass);
    CHECK(g2.feedback == "The curvatures at joint 1 differ: 6 on the left, 1.5 on the right. G2 needs them equal.");
}

TEST_CASE("a closed curve's seam is its last joint") {
    const auto closed = scene_of(R"({"version": 1, "demo": "natural-cubic-closed", "points": [[2, 0], [0, 2], [-2, 0], [0, -2]]})");
    // Four points, four pieces, four joints: the fourth is the seam, C2 like the others.
    CHECK(check_on(closed, R"({"check": "continuity", "joint": 4, "at_least": "C2"})").pass);
    CHECK(check_error(closed, R"({"check": "continuity", "joint": 5, "at_least": "C2"})").field == "joint");
    const auto end = measure_on(closed, R"({"measure": "tangent", "u": 4, "component": "y"})").get<double>();
    const auto start = measure_on(closed, R"({"measure": "tangent", "u": 0, "component": "y"})").get<double>();
    CHECK(end == doctest::Approx(start));
}
