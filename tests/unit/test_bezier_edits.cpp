// The Bezier spline scene's edits as values (core/state/scenes/bezier_edits):
// the point layout a0, out0, in1, a1, ...; a split keeps the path's shape
// (de Casteljau: both halves trace the old segment); the edits that cannot
// apply leave the scene unchanged.
#include <doctest/doctest.h>

#include <cmath>

#include "state/scenes/bezier_edits.hpp"

using namespace splinelab;
using namespace splinelab::state::bezier_edit;

namespace {
BezierSpline<glm::dvec2> spline(const Scene& s) { return state::make_bezier_spline(s).value(); }
}  // namespace

TEST_CASE("bezier edits: the layout names every point's anchor and role") {
    const Scene s = sample_path();  // 5 anchors, open: 13 points
    CHECK(anchor_count(s) == 5);
    CHECK(segment_count(s) == 4);
    CHECK(role_of(s, 3).anchor == 1);
    CHECK(role_of(s, 3).role == Role::Anchor);
    CHECK(role_of(s, 4).role == Role::HandleOut);
    CHECK(role_of(s, 5).anchor == 2);
    CHECK(role_of(s, 5).role == Role::HandleIn);
    CHECK(is_open_end(s, 0));
    CHECK(is_open_end(s, 4));
    CHECK_FALSE(is_open_end(s, 2));
    CHECK(selected_anchor(s, 4) == 1);
    CHECK(selected_anchor(s, -1) == -1);
}

TEST_CASE("bezier edits: splitting a segment adds an anchor and keeps the shape") {
    Scene s = sample_path();
    const BezierSpline<glm::dvec2> before = spline(s);
    REQUIRE(split_segment(s, 1, 0.5));
    CHECK(anchor_count(s) == 6);
    const BezierSpline<glm::dvec2> after = spline(s);
    // Old segment 1 at local t is new segment 1 at 2t (t < 1/2), new segment 2 at 2t - 1 after.
    for (double t : {0.1, 0.3, 0.7, 0.9}) {
        const glm::dvec2 old_point = before.evaluate(1.0 + t);
        const glm::dvec2 new_point = after.evaluate(t < 0.5 ? 1.0 + 2.0 * t : 2.0 + (2.0 * t - 1.0));
        CHECK(glm::length(old_point - new_point) < 1e-12);
    }
    CHECK(s.joints[2] == JointType::Smooth);  // split at t = 1/2
    CHECK_FALSE(split_segment(s, 99, 0.5));
    CHECK_FALSE(split_segment(s, 0, 1.0));
}

TEST_CASE("bezier edits: two anchors stay, closing adds the closing segment") {
    Scene s = sample_path();
    while (anchor_count(s) > 2) REQUIRE(delete_anchor(s, 1));
    const Scene two = s;
    CHECK_FALSE(delete_anchor(s, 0));
    CHECK(s.points == two.points);
    REQUIRE(set_closed(s, true));
    CHECK(s.closed);
    CHECK(segment_count(s) == 2);
    CHECK(locate(s, 1.25).first == 1);
    CHECK(locate(s, 1.25).second == doctest::Approx(0.25));
}

TEST_CASE("bezier edits: one curve elevated keeps its points, a part keeps its end") {
    Scene c;
    c.points = {{0, 0}, {1, 2}, {3, 0}};
    elevate_degree(c);
    REQUIRE(c.points.size() == 4);
    // Degree elevation of a quadratic: b1 = (1/3) p0 + (2/3) p1.
    CHECK(glm::length(c.points[1] - glm::dvec2(2.0 / 3.0, 4.0 / 3.0)) < 1e-12);
    keep_part(c, 0.5, true);
    CHECK(c.points.front() == glm::dvec2(0, 0));
    CHECK(append_control_point(c) == 4);
    delete_control_point(c, -1);
    CHECK(c.points.size() == 4);
}
