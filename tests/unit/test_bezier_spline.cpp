// Piecewise Bezier paths: continuity at joints measured numerically against
// the joint type, the drag operations, evaluation against BezierCurve,
// open and closed paths, errors.
#include <doctest/doctest.h>

#include <cmath>

#include "math/bezier.hpp"
#include "math/bezier_spline.hpp"
#include "test_helpers.hpp"

using namespace splinelab;
using splinelab::test::distance;
using splinelab::test::parameters;
using splinelab::test::random_points;

namespace {

using V = glm::dvec2;

// Second-order one-sided difference quotients at u from the left and right.
template <class P>
std::pair<P, P> one_sided_derivatives(const BezierSpline<P>& s, double u, double h = 1e-5) {
    const P left = (3.0 * s.evaluate(u) - 4.0 * s.evaluate(u - h) + s.evaluate(u - 2 * h)) / (2 * h);
    const P right = (-3.0 * s.evaluate(u) + 4.0 * s.evaluate(u + h) - s.evaluate(u + 2 * h)) / (2 * h);
    return {left, right};
}

// A three-anchor path whose middle joint has the given type, with an in-handle
// of length in_length pointing along direction in_dir (before enforcement).
BezierSpline<V> three_anchor_path(JointType joint, V in_dir, double in_length) {
    std::vector<Anchor<V>> a{
        {{0, 0}, {-1, 0}, {1, 1}, JointType::Corner},
        {{3, 1}, V(3, 1) + in_length * in_dir, {4, 2}, joint},
        {{6, 0}, {5, 1}, {7, 0}, JointType::Corner},
    };
    return BezierSpline<V>::from_anchors(a).value();
}

double angle_between(V a, V b) { return std::acos(glm::dot(a, b) / (glm::length(a) * glm::length(b))); }

}  // namespace

TEST_CASE("Smooth joint: C1, measured on both sides of the joint") {
    const auto s = three_anchor_path(JointType::Smooth, glm::normalize(V(-1, -3)), 0.4);
    const auto [left, right] = one_sided_derivatives(s, 1.0);
    CHECK(distance(left, right) < 1e-7);
    CHECK(distance(right, 3.0 * V(1, 1)) < 1e-7);  // 3 (out - anchor)
}

TEST_CASE("Aligned joint with unequal handles: G1 but not C1") {
    const auto s = three_anchor_path(JointType::Aligned, glm::normalize(V(-1, -3)), 0.4);
    const auto [left, right] = one_sided_derivatives(s, 1.0);
    CHECK(angle_between(left, right) < 1e-6);                     // same direction
    CHECK(std::abs(glm::length(left) - glm::length(right)) > 1.0);  // different speed
    CHECK(glm::length(left) == doctest::Approx(3 * 0.4).epsilon(1e-6));  // in-handle kept its length
}

TEST_CASE("Corner joint with kinked handles: neither G1 nor C1") {
    const auto s = three_anchor_path(JointType::Corner, glm::normalize(V(-1, -3)), 0.4);
    const auto [left, right] = one_sided_derivatives(s, 1.0);
    CHECK(angle_between(left, right) > 0.3);
    // Still C0: the curve meets itself at the anchor.
    CHECK(distance(s.evaluate(1.0 - 1e-9), s.evaluate(1.0 + 1e-9)) < 1e-8);
}

TEST_CASE("dragging a handle keeps the joint's constraint") {
    auto s = three_anchor_path(JointType::Aligned, V(-1, 0), 2.0);
    const V anchor = s.anchors()[1].position;
    const double in_length = glm::length(s.anchors()[1].handle_in - anchor);
    REQUIRE(s.move_handle(1, HandleSide::Out, anchor + V(0, 5)));
    CHECK(distance(s.anchors()[1].handle_out, anchor + V(0, 5)) == 0.0);
    CHECK(distance(s.anchors()[1].handle_in, anchor + V(0, -in_length)) < 1e-14);  // flipped, same length

    REQUIRE(s.set_joint(1, JointType::Smooth));
    CHECK(distance(s.anchors()[1].handle_in, anchor - V(0, 5)) < 1e-14);  // out-handle wins
    REQUIRE(s.move_handle(1, HandleSide::In, anchor + V(2, 1)));
    CHECK(distance(s.anchors()[1].handle_out, anchor - V(2, 1)) < 1e-14);  // mirrored

    REQUIRE(s.set_joint(1, JointType::Corner));
    const V out_before = s.anchors()[1].handle_out;
    REQUIRE(s.move_handle(1, HandleSide::In, anchor + V(7, 7)));
    CHECK(distance(s.anchors()[1].handle_out, out_before) == 0.0);  // independent

    // An aligned handle dragged onto its anchor has no direction: the other stays.
    REQUIRE(s.set_joint(1, JointType::Aligned));
    const V in_before = s.anchors()[1].handle_in;
    REQUIRE(s.move_handle(1, HandleSide::Out, anchor));
    CHECK(distance(s.anchors()[1].handle_in, in_before) == 0.0);
}

TEST_CASE("moving an anchor carries its handles; bad edits change nothing") {
    auto s = three_anchor_path(JointType::Smooth, V(-1, 0), 1.0);
    const auto a = s.anchors()[1];
    REQUIRE(s.move_anchor(1, a.position + V(1, -2)));
    CHECK(distance(s.anchors()[1].handle_in, a.handle_in + V(1, -2)) == 0.0);
    CHECK(distance(s.anchors()[1].handle_out, a.handle_out + V(1, -2)) == 0.0);

    const auto before = s.anchors();
    CHECK_FALSE(s.move_anchor(3, V(0, 0)));
    CHECK_FALSE(s.move_anchor(0, V(std::nan(""), 0)));
    CHECK_FALSE(s.move_handle(9, HandleSide::In, V(0, 0)));
    CHECK_FALSE(s.move_handle(1, HandleSide::In, V(HUGE_VAL, 0)));
    CHECK_FALSE(s.set_joint(5, JointType::Corner));
    for (std::size_t i = 0; i < before.size(); ++i) {
        CHECK(s.anchors()[i].position == before[i].position);
        CHECK(s.anchors()[i].handle_in == before[i].handle_in);
        CHECK(s.anchors()[i].handle_out == before[i].handle_out);
    }
}

TEST_CASE_TEMPLATE("evaluation and derivatives agree with BezierCurve per segment", P, glm::dvec2, glm::dvec3) {
    const auto r = random_points<P>(12, 6);
    std::vector<Anchor<P>> anchors;
    for (std::size_t i = 0; i < 4; ++i) anchors.push_back({r[3 * i], r[3 * i + 1], r[3 * i + 2], JointType::Corner});
    for (bool closed : {false, true}) {
        const auto s = BezierSpline<P>::from_anchors(anchors, closed).value();
        CHECK(s.segment_count() == (closed ? 4u : 3u));
        const auto segs = s.segments();
        for (std::size_t i = 0; i < segs.size(); ++i) {
            const auto bez = BezierCurve<P>::from_points({segs[i].begin(), segs[i].end()}).value();
            for (double t : parameters(11)) {
                const double u = double(i) + t * 0.999999;
                const double local = u - double(i);
                CHECK(distance(s.evaluate(u), bez.evaluate(local)) < 1e-14);
                CHECK(distance(s.derivative(u), bez.tangent(local)) < 1e-13);
                CHECK(distance(s.second_derivative(u), bez.derivative().tangent(local)) < 1e-12);
            }
        }
        // Anchors are interpolated; handles are not.
        for (std::size_t i = 0; i < anchors.size(); ++i) CHECK(distance(s.evaluate(double(i)), r[3 * i]) < 1e-15);
    }
}

TEST_CASE("closed path: the last segment returns to the first anchor, C1 at a smooth seam") {
    std::vector<Anchor<V>> a{
        {{0, 0}, {-1, 1}, {1, -1}, JointType::Smooth},
        {{3, 0}, {2, -1}, {4, 1}, JointType::Smooth},
        {{1.5, 3}, {3, 3}, {0, 3}, JointType::Smooth},
    };
    const auto s = BezierSpline<V>::from_anchors(a, true).value();
    CHECK(s.closed());
    CHECK(s.segment_count() == 3);
    CHECK(distance(s.evaluate(3.0), a[0].position) < 1e-15);
    const double h = 1e-5;
    const V left = (3.0 * s.evaluate(3.0) - 4.0 * s.evaluate(3.0 - h) + s.evaluate(3.0 - 2 * h)) / (2 * h);
    const auto [unused, right] = one_sided_derivatives(s, 0.0);
    (void)unused;
    CHECK(distance(left, right) < 1e-7);
    const auto segs = s.segments();
    CHECK(distance(segs[2][2], a[0].handle_in) == 0.0);
}

TEST_CASE("from_anchors enforces each joint, keeping the out-handle") {
    std::vector<Anchor<V>> a{
        {{0, 0}, {5, 5}, {1, 0}, JointType::Smooth},
        {{2, 0}, {2, 3}, {4, 0}, JointType::Aligned},
        {{5, 0}, {4, 4}, {6, 6}, JointType::Corner},
    };
    const auto s = BezierSpline<V>::from_anchors(a).value();
    CHECK(distance(s.anchors()[0].handle_in, V(-1, 0)) == 0.0);
    CHECK(distance(s.anchors()[1].handle_in, V(-1, 0)) < 1e-15);  // length 3, turned opposite
    CHECK(distance(s.anchors()[2].handle_in, V(4, 4)) == 0.0);
}

TEST_CASE("parameters are clamped to [0, segment_count]; NaN maps to 0") {
    const auto s = three_anchor_path(JointType::Smooth, V(-1, 0), 1.0);
    CHECK(distance(s.evaluate(-2.0), V(0, 0)) == 0.0);
    CHECK(distance(s.evaluate(7.0), V(6, 0)) == 0.0);
    CHECK(distance(s.evaluate(std::nan("")), V(0, 0)) == 0.0);
    CHECK(distance(s.derivative(std::nan("")), 3.0 * V(1, 1)) < 1e-15);
}

TEST_CASE("invalid anchors are rejected with a message") {
    using S = BezierSpline<glm::dvec3>;
    CHECK(S::from_anchors({}).error() == "need at least 2 anchors, got 0 (a segment joins two anchors)");
    const Anchor<glm::dvec3> ok{{0, 0, 0}, {0, 0, 0}, {1, 0, 0}, JointType::Corner};
    auto bad = ok;
    bad.position.z = std::nan("");
    CHECK(S::from_anchors({ok, bad}).error() == "anchor[1] position is not a finite number");
    bad = ok;
    bad.handle_in.x = HUGE_VAL;
    CHECK(S::from_anchors({bad, ok}).error() == "anchor[0] in-handle is not a finite number");
    bad = ok;
    bad.handle_out.y = -HUGE_VAL;
    CHECK(S::from_anchors({ok, bad}).error() == "anchor[1] out-handle is not a finite number");
    const Anchor<glm::dvec3> huge{{1.5e308, 0, 0}, {0, 0, 0}, {-1.5e308, 0, 0}, JointType::Smooth};
    CHECK(S::from_anchors({ok, huge}).error() ==
          "anchor[1] in-handle is out of double range after enforcing its joint");
}
