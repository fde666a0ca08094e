// The piecewise view of every family: exact continuity at joints on
// constructions whose continuity is known from the theory (natural cubic C2,
// Catmull-Rom C1 only, a double knot in a cubic B-spline drops to C1, the
// 9-point NURBS circle G2 but not C2), clamping and NaN in evaluate, and the
// polyline adapter.
#include <doctest/doctest.h>

#include <cmath>
#include <limits>

#include "math/cardinal.hpp"
#include "math/natural_cubic.hpp"
#include "math/piecewise_curve.hpp"
#include "test_helpers.hpp"

using namespace splinelab;
using splinelab::test::distance;
using splinelab::test::random_points;

namespace {

struct Expected {
    bool c0, c1, c2, g1, g2;
};

template <class P>
void check_all_joints(const PiecewiseCurve<P>& curve, std::size_t count, Expected e) {
    const auto joints = curve.joints();
    REQUIRE(joints.size() == count);
    for (const auto& j : joints) {
        CAPTURE(j.u);
        CHECK(j.continuity.c0 == e.c0);
        CHECK(j.continuity.c1 == e.c1);
        CHECK(j.continuity.c2 == e.c2);
        CHECK(j.continuity.g1 == e.g1);
        CHECK(j.continuity.g2 == e.g2);
    }
}

}  // namespace

// [SECTION] continuity of known constructions

TEST_CASE_TEMPLATE("natural cubic spline: every joint is C2", P, glm::dvec2, glm::dvec3) {
    const auto pts = random_points<P>(8, 1);
    for (auto kind : {Parameterization::Uniform, Parameterization::ChordLength}) {
        const auto spline = natural_cubic_spline(pts, kind).value();
        const auto curve = piecewise_from(spline);
        CHECK_FALSE(curve.closed());
        CHECK(curve.piece_count() == 7);
        check_all_joints(curve, 6, {true, true, true, true, true});
        // The joints sit at the spline's knots.
        const auto joints = curve.joints();
        for (std::size_t i = 0; i < joints.size(); ++i) CHECK(joints[i].u == spline.params()[i + 1]);
    }
}

TEST_CASE("closed natural cubic spline: the seam is a C2 joint too") {
    const auto pts = random_points<glm::dvec2>(6, 2);
    const auto spline = natural_cubic_spline(pts, Parameterization::Uniform, {EndCondition::Closed}).value();
    const auto curve = piecewise_from(spline, true);
    CHECK(curve.closed());
    check_all_joints(curve, 6, {true, true, true, true, true});
    CHECK(curve.joints().back().u == curve.end());
}

TEST_CASE_TEMPLATE("Catmull-Rom: C1 at every joint, but not C2", P, glm::dvec2, glm::dvec3) {
    const auto pts = random_points<P>(7, 3);
    const auto curve = piecewise_from(catmull_rom_spline(pts).value());
    check_all_joints(curve, 5, {true, true, false, true, false});
    // Closed: the seam is C1 as well.
    const auto closed = piecewise_from(catmull_rom_spline(pts, alpha_uniform, EndMode::Reflect, true).value(), true);
    check_all_joints(closed, 7, {true, true, false, true, false});
}

TEST_CASE_TEMPLATE("cubic B-spline: a double knot drops the joint to C1, a single knot is C2", P, glm::dvec2,
                   glm::dvec3) {
    // Multiplicity m at a knot leaves C^(p-m): p = 3, m = 2 -> C1 at u = 1; m = 1 -> C2 at u = 2.
    const auto b = BSpline<P>::from_knots(random_points<P>(7, 4), 3, {0, 0, 0, 0, 1, 1, 2, 3, 3, 3, 3}).value();
    const auto curve = piecewise_from(b);
    CHECK(curve.piece_count() == 3);
    const auto joints = curve.joints();
    REQUIRE(joints.size() == 2);
    CHECK(joints[0].u == 1.0);
    CHECK(joints[0].continuity.c1);
    CHECK_FALSE(joints[0].continuity.c2);
    CHECK(joints[1].u == 2.0);
    CHECK(joints[1].continuity.c2);
    // A triple knot: C0 only (a corner, generically).
    const auto c = BSpline<P>::from_knots(random_points<P>(7, 5), 3, {0, 0, 0, 0, 1, 1, 1, 2, 2, 2, 2}).value();
    check_all_joints(piecewise_from(c), 1, {true, false, false, false, false});
}

TEST_CASE("closed cubic B-spline: C2 everywhere, seam included") {
    const auto b = BSpline<glm::dvec2>::closed(random_points<glm::dvec2>(5, 6), 3).value();
    const auto curve = piecewise_from(b, true);
    check_all_joints(curve, 5, {true, true, true, true, true});
    CHECK(distance(curve.position(curve.begin()), curve.position(curve.end())) < 1e-14);
}

TEST_CASE("the 9-point NURBS circle: C1 and G2 at the quarter joints, not C2") {
    const glm::dvec2 center{1.5, -2.0};
    const double radius = 3.0;
    const auto circle = nurbs_circle_9_point(center, radius).value();
    const auto curve = piecewise_from(circle);
    CHECK(curve.piece_count() == 4);
    // Each quarter is the same rational quadratic turned by 90 degrees, so the
    // speeds agree at a joint (C1) and the curvature is 1/r on both sides (G2),
    // but the speed changes along each quarter, so the tangential part of p''
    // flips sign at the joint: not C2.
    const auto joints = curve.joints();
    REQUIRE(joints.size() == 3);
    for (std::size_t i = 0; i < 3; ++i) {
        const auto& c = joints[i].continuity;
        CHECK(joints[i].u == doctest::Approx(0.25 * double(i + 1)));
        CHECK(c.c0);
        CHECK(c.g1);
        CHECK(c.c1);
        CHECK(c.g2);
        CHECK_FALSE(c.c2);
        CHECK(c.position_gap < 1e-12);
        CHECK(c.tangent_angle < 1e-9);
        CHECK(std::abs(c.curvature_left) == doctest::Approx(1.0 / radius));
        CHECK(std::abs(c.curvature_right) == doctest::Approx(1.0 / radius));
    }
    for (int k = 0; k <= 200; ++k) CHECK(distance(curve.position(k / 200.0), center) == doctest::Approx(radius));
}

TEST_CASE("Bezier spline: corner joints are C0 only, smooth joints are C1") {
    using P = glm::dvec2;
    const std::vector<Anchor<P>> anchors{{{0, 0}, {0, 0}, {1, 1}, JointType::Corner},
                                         {{3, 0}, {2, 1}, {4, 2}, JointType::Corner},
                                         {{6, 0}, {5, 1}, {7, -1}, JointType::Smooth},
                                         {{9, 0}, {8, 1}, {9, 0}, JointType::Corner}};
    const auto curve = piecewise_from(BezierSpline<P>::from_anchors(anchors).value());
    const auto joints = curve.joints();
    REQUIRE(joints.size() == 2);
    CHECK(joints[0].continuity.c0);
    CHECK_FALSE(joints[0].continuity.g1);
    // Tangents at anchor 1: 3 (a1 - h_in) = (3, -3) and 3 (h_out - a1) = (3, 6).
    CHECK(joints[0].continuity.tangent_angle ==
          doctest::Approx(std::acos((9.0 - 18.0) / (std::sqrt(18.0) * std::sqrt(45.0)))));
    CHECK(joints[1].continuity.c1);
}

TEST_CASE("piece derivatives are the family's derivatives w.r.t. the global parameter") {
    using P = glm::dvec2;
    const auto pts = random_points<P>(5, 7);
    const auto h = HermiteSpline<P>::from_tangents(pts, random_points<P>(5, 8), {0, 0.5, 2, 2.25, 4}).value();
    const auto curve = piecewise_from(h);
    for (int k = 0; k <= 400; ++k) {
        const double u = 4.0 * k / 400.0;
        const auto side = curve.evaluate(u);
        CHECK(distance(side.position, h.evaluate(u)) < 1e-12);
        CHECK(distance(side.first, h.derivative(u)) < 1e-10);
        CHECK(distance(side.second, h.second_derivative(u)) < 1e-8);
    }
}

// [SECTION] evaluate: clamping, NaN, joints

TEST_CASE_TEMPLATE("evaluate clamps to the domain and maps NaN to the start", P, glm::dvec2, glm::dvec3) {
    const auto b = BSpline<P>::from_knots(random_points<P>(6, 9), 2, {1, 1, 1, 2, 3, 4, 5, 5, 5}).value();
    const auto curve = piecewise_from(b);
    CHECK(curve.begin() == 1.0);
    CHECK(curve.end() == 5.0);
    CHECK(curve.position(-10.0) == curve.position(1.0));
    CHECK(curve.position(1e300) == curve.position(5.0));
    CHECK(curve.position(std::numeric_limits<double>::quiet_NaN()) == curve.position(1.0));
    CHECK(curve.position(std::numeric_limits<double>::infinity()) == curve.position(5.0));
    CHECK(curve.position(-std::numeric_limits<double>::infinity()) == curve.position(1.0));
    // Clamped knots: the curve starts and ends at the end control points.
    CHECK(distance(curve.position(1.0), b.control().front()) < 1e-14);
    CHECK(distance(curve.position(5.0), b.control().back()) < 1e-14);
    // A joint belongs to the piece that starts there.
    const auto right = curve.piece(2).evaluate(3.0);
    const auto at = curve.evaluate(3.0);
    CHECK(at.position == right.position);
    CHECK(at.first == right.first);
    CHECK(at.second == right.second);
}

TEST_CASE("from_pieces refuses empty, reversed and non-contiguous pieces") {
    using P = glm::dvec2;
    auto constant = [](double) { return JointSide<P>{P(0.0), P(0.0), P(0.0)}; };
    CHECK_FALSE(PiecewiseCurve<P>::from_pieces({}, false).ok());
    const auto reversed = PiecewiseCurve<P>::from_pieces({{1.0, 0.0, constant}}, false);
    CHECK(reversed.error().find("empty parameter interval") != std::string::npos);
    const auto gap = PiecewiseCurve<P>::from_pieces({{0.0, 1.0, constant}, {1.5, 2.0, constant}}, false);
    CHECK(gap.error().find("piece 1 does not start") != std::string::npos);
    CHECK_FALSE(PiecewiseCurve<P>::from_pieces({{0.0, 1.0, nullptr}}, false).ok());
}

// [SECTION] polylines

TEST_CASE_TEMPLATE("piecewise_polyline: one linear piece per edge", P, glm::dvec2, glm::dvec3) {
    CHECK(piecewise_polyline(std::vector<P>{P(1.0)}, false).error().find("at least 2 points") != std::string::npos);
    const auto pts = random_points<P>(5, 10);
    const auto open = piecewise_polyline(pts, false).value();
    CHECK(open.piece_count() == 4);
    CHECK(open.begin() == 0.0);
    CHECK(open.end() == 4.0);
    for (std::size_t i = 0; i < pts.size(); ++i) CHECK(open.position(double(i)) == pts[i]);
    CHECK(distance(open.position(2.25), pts[2] + 0.25 * (pts[3] - pts[2])) < 1e-15);
    CHECK(open.evaluate(2.25).first == pts[3] - pts[2]);
    CHECK(open.evaluate(2.25).second == P(0.0));
    // Random corners: C0, not G1.
    check_all_joints(open, 3, {true, false, false, false, false});

    const auto closed = piecewise_polyline(pts, true).value();
    CHECK(closed.piece_count() == 5);
    CHECK(closed.position(5.0) == pts[0]);
    CHECK(closed.joints().size() == 5);
}

TEST_CASE("piecewise_polyline: equal collinear edges join C1, different lengths only G1") {
    using P = glm::dvec2;
    const auto even = piecewise_polyline(std::vector<P>{{0, 0}, {1, 1}, {2, 2}}, false).value();
    check_all_joints(even, 1, {true, true, true, true, true});
    const auto uneven = piecewise_polyline(std::vector<P>{{0, 0}, {1, 1}, {3, 3}}, false).value();
    check_all_joints(uneven, 1, {true, false, false, true, true});
}
