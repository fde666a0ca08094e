// Bezier decomposition in one sweep (NURBS Book A5.6) against two independent
// computations: the textbook route of inserting every breakpoint one knot at a
// time (insert_knot), and direct de Boor evaluation of the B-spline.
#include <doctest/doctest.h>

#include <algorithm>
#include <random>

#include "math/bspline.hpp"
#include "math/bspline_refine.hpp"
#include "test_helpers.hpp"

using namespace splinelab;
using splinelab::test::distance;
using splinelab::test::random_points;

namespace {

// Random non-decreasing knots for n points of degree p: gaps of random size,
// some repeated up to p+1 times (breaks included), clamped ends or not.
std::vector<double> random_knots(std::mt19937& rng, int p, std::size_t n, bool clamped) {
    std::uniform_real_distribution<double> gap(0.05, 2.0);
    std::uniform_int_distribution<int> repeat(1, p + 1);
    std::bernoulli_distribution repeated(0.3);
    const std::size_t count = n + static_cast<std::size_t>(p) + 1;
    std::vector<double> t;
    double u = -3.0;
    while (t.size() < count) {
        const int times = repeated(rng) ? repeat(rng) : 1;
        for (int k = 0; k < times && t.size() < count; ++k) t.push_back(u);
        u += gap(rng);
    }
    if (clamped) {
        const auto q = static_cast<std::size_t>(p);
        std::fill(t.begin(), t.begin() + static_cast<std::ptrdiff_t>(q + 1), t[q]);
        std::fill(t.end() - static_cast<std::ptrdiff_t>(q + 1), t.end(), t[n]);
    }
    return t;
}

// The textbook route: insert each breakpoint (domain ends included) until it
// has multiplicity p, one Boehm insertion at a time, then read off the spans.
template <class P>
std::vector<BezierPiece<P>> pieces_by_single_insertions(const BSpline<P>& curve) {
    std::vector<double> breaks = curve.knots().interior_breakpoints();
    breaks.insert(breaks.begin(), curve.domain_begin());
    breaks.push_back(curve.domain_end());
    BSpline<P> refined = curve;
    for (double b : breaks)
        while (refined.knots().multiplicity(b) < curve.degree()) refined = insert_knot(refined, b).value();
    const std::vector<double>& t = refined.knots().values();
    const std::vector<P>& c = refined.control();
    const auto p = static_cast<std::size_t>(curve.degree());
    std::vector<BezierPiece<P>> pieces;
    for (std::size_t k = p; k < c.size(); ++k) {
        if (!(t[k] < t[k + 1]) || t[k] < curve.domain_begin() || t[k + 1] > curve.domain_end()) continue;
        std::vector<P> points(c.begin() + static_cast<std::ptrdiff_t>(k - p), c.begin() + static_cast<std::ptrdiff_t>(k + 1));
        pieces.push_back({t[k], t[k + 1], BezierCurve<P>::from_points(std::move(points)).value()});
    }
    return pieces;
}

}  // namespace

TEST_CASE_TEMPLATE("one-sweep decomposition agrees with single insertions and with de Boor", P, glm::dvec2,
                   glm::dvec3) {
    std::mt19937 rng(20261216);
    std::uniform_int_distribution<std::size_t> extra(0, 25);
    int curves = 0;
    for (int trial = 0; trial < 400; ++trial) {
        const int p = 1 + trial % kMaxDegree;
        const std::size_t n = static_cast<std::size_t>(p) + 1 + extra(rng);
        const bool clamped = trial % 3 == 0;
        auto curve = BSpline<P>::from_knots(random_points<P>(n, unsigned(trial)), p, random_knots(rng, p, n, clamped));
        if (!curve) continue;  // e.g. an empty domain drawn at random
        ++curves;
        const auto sweep = to_bezier_segments(curve.value());
        const auto reference = pieces_by_single_insertions(curve.value());
        REQUIRE(sweep.size() == reference.size());
        REQUIRE(sweep.size() == curve->knots().interior_breakpoints().size() + 1);
        for (std::size_t k = 0; k < sweep.size(); ++k) {
            CHECK(sweep[k].begin == reference[k].begin);
            CHECK(sweep[k].end == reference[k].end);
            const auto& a = sweep[k].curve.control();
            const auto& b = reference[k].curve.control();
            REQUIRE(a.size() == b.size());
            for (std::size_t i = 0; i < a.size(); ++i) CHECK(distance(a[i], b[i]) < 1e-12);
            // s < 1: the curve is continuous from the right, and breaks
            // (multiplicity p+1) jump at the end of a piece.
            for (int j = 0; j < 8; ++j) {
                const double s = j / 8.0;
                const double u = sweep[k].begin + s * (sweep[k].end - sweep[k].begin);
                CHECK(distance(sweep[k].curve.evaluate(s), curve->evaluate(u)) < 1e-12);
            }
        }
    }
    CHECK(curves > 300);
}

TEST_CASE("one-sweep decomposition of a long uniform cubic keeps every span") {
    const std::size_t n = 20000;
    const auto curve = BSpline<glm::dvec2>::uniform(random_points<glm::dvec2>(n, 5), 3).value();
    const auto pieces = to_bezier_segments(curve);
    REQUIRE(pieces.size() == n - 3);
    for (std::size_t k = 0; k < pieces.size(); k += 997) {
        CHECK(pieces[k].begin == double(k));
        CHECK(distance(pieces[k].curve.evaluate(0.5), curve.evaluate(double(k) + 0.5)) < 1e-12);
    }
}
