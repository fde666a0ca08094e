// The pieces of a B-spline or NURBS curve in PiecewiseCurve, evaluated span by
// span (span_bezier_points, by blossoming), against the one-sweep Bezier
// decomposition (to_bezier_segments, NURBS Book A5.6) evaluated as separate
// Bezier curves: the same pieces, the same values to rounding, the same
// continuity class at every joint.
#include <doctest/doctest.h>

#include <algorithm>
#include <random>

#include "math/bspline_refine.hpp"
#include "math/piecewise_curve.hpp"
#include "test_helpers.hpp"

using namespace splinelab;
using splinelab::test::random_points;

namespace {

// Knots for n points of degree p: uniform, clamped (open uniform) or random
// gaps with knots repeated up to p times inside (kind 1; kind 2 clamps its ends).
std::vector<double> test_knots(std::mt19937& rng, int p, std::size_t n, int kind) {
    const std::size_t count = n + static_cast<std::size_t>(p) + 1;
    std::vector<double> t;
    if (kind == 0) {
        for (std::size_t i = 0; i < count; ++i) t.push_back(double(i) - p);
        return t;
    }
    std::uniform_real_distribution<double> gap(0.05, 2.0);
    std::uniform_int_distribution<int> repeat(1, p);
    std::bernoulli_distribution repeated(0.3);
    double u = -1.5;
    while (t.size() < count) {
        const int times = repeated(rng) ? repeat(rng) : 1;
        for (int k = 0; k < times && t.size() < count; ++k) t.push_back(u);
        u += gap(rng);
    }
    if (kind == 2) {  // clamped ends
        const auto q = static_cast<std::size_t>(p);
        std::fill(t.begin(), t.begin() + static_cast<std::ptrdiff_t>(q + 1), t[q]);
        std::fill(t.end() - static_cast<std::ptrdiff_t>(q + 1), t.end(), t[n]);
    }
    return t;
}

// The reference: one Bezier piece of the sweep with its two derivative
// curves, mapped to the global parameter by the chain rule.
template <class P>
JointSide<P> reference_jet(const BezierPiece<P>& piece, double u) {
    const double inv = 1.0 / (piece.end - piece.begin);
    const BezierCurve<P> d1 = piece.curve.derivative();
    const BezierCurve<P> d2 = d1.derivative();
    const double s = std::clamp((u - piece.begin) * inv, 0.0, 1.0);
    return {piece.curve.evaluate(s), d1.evaluate(s) * inv, d2.evaluate(s) * (inv * inv)};
}

template <class P>
std::vector<CurvePiece<P>> reference_pieces(const std::vector<BezierPiece<P>>& sweep) {
    std::vector<CurvePiece<P>> pieces;
    for (const auto& piece : sweep)
        pieces.push_back({piece.begin, piece.end, [piece](double u) { return reference_jet(piece, u); }});
    return pieces;
}

template <class P>
double magnitude(const std::vector<P>& points) {
    double m = 0.0;
    for (const P& q : points) m = std::max(m, glm::length(q));
    return m;
}

// |a - b| within 1e-12 of the scale a derivative of that order can reach:
// Bezier points of size m, differenced once per order (factor 2p), times the
// chain rule's 1/(end - begin).
template <class P>
void check_close(const JointSide<P>& got, const JointSide<P>& want, double m, int p, double inv) {
    const double tol = 1e-12 * m;
    const double d = 2.0 * p * inv;
    CHECK(glm::length(got.position - want.position) <= tol);
    CHECK(glm::length(got.first - want.first) <= tol * d);
    CHECK(glm::length(got.second - want.second) <= tol * d * d);
}

void check_same_class(const ContinuityReport& a, const ContinuityReport& b) {
    CHECK(a.c0 == b.c0);
    CHECK(a.c1 == b.c1);
    CHECK(a.c2 == b.c2);
    CHECK(a.g1 == b.g1);
    CHECK(a.g2 == b.g2);
}

// The sweep gives the pieces' intervals (of the homogeneous curve for a NURBS).
template <class P, class Q>
void check_against_sweep(const PiecewiseCurve<P>& curve, const std::vector<BezierPiece<Q>>& sweep,
                         const PiecewiseCurve<P>& reference, double m, int p, std::mt19937& rng) {
    REQUIRE(curve.piece_count() == sweep.size());
    std::uniform_real_distribution<double> inside(0.0, 1.0);
    for (std::size_t i = 0; i < sweep.size(); ++i) {
        REQUIRE(curve.piece_begin(i) == sweep[i].begin);
        REQUIRE(curve.piece_end(i) == sweep[i].end);
        const double h = sweep[i].end - sweep[i].begin;
        for (double f : {0.0, 0.25, 0.5, inside(rng), 1.0}) {
            const double u = f == 1.0 ? sweep[i].end : sweep[i].begin + f * h;
            check_close(curve.evaluate_piece(i, u), reference.evaluate_piece(i, u), m, p, 1.0 / h);
        }
    }
    const auto got = curve.joints();
    const auto want = reference.joints();
    REQUIRE(got.size() == want.size());
    for (std::size_t j = 0; j < got.size(); ++j) {
        CHECK(got[j].u == want[j].u);
        check_same_class(got[j].continuity, want[j].continuity);
    }
}

}  // namespace

TEST_CASE_TEMPLATE("B-spline pieces evaluated span by span agree with the Bezier decomposition", P, glm::dvec2,
                   glm::dvec3) {
    std::mt19937 rng(20261224);
    std::uniform_int_distribution<std::size_t> extra(0, 20);
    std::uniform_real_distribution<double> size(0.5, 1e4);
    int curves = 0;
    for (int trial = 0; trial < 300; ++trial) {
        const int p = 1 + trial % 5;
        const int kind = (trial / 5) % 3;  // uniform, random unclamped, random clamped
        const std::size_t n = static_cast<std::size_t>(p) + 1 + extra(rng);
        std::vector<P> points = random_points<P>(n, unsigned(trial));
        const double scale = size(rng);
        for (P& q : points) q *= scale;
        auto spline = BSpline<P>::from_knots(points, p, test_knots(rng, p, n, kind));
        if (!spline) continue;
        ++curves;
        const auto sweep = to_bezier_segments(spline.value());
        const auto reference = PiecewiseCurve<P>::from_pieces(reference_pieces(sweep), false).value();
        check_against_sweep(piecewise_from(spline.value()), sweep, reference, magnitude(points), p, rng);
    }
    CHECK(curves > 250);
}

TEST_CASE("a closed B-spline's pieces and seam agree with the Bezier decomposition") {
    using P = glm::dvec2;
    std::mt19937 rng(7);
    for (int p = 1; p <= 5; ++p) {
        const auto points = random_points<P>(9, unsigned(p));
        const auto spline = BSpline<P>::closed(points, p).value();
        const auto sweep = to_bezier_segments(spline);
        const auto reference = PiecewiseCurve<P>::from_pieces(reference_pieces(sweep), true).value();
        const auto curve = piecewise_from(spline, true);
        check_against_sweep(curve, sweep, reference, magnitude(spline.control()), p, rng);
        CHECK(curve.joints().back().continuity.c0);
    }
}

TEST_CASE("NURBS pieces agree with the quotient rule on the decomposed homogeneous curve") {
    using P = glm::dvec2;
    using H = NurbsCurve<P>::Homogeneous;
    std::mt19937 rng(1224);
    std::uniform_real_distribution<double> weight(0.25, 4.0);
    std::uniform_int_distribution<std::size_t> extra(0, 15);
    int curves = 0;
    for (int trial = 0; trial < 150; ++trial) {
        const int p = 1 + trial % 5;
        const std::size_t n = static_cast<std::size_t>(p) + 1 + extra(rng);
        std::vector<double> weights(n);
        for (double& w : weights) w = weight(rng);
        auto knots = KnotVector::from_values(test_knots(rng, p, n, 1 + trial % 2), p, n);
        if (!knots) continue;
        auto nurbs = NurbsCurve<P>::create(random_points<P>(n, unsigned(trial + 1000)), weights, knots.value());
        if (!nurbs) continue;
        ++curves;
        const auto homogeneous = BSpline<H>::create(nurbs->homogeneous_control(), nurbs->knots()).value();
        const auto sweep = to_bezier_segments(homogeneous);
        // The former evaluation: each homogeneous Bezier piece, then C = a / w and its derivatives.
        std::vector<CurvePiece<P>> pieces;
        for (const auto& piece : sweep) {
            pieces.push_back({piece.begin, piece.end, [piece](double u) {
                                  const JointSide<H> a = reference_jet(piece, u);
                                  const double w = a.position[2], w1 = a.first[2], w2 = a.second[2];
                                  const P c = P(a.position) / w;
                                  const P c1 = (P(a.first) - w1 * c) / w;
                                  const P c2 = (P(a.second) - 2 * w1 * c1 - w2 * c) / w;
                                  return JointSide<P>{c, c1, c2};
                              }});
        }
        const auto reference = PiecewiseCurve<P>::from_pieces(std::move(pieces), false).value();
        // Quotients by w >= 1/4 (weights in [1/4, 4]) magnify the homogeneous
        // rounding by up to 16 per order; 4^3 covers position to second derivative.
        const double m = magnitude(homogeneous.control()) * 64.0;
        check_against_sweep(piecewise_from(nurbs.value()), sweep, reference, m, p, rng);
    }
    CHECK(curves > 100);
}

TEST_CASE("span_bezier_points: the span's Bezier points, interpolating the curve at the span's ends") {
    using P = glm::dvec3;
    std::mt19937 rng(99);
    for (int p = 1; p <= kMaxDegree; ++p) {
        const std::size_t n = static_cast<std::size_t>(p) + 6;
        const auto spline = BSpline<P>::from_knots(random_points<P>(n, unsigned(p)), p, test_knots(rng, p, n, 1)).value();
        const auto sweep = to_bezier_segments(spline);
        const std::vector<double>& t = spline.knots().values();
        std::size_t piece = 0;
        for (std::size_t a = std::size_t(p); a < n; ++a) {
            if (!(t[a] < t[a + 1])) continue;
            std::vector<P> points(std::size_t(p) + 1);
            const P origin = spline.control()[a];
            span_bezier_points(spline, a, origin, points.data());
            REQUIRE(piece < sweep.size());
            for (std::size_t j = 0; j < points.size(); ++j)
                CHECK(glm::length(points[j] + origin - sweep[piece].curve.control()[j]) <= 1e-12);
            CHECK(glm::length(points.front() + origin - spline.evaluate(t[a])) <= 1e-12);
            ++piece;
        }
        CHECK(piece == sweep.size());
    }
}

TEST_CASE("a long B-spline far from the origin is C2 at every joint") {
    // Points near x = 10^6 with spans of 1/n: a Bezier point rounded at the
    // size of its coordinates (about 1e-10) would make p' disagree across a
    // joint by about 1e-9 of its size, the continuity tolerance.
    using P = glm::dvec2;
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> step(0.3, 1.0), jitter(-1.0, 1.0);
    std::vector<P> points;
    double x = 1e6;
    for (int i = 0; i < 20000; ++i) points.emplace_back(x += step(rng), jitter(rng));
    const auto curve = piecewise_from(BSpline<P>::open_uniform(points, 3).value());
    std::size_t joints = 0, c2 = 0;
    curve.for_each_joint([&](const PiecewiseCurve<P>::Joint& j) {
        ++joints;
        if (j.continuity.c2) ++c2;
    });
    CHECK(joints == curve.piece_count() - 1);
    CHECK(c2 == joints);
}

namespace {
class ConstantPieces final : public PieceSource<glm::dvec2> {
public:
    JointSide<glm::dvec2> evaluate(std::size_t piece, double) const override {
        return {glm::dvec2(double(piece), 0.0), glm::dvec2(0.0), glm::dvec2(0.0)};
    }
};
}  // namespace

TEST_CASE("from_source: piece i on [b_i, b_(i+1)], refusing a missing source and empty intervals") {
    using P = glm::dvec2;
    const auto source = std::make_shared<const ConstantPieces>();
    CHECK_FALSE(PiecewiseCurve<P>::from_source({0.0, 1.0}, nullptr, false).ok());
    CHECK_FALSE(PiecewiseCurve<P>::from_source({0.0}, source, false).ok());
    const auto flat = PiecewiseCurve<P>::from_source({0.0, 1.0, 1.0}, source, false);
    REQUIRE_FALSE(flat.ok());
    CHECK(flat.error().find("piece 1") != std::string::npos);
    const auto curve = PiecewiseCurve<P>::from_source({0.0, 1.0, 3.0}, source, false).value();
    CHECK(curve.piece_count() == 2);
    CHECK(curve.position(0.5).x == 0.0);
    CHECK(curve.position(1.0).x == 1.0);  // a joint belongs to the piece that starts there
    CHECK(curve.position(9.0).x == 1.0);
    const CurvePiece<P> copy = curve.piece(1);
    CHECK(copy.begin == 1.0);
    CHECK(copy.end == 3.0);
    CHECK(copy.evaluate(2.0).position.x == 1.0);
}
