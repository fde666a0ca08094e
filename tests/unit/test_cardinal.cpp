// Cardinal and Catmull-Rom splines: interpolation, the tangent formula at
// every point, C1 measured at joints and across a closed seam, the cardinal
// matrix form as an independent evaluation, Bezier conversion, end modes,
// the centripetal no-cusp property, errors.
#include <doctest/doctest.h>

#include <cmath>

#include "math/bezier.hpp"
#include "math/cardinal.hpp"
#include "test_helpers.hpp"

using namespace splinelab;
using splinelab::test::distance;
using splinelab::test::parameters;
using splinelab::test::random_points;

namespace {

// Second-order one-sided difference quotients at u from the left and right.
template <class P>
std::pair<P, P> one_sided_derivatives(const HermiteSpline<P>& s, double u, double h = 1e-5) {
    const P left = (3.0 * s.evaluate(u) - 4.0 * s.evaluate(u - h) + s.evaluate(u - 2 * h)) / (2 * h);
    const P right = (-3.0 * s.evaluate(u) + 4.0 * s.evaluate(u + h) - s.evaluate(u + 2 * h)) / (2 * h);
    return {left, right};
}

// The cardinal spline matrix with tension s, rows t^3, t^2, t, 1, acting on
// (p_(i-1), p_i, p_(i+1), p_(i+2)); s = 1/2 is the lecture's Catmull-Rom matrix.
template <class P>
P cardinal_matrix_form(double s, const P& a, const P& b, const P& c, const P& d, double t) {
    const double m[4][4] = {{-s, 2 - s, s - 2, s}, {2 * s, s - 3, 3 - 2 * s, -s}, {-s, 0, s, 0}, {0, 1, 0, 0}};
    const double pw[4] = {t * t * t, t * t, t, 1};
    const P g[4] = {a, b, c, d};
    P p(0.0);
    for (int col = 0; col < 4; ++col) {
        double w = 0;
        for (int row = 0; row < 4; ++row) w += pw[row] * m[row][col];
        p += w * g[col];
    }
    return p;
}

const EndMode all_end_modes[] = {EndMode::TangentGuides, EndMode::Duplicate, EndMode::Reflect};

}  // namespace

TEST_CASE_TEMPLATE("cardinal splines pass through their points", P, glm::dvec2, glm::dvec3) {
    const auto pts = random_points<P>(7, 4);
    for (double alpha : {alpha_uniform, alpha_centripetal, alpha_chordal}) {
        for (EndMode mode : all_end_modes) {
            const auto s = cardinal_spline(pts, {0.5, alpha, mode, false}).value();
            const std::size_t skip = mode == EndMode::TangentGuides ? 1 : 0;
            REQUIRE(s.points().size() == pts.size() - 2 * skip);
            for (std::size_t i = 0; i < s.points().size(); ++i) {
                CHECK(distance(s.evaluate(s.params()[i]), pts[i + skip]) < 1e-14);
            }
            CHECK(s.domain_start() == 0.0);
        }
        const auto closed = cardinal_spline(pts, {0.5, alpha, EndMode::Reflect, true}).value();
        CHECK(closed.segment_count() == pts.size());
        for (std::size_t i = 0; i < pts.size(); ++i) CHECK(distance(closed.evaluate(closed.params()[i]), pts[i]) < 1e-14);
    }
}

TEST_CASE_TEMPLATE("uniform cardinal spline equals the cardinal matrix form", P, glm::dvec2, glm::dvec3) {
    const auto pts = random_points<P>(6, 9);
    for (double s : {0.0, 0.25, 0.5, 0.8}) {
        const auto spline = cardinal_spline(pts, {s, alpha_uniform, EndMode::TangentGuides, false}).value();
        REQUIRE(spline.segment_count() == 3);
        for (std::size_t seg = 0; seg < 3; ++seg) {
            for (double t : parameters(15)) {
                const P expected = cardinal_matrix_form(s, pts[seg], pts[seg + 1], pts[seg + 2], pts[seg + 3], t);
                CHECK(distance(spline.evaluate(double(seg) + t), expected) < 1e-13);
            }
        }
    }
}

TEST_CASE("uniform tangent is s (p[i+1] - p[i-1]); end modes choose the phantoms") {
    const auto pts = random_points<glm::dvec2>(5, 12);
    const double s = 0.3;
    const auto guides = cardinal_spline(pts, {s, 0.0, EndMode::TangentGuides, false}).value();
    for (std::size_t i = 1; i + 1 < pts.size(); ++i) {
        CHECK(distance(guides.derivative(double(i - 1)), s * (pts[i + 1] - pts[i - 1])) < 1e-14);
    }
    const auto dup = cardinal_spline(pts, {s, 0.0, EndMode::Duplicate, false}).value();
    CHECK(distance(dup.derivative(0.0), s * (pts[1] - pts[0])) < 1e-14);
    CHECK(distance(dup.derivative(4.0), s * (pts[4] - pts[3])) < 1e-14);
    const auto refl = cardinal_spline(pts, {s, 0.0, EndMode::Reflect, false}).value();
    CHECK(distance(refl.derivative(0.0), 2 * s * (pts[1] - pts[0])) < 1e-14);
    CHECK(distance(refl.derivative(4.0), 2 * s * (pts[4] - pts[3])) < 1e-14);
    for (std::size_t i = 1; i + 1 < pts.size(); ++i) {
        CHECK(distance(dup.derivative(double(i)), s * (pts[i + 1] - pts[i - 1])) < 1e-14);
        CHECK(distance(refl.derivative(double(i)), s * (pts[i + 1] - pts[i - 1])) < 1e-14);
    }
}

TEST_CASE("non-uniform tangents follow both documented rules") {
    const std::vector<glm::dvec2> pts{{0, 0}, {1, 0.2}, {1.3, 1.5}, {3, 1.0}, {3.2, -0.5}, {5, 0}};
    for (double alpha : {alpha_centripetal, alpha_chordal, 0.75}) {
        std::vector<double> t{0.0};
        for (std::size_t i = 1; i < pts.size(); ++i) t.push_back(t.back() + std::pow(glm::length(pts[i] - pts[i - 1]), alpha));
        const auto knots = cardinal_knots(pts, alpha);
        for (std::size_t i = 0; i < t.size(); ++i) CHECK(knots[i] == doctest::Approx(t[i]).epsilon(1e-15));

        const double s = 0.4;
        const auto chord = cardinal_spline(pts, {s, alpha, EndMode::TangentGuides, false}).value();
        const auto bg = cardinal_spline(pts, {s, alpha, EndMode::TangentGuides, false, TangentRule::BarryGoldman}).value();
        for (std::size_t i = 1; i + 1 < pts.size(); ++i) {
            const double u = t[i] - t[1];
            CHECK(chord.params()[i - 1] == doctest::Approx(u));
            const glm::dvec2 m_chord = 2 * s * (pts[i + 1] - pts[i - 1]) / (t[i + 1] - t[i - 1]);
            CHECK(distance(chord.derivative(u), m_chord) < 1e-12);
            const double d = t[i] - t[i - 1], e = t[i + 1] - t[i];
            const glm::dvec2 m_bg =
                2 * s * ((pts[i] - pts[i - 1]) / d - (pts[i + 1] - pts[i - 1]) / (d + e) + (pts[i + 1] - pts[i]) / e);
            CHECK(distance(bg.derivative(u), m_bg) < 1e-12);
        }
    }
    // Uniform knots: the two rules coincide.
    const auto a = cardinal_spline(pts, {0.5, 0.0, EndMode::Reflect, false}).value();
    const auto b = cardinal_spline(pts, {0.5, 0.0, EndMode::Reflect, false, TangentRule::BarryGoldman}).value();
    for (std::size_t i = 0; i < pts.size(); ++i) CHECK(distance(a.tangents()[i], b.tangents()[i]) < 1e-14);
}

TEST_CASE_TEMPLATE("C1 at every joint, measured numerically", P, glm::dvec2, glm::dvec3) {
    const auto pts = random_points<P>(8, 31);
    for (double alpha : {alpha_uniform, alpha_centripetal, alpha_chordal}) {
        for (TangentRule rule : {TangentRule::ChordDifference, TangentRule::BarryGoldman}) {
            const auto s = cardinal_spline(pts, {0.5, alpha, EndMode::Reflect, false, rule}).value();
            for (std::size_t i = 1; i + 1 < s.points().size(); ++i) {
                const auto [left, right] = one_sided_derivatives(s, s.params()[i]);
                CHECK(distance(left, right) < 1e-6 * (1 + glm::length(left)));
                CHECK(distance(left, s.tangents()[i]) < 1e-6 * (1 + glm::length(left)));
            }
        }
    }
}

TEST_CASE_TEMPLATE("closed curve wraps around with C1 at the seam", P, glm::dvec2, glm::dvec3) {
    const auto pts = random_points<P>(5, 2);
    for (double alpha : {alpha_uniform, alpha_centripetal}) {
        const auto s = cardinal_spline(pts, {0.5, alpha, EndMode::TangentGuides, true}).value();
        CHECK(s.segment_count() == 5);
        CHECK(distance(s.evaluate(s.domain_end()), pts[0]) < 1e-14);
        CHECK(distance(s.derivative(s.domain_start()), s.derivative(s.domain_end())) < 1e-13);
        // Left of the seam is the end of the last segment, right is the start.
        const double h = 1e-5;
        const P left = (3.0 * s.evaluate(s.domain_end()) - 4.0 * s.evaluate(s.domain_end() - h) +
                        s.evaluate(s.domain_end() - 2 * h)) / (2 * h);
        const P right = (-3.0 * s.evaluate(0.0) + 4.0 * s.evaluate(h) - s.evaluate(2 * h)) / (2 * h);
        CHECK(distance(left, right) < 1e-6 * (1 + glm::length(left)));
        // The seam tangent uses the wrapped neighbours p[n-1] and p[1].
        if (alpha == alpha_uniform) CHECK(distance(s.derivative(0.0), 0.5 * (pts[1] - pts[4])) < 1e-14);
    }
}

TEST_CASE("Catmull-Rom Bezier segments: handles p_i +- (p_(i+1) - p_(i-1))/6, same curve") {
    const auto pts = random_points<glm::dvec2>(6, 77);
    const auto s = catmull_rom_spline(pts, alpha_uniform, EndMode::TangentGuides).value();
    const auto segs = s.to_bezier_segments();
    REQUIRE(segs.size() == 3);
    for (std::size_t k = 0; k < segs.size(); ++k) {
        const std::size_t i = k + 1;  // segment from pts[i] to pts[i+1]
        CHECK(distance(segs[k][0], pts[i]) == 0.0);
        CHECK(distance(segs[k][1], pts[i] + (pts[i + 1] - pts[i - 1]) / 6.0) < 1e-15);
        CHECK(distance(segs[k][2], pts[i + 1] - (pts[i + 2] - pts[i]) / 6.0) < 1e-15);
        CHECK(distance(segs[k][3], pts[i + 1]) == 0.0);
    }
    // Non-uniform too: each Bezier segment traces its piece of the spline.
    const auto c = catmull_rom_spline(pts, alpha_centripetal, EndMode::Reflect, true).value();
    const auto csegs = c.to_bezier_segments();
    for (std::size_t k = 0; k < csegs.size(); ++k) {
        const auto bez = BezierCurve<glm::dvec2>::from_points({csegs[k].begin(), csegs[k].end()}).value();
        for (double t : parameters(9)) {
            const double u = c.params()[k] + t * (c.params()[k + 1] - c.params()[k]);
            CHECK(distance(bez.evaluate(t), c.evaluate(u)) < 1e-13);
        }
    }
}

TEST_CASE("local control: moving one point changes at most four segments") {
    auto pts = random_points<glm::dvec2>(9, 5);
    const auto before = catmull_rom_spline(pts, alpha_uniform, EndMode::TangentGuides).value();
    pts[4] += glm::dvec2(0.5, -0.3);
    const auto after = catmull_rom_spline(pts, alpha_uniform, EndMode::TangentGuides).value();
    // Segment k spans pts[k+1]..pts[k+2] and depends on pts[k..k+3].
    for (std::size_t k = 0; k < before.segment_count(); ++k) {
        const bool depends = k <= 4 && 4 <= k + 3;
        const double diff = distance(before.evaluate(double(k) + 0.5), after.evaluate(double(k) + 0.5));
        if (depends) CHECK(diff > 1e-3);
        else CHECK(diff == 0.0);
    }
}

// Collinear points with one short middle segment: the classic configuration in
// which uniform Catmull-Rom overshoots and backtracks (a cusp: zero speed).
TEST_CASE("centripetal Barry-Goldman Catmull-Rom has no cusp where uniform has one") {
    const std::vector<glm::dvec2> pts{{0, 0}, {1, 0}, {1.1, 0}, {5, 0}};
    auto min_forward_speed = [&](double alpha, TangentRule rule) {
        const auto s = cardinal_spline(pts, {0.5, alpha, EndMode::TangentGuides, false, rule}).value();
        double lowest = HUGE_VAL;
        for (int k = 0; k <= 2000; ++k) lowest = std::min(lowest, s.derivative(s.domain_end() * k / 2000.0).x);
        return lowest;
    };
    CHECK(min_forward_speed(alpha_uniform, TangentRule::ChordDifference) < 0.0);  // runs backwards
    CHECK(min_forward_speed(alpha_uniform, TangentRule::BarryGoldman) < 0.0);
    // The lecture's difference quotient does not prevent it, even centripetally ...
    CHECK(min_forward_speed(alpha_centripetal, TangentRule::ChordDifference) < 0.0);
    // ... the Barry-Goldman tangent does (Yuksel et al.), and chordal as well.
    CHECK(min_forward_speed(alpha_centripetal, TangentRule::BarryGoldman) > 0.1);
    CHECK(min_forward_speed(alpha_chordal, TangentRule::BarryGoldman) > 0.1);
}

TEST_CASE("uniform Catmull-Rom self-intersects where centripetal does not") {
    const std::vector<glm::dvec2> pts{{0, 0}, {1, 1}, {1.1, 1}, {2, 0}};
    auto crossings = [&](double alpha, TangentRule rule) {
        const auto s = cardinal_spline(pts, {0.5, alpha, EndMode::TangentGuides, false, rule}).value();
        std::vector<glm::dvec2> poly;
        for (int k = 0; k <= 400; ++k) poly.push_back(s.evaluate(s.domain_end() * k / 400.0));
        auto orient = [](glm::dvec2 a, glm::dvec2 b, glm::dvec2 c) {
            return (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
        };
        int count = 0;
        for (std::size_t i = 0; i + 1 < poly.size(); ++i)
            for (std::size_t j = i + 2; j + 1 < poly.size(); ++j)
                if (orient(poly[i], poly[i + 1], poly[j]) * orient(poly[i], poly[i + 1], poly[j + 1]) < 0 &&
                    orient(poly[j], poly[j + 1], poly[i]) * orient(poly[j], poly[j + 1], poly[i + 1]) < 0)
                    ++count;
        return count;
    };
    CHECK(crossings(alpha_uniform, TangentRule::ChordDifference) > 0);
    CHECK(crossings(alpha_centripetal, TangentRule::ChordDifference) == 0);
    CHECK(crossings(alpha_centripetal, TangentRule::BarryGoldman) == 0);
}

TEST_CASE("coincident points: fine when uniform, an error when alpha > 0") {
    const std::vector<glm::dvec2> pts{{0, 0}, {1, 0}, {1, 0}, {2, 1}};
    CHECK(cardinal_spline(pts, {0.5, 0.0, EndMode::Reflect, false}).ok());
    CHECK(cardinal_spline(pts, {0.5, 0.5, EndMode::Reflect, false}).error() ==
          "point[1] and point[2] coincide: with alpha > 0 that is a zero-length knot interval");
    const std::vector<glm::dvec2> loop{{0, 0}, {1, 0}, {1, 1}, {0, 0}};
    CHECK(cardinal_spline(loop, {0.5, 1.0, EndMode::Reflect, true}).error() ==
          "point[3] and point[0] coincide: with alpha > 0 that is a zero-length knot interval");
    // Duplicate phantoms coincide with the ends by design; that is not an error.
    const auto dup = cardinal_spline(pts, {0.5, 0.5, EndMode::Duplicate, false});
    CHECK_FALSE(dup.ok());  // still the real coincidence in the middle
    const std::vector<glm::dvec2> clean{{0, 0}, {1, 0}, {2, 1}};
    for (TangentRule rule : {TangentRule::ChordDifference, TangentRule::BarryGoldman}) {
        const auto d = cardinal_spline(clean, {0.5, 0.5, EndMode::Duplicate, false, rule}).value();
        CHECK(distance(d.derivative(0.0), (clean[1] - clean[0]) / 1.0) < 1e-14);  // 2s (p1-p0)/(t1-t0)
    }
    // A TangentGuides guide point may coincide with its neighbour.
    const std::vector<glm::dvec2> guide{{0, 0}, {0, 0}, {1, 0}, {2, 1}};
    CHECK(cardinal_spline(guide, {0.5, 0.5, EndMode::TangentGuides, false}).ok());
}

TEST_CASE("invalid cardinal input is rejected with a message") {
    const std::vector<glm::dvec3> three{{0, 0, 0}, {1, 0, 0}, {1, 1, 0}};
    CHECK(cardinal_spline(three, {0.5, 0.0, EndMode::TangentGuides, false}).error() ==
          "need at least 4 points, got 3 (the first and last points only guide the end tangents)");
    CHECK(cardinal_spline(std::vector<glm::dvec3>{{0, 0, 0}}, {0.5, 0.0, EndMode::Reflect, false}).error() ==
          "need at least 2 points, got 1 (a segment joins two points)");
    CHECK(cardinal_spline(std::vector<glm::dvec3>{{0, 0, 0}, {1, 0, 0}}, {0.5, 0.0, EndMode::Reflect, true}).error() ==
          "need at least 3 points, got 2 (a closed curve needs three or more)");
    CHECK(cardinal_spline(three, {std::nan(""), 0.0, EndMode::Reflect, false}).error() == "tension is not a finite number");
    CHECK(cardinal_spline(three, {0.5, HUGE_VAL, EndMode::Reflect, false}).error() == "alpha is not a finite number");
    CHECK(cardinal_spline(three, {0.5, -0.5, EndMode::Reflect, false}).error() ==
          "alpha must be >= 0 (0 uniform, 0.5 centripetal, 1 chordal)");
    CHECK(cardinal_spline(std::vector<glm::dvec3>{{0, 0, 0}, {1, std::nan(""), 0}}).error() ==
          "point[1] is not a finite number");
    // Two points give one straight segment.
    const auto line = catmull_rom_spline(std::vector<glm::dvec2>{{0, 0}, {2, 0}}).value();
    CHECK(distance(line.evaluate(0.5), glm::dvec2(1, 0)) < 1e-15);
}
