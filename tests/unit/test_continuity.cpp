// Continuity at joints: pieces constructed to be exactly C2, C1 but not C2,
// G1 but not C1, G2 but not C2, and corners; real joints of splines.
#include <doctest/doctest.h>

#include <cmath>

#include "math/bezier.hpp"
#include "math/continuity.hpp"
#include "math/natural_cubic.hpp"
#include "test_helpers.hpp"

using namespace splinelab;

namespace {

template <class P>
JointSide<P> end_of(const BezierCurve<P>& c) {
    return {c.evaluate(1.0), c.tangent(1.0), c.derivative().derivative().evaluate(1.0)};
}
template <class P>
JointSide<P> start_of(const BezierCurve<P>& c) {
    return {c.evaluate(0.0), c.tangent(0.0), c.derivative().derivative().evaluate(0.0)};
}

void check_verdicts(const ContinuityReport& r, bool c0, bool c1, bool c2, bool g1, bool g2) {
    CHECK(r.c0 == c0);
    CHECK(r.c1 == c1);
    CHECK(r.c2 == c2);
    CHECK(r.g1 == g1);
    CHECK(r.g2 == g2);
}

}  // namespace

TEST_CASE_TEMPLATE("the two halves of a split Bezier curve are C2 (hence G2)", P, glm::dvec2, glm::dvec3) {
    const auto curve = BezierCurve<P>::from_points(splinelab::test::random_points<P>(5, 3)).value();
    const auto halves = curve.split(0.5);
    // Split at 0.5, both halves stretch their half interval to [0,1] alike, so their
    // derivatives at the joint agree exactly (each is the original's times 1/2, 1/4).
    const auto left = end_of(halves.first), right = start_of(halves.second);
    const auto r = analyze_joint(left, right);
    check_verdicts(r, true, true, true, true, true);
    CHECK(r.position_gap < 1e-14);
    CHECK(r.tangent_angle < 1e-12);
    CHECK(r.speed_ratio == doctest::Approx(1.0));
    CHECK(r.curvature_left == doctest::Approx(r.curvature_right));
}

TEST_CASE("C1 but not C2: matching tangents, different second derivatives") {
    const JointSide<glm::dvec2> left{{1, 1}, {2, 0}, {0, 1}};
    const JointSide<glm::dvec2> right{{1, 1}, {2, 0}, {0, -1}};
    const auto r = analyze_joint(left, right);
    check_verdicts(r, true, true, false, true, false);
    CHECK(r.second_gap == doctest::Approx(2.0));
    // Signed curvature x'y'' - y'x'' over |p'|^3: +2/8 and -2/8.
    CHECK(r.curvature_left == doctest::Approx(0.25));
    CHECK(r.curvature_right == doctest::Approx(-0.25));
    CHECK(r.curvature_gap == doctest::Approx(0.5));
}

TEST_CASE("G1 but not C1: same direction, different length") {
    const JointSide<glm::dvec3> left{{0, 0, 1}, {1, 2, 2}, {0, 0, 0}};
    const JointSide<glm::dvec3> right{{0, 0, 1}, {3, 6, 6}, {0, 0, 0}};
    const auto r = analyze_joint(left, right);
    check_verdicts(r, true, false, false, true, true);  // both straight there: equal (zero) curvature
    CHECK(r.speed_ratio == doctest::Approx(3.0));
    CHECK(r.first_gap == doctest::Approx(6.0));
}

TEST_CASE("G2 but not C2: a reparameterised circle") {
    // A unit circle at angle u on the left, at angle 2u on the right: p' doubles,
    // p'' quadruples, the curvature vector (towards the centre, length 1) is the same.
    const double a = 0.7;
    const glm::dvec2 p(std::cos(a), std::sin(a)), t(-std::sin(a), std::cos(a));
    const JointSide<glm::dvec2> left{p, t, -p}, right{p, 2.0 * t, -4.0 * p};
    const auto r = analyze_joint(left, right);
    check_verdicts(r, true, false, false, true, true);
    CHECK(r.curvature_left == doctest::Approx(1.0));
    CHECK(r.curvature_right == doctest::Approx(1.0));
    // The same speeds with the right piece bending the other way is G1 only.
    const JointSide<glm::dvec2> flipped{p, 2.0 * t, 4.0 * p};
    check_verdicts(analyze_joint(left, flipped), true, false, false, true, false);
}

TEST_CASE("corners, cusps, gaps") {
    const JointSide<glm::dvec2> left{{0, 0}, {1, 0}, {0, 0}};
    const auto corner = analyze_joint(left, JointSide<glm::dvec2>{{0, 0}, {0, 1}, {0, 0}});
    check_verdicts(corner, true, false, false, false, false);
    CHECK(corner.tangent_angle == doctest::Approx(std::acos(-1.0) / 2));
    // Reversal (a cusp): parallel but opposite tangents are not G1.
    const auto reversal = analyze_joint(left, JointSide<glm::dvec2>{{0, 0}, {-1, 0}, {0, 0}});
    CHECK(reversal.tangent_angle == doctest::Approx(std::acos(-1.0)));
    CHECK_FALSE(reversal.g1);
    // A stopped side has no tangent direction.
    const auto stopped = analyze_joint(left, JointSide<glm::dvec2>{{0, 0}, {0, 0}, {1, 0}});
    CHECK_FALSE(stopped.g1);
    CHECK_FALSE(stopped.c1);
    // A gap breaks everything; the gap is judged relative to the length scale.
    const JointSide<glm::dvec2> moved{{1e-3, 0}, {1, 0}, {0, 0}};
    check_verdicts(analyze_joint(left, moved), false, false, false, false, false);
    ContinuityTolerance loose;
    loose.relative = 1e-2;
    check_verdicts(analyze_joint(left, moved, loose), true, true, true, true, true);
    loose.length_scale = 1e-2;  // a small drawing: the same gap is large again
    CHECK_FALSE(analyze_joint(left, moved, loose).c0);
}

TEST_CASE("verdicts do not change with scale") {
    const JointSide<glm::dvec2> left{{1, 1}, {2, 0}, {0, 1}}, right{{1, 1}, {2, 1e-7}, {0, 1}};
    for (double s : {1e-6, 1.0, 1e6}) {
        const JointSide<glm::dvec2> l{s * left.position, s * left.first, s * left.second};
        const JointSide<glm::dvec2> r{s * right.position, s * right.first, s * right.second};
        ContinuityTolerance tol;
        tol.relative = 1e-6;
        tol.angle = 1e-6;
        check_verdicts(analyze_joint(l, r, tol), true, true, true, true, true);
        tol.relative = 1e-8;
        tol.angle = 1e-8;
        check_verdicts(analyze_joint(l, r, tol), true, false, false, false, false);
    }
}

TEST_CASE("joints of a natural cubic spline are C2, of a Hermite spline with arbitrary tangents C1 only") {
    const auto pts = splinelab::test::random_points<glm::dvec3>(6, 4);
    const auto natural = natural_cubic_spline(pts, Parameterization::ChordLength).value();
    const auto arbitrary =
        HermiteSpline<glm::dvec3>::from_tangents(pts, splinelab::test::random_points<glm::dvec3>(6, 9)).value();
    for (std::size_t i = 1; i + 1 < pts.size(); ++i) {
        // Left piece at its end (t = 1), right piece at its start (t = 0), in the global parameter.
        for (const auto* s : {&natural, &arbitrary}) {
            const auto a = s->segment(i - 1), b = s->segment(i);
            const double ha = s->params()[i] - s->params()[i - 1], hb = s->params()[i + 1] - s->params()[i];
            const JointSide<glm::dvec3> l{a.evaluate(1), a.derivative(1) / ha, a.second_derivative(1) / (ha * ha)};
            const JointSide<glm::dvec3> r{b.evaluate(0), b.derivative(0) / hb, b.second_derivative(0) / (hb * hb)};
            const auto report = analyze_joint(l, r, {1e-9, 1e-9, 0.0});
            CHECK(report.c1);
            CHECK(report.c2 == (s == &natural));
        }
    }
}
