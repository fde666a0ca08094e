// Subdivision curves: convergence to B-splines evaluated here with their own
// explicit basis polynomials, Lane-Riesenfeld against Chaikin and the cubic
// rule, four-point interpolation and cubic reproduction, edge/vertex flags,
// affine invariance, convex hull, point counts, buffers, and every error path.
#include <doctest/doctest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "math/bounds.hpp"
#include "math/subdivision.hpp"
#include "math/subdivision_rules.hpp"
#include "test_helpers.hpp"

using namespace splinelab;
using splinelab::test::distance;
using splinelab::test::random_points;

namespace {

// [SECTION] An independent uniform B-spline

// Span s of a uniform B-spline of degree d is controlled by c_s .. c_(s+d).
template <class P>
struct TestSpline {
    int degree;
    std::vector<P> control;
    bool periodic;

    std::size_t spans() const {
        return periodic ? control.size() : control.size() - static_cast<std::size_t>(degree);
    }

    // The weights of c_s .. c_(s+d) at local t: the explicit quadratic and
    // cubic polynomials, and for other degrees the truncated-power form
    // N(x) = 1/d! sum_k (-1)^k C(d+1,k) (x-k)_+^d of the basis on [0, d+1].
    std::array<double, 8> weights(double t) const {
        const double s = 1.0 - t;
        if (degree == 2) return {0.5 * s * s, 0.5 * (-2 * t * t + 2 * t + 1), 0.5 * t * t};
        if (degree == 3) {
            return {s * s * s / 6, (3 * t * t * t - 6 * t * t + 4) / 6, (-3 * t * t * t + 3 * t * t + 3 * t + 1) / 6,
                    t * t * t / 6};
        }
        std::array<double, 8> w{};
        double factorial = 1;
        for (int k = 2; k <= degree; ++k) factorial *= k;
        for (int j = 0; j <= degree; ++j) {
            const double x = t + double(degree - j);
            double sum = 0, binom = 1, sign = 1;
            for (int k = 0; k <= degree + 1; ++k) {
                if (x > k) sum += sign * binom * std::pow(x - k, degree);
                binom = binom * double(degree + 1 - k) / double(k + 1);
                sign = -sign;
            }
            w[std::size_t(j)] = sum / factorial;
        }
        return w;
    }

    // u in [0, spans()]; a periodic curve takes any u.
    P at(double u) const {
        const double n = double(spans());
        if (periodic) u -= n * std::floor(u / n);
        auto span = static_cast<std::size_t>(std::floor(u));
        if (span >= spans()) span = spans() - 1;
        const auto w = weights(u - double(span));
        P p(0.0);
        for (std::size_t j = 0; j <= std::size_t(degree); ++j) p += w[j] * control[(span + j) % control.size()];
        return p;
    }
};

// Distance from q to the curve: 16 samples per span, then a ternary search on
// the distance around every sample that is a local minimum (a curve passing
// near itself has several). An upper bound of the true distance, which is what
// "q lies on the curve" needs.
template <class P>
double distance_to(const TestSpline<P>& curve, const P& q) {
    const double n = double(curve.spans());
    const int per_span = 16;
    const int count = int(n) * per_span;
    std::vector<double> dist(std::size_t(count) + 1);
    for (int k = 0; k <= count; ++k) dist[std::size_t(k)] = distance(curve.at(double(k) / per_span), q);
    double best = *std::min_element(dist.begin(), dist.end());
    for (int k = 0; k <= count; ++k) {
        const double here = dist[std::size_t(k)];
        if ((k > 0 && dist[std::size_t(k - 1)] < here) || (k < count && dist[std::size_t(k + 1)] < here)) continue;
        double lo = double(k - 1) / per_span, hi = double(k + 1) / per_span;
        if (!curve.periodic) lo = std::max(0.0, lo), hi = std::min(n, hi);
        for (int it = 0; it < 60; ++it) {
            const double a = lo + (hi - lo) / 3, b = hi - (hi - lo) / 3;
            if (distance(curve.at(a), q) < distance(curve.at(b), q)) hi = b; else lo = a;
        }
        best = std::min(best, distance(curve.at(0.5 * (lo + hi)), q));
    }
    return best;
}

template <class P>
double max_distance_to(const TestSpline<P>& curve, const std::vector<P>& pts) {
    double worst = 0;
    for (const P& q : pts) worst = std::max(worst, distance_to(curve, q));
    return worst;
}

template <class P>
std::vector<P> doubled_ends(const std::vector<P>& p) {
    std::vector<P> c{p.front()};
    c.insert(c.end(), p.begin(), p.end());
    c.push_back(p.back());
    return c;
}

template <class P>
std::vector<P> reflected_ends(const std::vector<P>& p) {
    std::vector<P> c{2.0 * p[0] - p[1]};
    c.insert(c.end(), p.begin(), p.end());
    c.push_back(2.0 * p.back() - p[p.size() - 2]);
    return c;
}

template <class P>
SubdivisionCurve<P> make(const std::vector<P>& pts, bool closed, SubdivisionRule rule) {
    auto c = SubdivisionCurve<P>::create(pts, closed, rule);
    REQUIRE_MESSAGE(c.ok(), c.error());
    return c.value();
}

template <class P>
void check_same(const std::vector<P>& a, const std::vector<P>& b, double tol) {
    REQUIRE(a.size() == b.size());
    for (std::size_t i = 0; i < a.size(); ++i) CHECK(distance(a[i], b[i]) < tol);
}

// The refined polygons converge to `limit`: distances shrink by the 1/4 per
// level of control polygons under knot insertion, down to a small number.
template <class P>
void check_converges(const SubdivisionCurve<P>& curve, const TestSpline<P>& limit, int max_level) {
    double previous = max_distance_to(limit, curve.polygon());
    for (int k = 1; k <= max_level; ++k) {
        const double d = max_distance_to(limit, curve.refined(k).value());
        CAPTURE(k);
        if (k >= 2) CHECK(d < 0.35 * previous);
        previous = d;
    }
    CHECK(previous < 1e-3);
}

const SubdivisionRule kApproximating[] = {
    SubdivisionRule::chaikin(),          SubdivisionRule::cubic_bspline(),    SubdivisionRule::lane_riesenfeld(1),
    SubdivisionRule::lane_riesenfeld(2), SubdivisionRule::lane_riesenfeld(4), SubdivisionRule::lane_riesenfeld(5),
    SubdivisionRule::lane_riesenfeld(7)};

}  // namespace

// [SECTION] Limits

TEST_CASE_TEMPLATE("Chaikin converges to the quadratic uniform B-spline", P, glm::dvec2, glm::dvec3) {
    const auto pts = random_points<P>(7, 21);
    check_converges(make(pts, true, SubdivisionRule::chaikin()), TestSpline<P>{2, pts, true}, 6);
    // Open: the quadratic B-spline of the polygon with doubled end points.
    check_converges(make(pts, false, SubdivisionRule::chaikin()), TestSpline<P>{2, doubled_ends(pts), false}, 6);
}

TEST_CASE_TEMPLATE("the cubic rule converges to the cubic uniform B-spline", P, glm::dvec2, glm::dvec3) {
    const auto pts = random_points<P>(6, 22);
    check_converges(make(pts, true, SubdivisionRule::cubic_bspline()), TestSpline<P>{3, pts, true}, 6);
    // Open: the cubic B-spline of the polygon extended by reflected phantoms.
    check_converges(make(pts, false, SubdivisionRule::cubic_bspline()),
                    TestSpline<P>{3, reflected_ends(pts), false}, 6);
}

TEST_CASE("closed Lane-Riesenfeld of degree d converges to the degree-d uniform B-spline") {
    const auto pts = random_points<glm::dvec2>(8, 23);
    for (int d : {1, 4, 5, 6}) {
        CAPTURE(d);
        const auto curve = make(pts, true, SubdivisionRule::lane_riesenfeld(d));
        const TestSpline<glm::dvec2> limit{d, pts, true};
        if (d == 1) {
            // The limit is the polygon itself, reached at once.
            CHECK(max_distance_to(limit, curve.refined(3).value()) < 1e-12);
        } else {
            check_converges(curve, limit, 6);
        }
    }
}

TEST_CASE_TEMPLATE("limit points lie on the limit curve and converge from the levels", P, glm::dvec2, glm::dvec3) {
    const auto pts = random_points<P>(6, 24);
    for (bool closed : {true, false}) {
        CAPTURE(closed);
        const auto cubic = make(pts, closed, SubdivisionRule::cubic_bspline());
        const TestSpline<P> cubic_limit{3, closed ? pts : reflected_ends(pts), closed};
        const auto lp = cubic.limit_points();
        CHECK(lp.size() == pts.size());
        CHECK(max_distance_to(cubic_limit, lp) < 1e-12);
        for (std::size_t i = 0; i < pts.size(); ++i) {
            const bool end = !closed && (i == 0 || i + 1 == pts.size());
            const std::size_t m = pts.size();
            const P expected =
                end ? pts[i] : (pts[(i + m - 1) % m] + 4.0 * pts[i] + pts[(i + 1) % m]) / 6.0;
            CHECK(distance(lp[i], expected) < 1e-14);
        }
        // Limit points of a refined level lie on the original's limit curve.
        const auto level3 = make(cubic.refined(3).value(), closed, SubdivisionRule::cubic_bspline());
        CHECK(max_distance_to(cubic_limit, level3.limit_points()) < 1e-12);

        const auto chaikin = make(pts, closed, SubdivisionRule::chaikin());
        const TestSpline<P> quad_limit{2, closed ? pts : doubled_ends(pts), closed};
        const auto qp = chaikin.limit_points();
        CHECK(qp.size() == (closed ? pts.size() : pts.size() + 1));
        CHECK(max_distance_to(quad_limit, qp) < 1e-12);
        const auto level2 = make(chaikin.refined(2).value(), closed, SubdivisionRule::chaikin());
        CHECK(max_distance_to(quad_limit, level2.limit_points()) < 1e-12);
    }
}

TEST_CASE("sampled limit curves follow the B-spline span by span") {
    const auto pts = random_points<glm::dvec2>(5, 25);
    const int per_span = 8;
    const std::size_t m = pts.size();
    // Closed cubic: span i is centred on vertex i, so it starts at p_(i-1).
    std::vector<glm::dvec2> shifted(m);
    for (std::size_t i = 0; i < m; ++i) shifted[i] = pts[(i + m - 1) % m];
    const TestSpline<glm::dvec2> closed_cubic{3, shifted, true};
    const auto cs = make(pts, true, SubdivisionRule::cubic_bspline()).sample_limit_curve(per_span).value();
    REQUIRE(cs.size() == m * per_span);
    for (std::size_t k = 0; k < cs.size(); ++k) {
        CHECK(distance(cs[k], closed_cubic.at(double(k) / per_span)) < 1e-13);
    }
    // Open Chaikin: m spans of the doubled polygon, from p0 to pn inclusive.
    const TestSpline<glm::dvec2> open_quad{2, doubled_ends(pts), false};
    const auto qs = make(pts, false, SubdivisionRule::chaikin()).sample_limit_curve(per_span).value();
    REQUIRE(qs.size() == m * per_span + 1);
    for (std::size_t k = 0; k < qs.size(); ++k) CHECK(distance(qs[k], open_quad.at(double(k) / per_span)) < 1e-13);
    CHECK(distance(qs.front(), pts.front()) < 1e-15);
    CHECK(distance(qs.back(), pts.back()) < 1e-15);
    // Open Lane-Riesenfeld 5: the limit points lie on the degree-5 B-spline inside.
    const auto pts9 = random_points<glm::dvec2>(9, 26);
    const auto lr5 = make(pts9, false, SubdivisionRule::lane_riesenfeld(5)).limit_points();
    REQUIRE(lr5.size() == 9 - 5 + 1 + 2);
    CHECK(lr5.front() == pts9.front());
    CHECK(lr5.back() == pts9.back());
    const TestSpline<glm::dvec2> inner{5, pts9, false};
    for (std::size_t k = 1; k + 1 < lr5.size(); ++k) CHECK(distance(lr5[k], inner.at(double(k - 1))) < 1e-13);
}

// [SECTION] Lane-Riesenfeld against the named rules

TEST_CASE_TEMPLATE("Lane-Riesenfeld degree 2 is Chaikin and degree 3 the cubic rule", P, glm::dvec2, glm::dvec3) {
    const auto pts = random_points<P>(7, 31);
    for (bool closed : {true, false}) {
        CAPTURE(closed);
        const auto lr2 = make(pts, closed, SubdivisionRule::lane_riesenfeld(2)).levels(5).value();
        const auto ch = make(pts, closed, SubdivisionRule::chaikin()).levels(5).value();
        const auto lr3 = make(pts, closed, SubdivisionRule::lane_riesenfeld(3)).levels(5).value();
        const auto cu = make(pts, closed, SubdivisionRule::cubic_bspline()).levels(5).value();
        for (std::size_t k = 0; k <= 5; ++k) {
            CAPTURE(k);
            check_same(lr2[k].points, ch[k].points, 1e-14);
            CHECK(lr2[k].is_edge_point == ch[k].is_edge_point);
            check_same(lr3[k].points, cu[k].points, 1e-14);
            CHECK(lr3[k].is_edge_point == cu[k].is_edge_point);
        }
    }
}

TEST_CASE("Lane-Riesenfeld degree 1 inserts edge midpoints") {
    const auto pts = random_points<glm::dvec2>(5, 32);
    for (bool closed : {true, false}) {
        const auto out = make(pts, closed, SubdivisionRule::lane_riesenfeld(1)).refined(1).value();
        const std::size_t m = pts.size();
        REQUIRE(out.size() == (closed ? 2 * m : 2 * m - 1));
        for (std::size_t i = 0; i < m; ++i) CHECK(out[2 * i] == pts[i]);
        for (std::size_t i = 0; 2 * i + 1 < out.size(); ++i) {
            CHECK(distance(out[2 * i + 1], 0.5 * (pts[i] + pts[(i + 1) % m])) < 1e-15);
        }
    }
}

// [SECTION] One level of each rule, written out here

TEST_CASE("one level of Chaikin and the cubic rule matches their masks, with flags") {
    const auto pts = random_points<glm::dvec2>(5, 41);
    const std::size_t m = pts.size();
    const auto ch = make(pts, true, SubdivisionRule::chaikin()).levels(1).value();
    CHECK(ch[0].is_edge_point == std::vector<bool>(m, false));
    REQUIRE(ch[1].points.size() == 2 * m);
    CHECK(ch[1].is_edge_point == std::vector<bool>(2 * m, true));
    for (std::size_t i = 0; i < m; ++i) {
        const auto& a = pts[i];
        const auto& b = pts[(i + 1) % m];
        CHECK(distance(ch[1].points[2 * i], 0.75 * a + 0.25 * b) < 1e-15);
        CHECK(distance(ch[1].points[2 * i + 1], 0.25 * a + 0.75 * b) < 1e-15);
    }
    const auto open_ch = make(pts, false, SubdivisionRule::chaikin()).levels(1).value()[1];
    REQUIRE(open_ch.points.size() == 2 * m);
    CHECK(open_ch.points.front() == pts.front());
    CHECK(open_ch.points.back() == pts.back());
    CHECK_FALSE(open_ch.is_edge_point.front());
    CHECK_FALSE(open_ch.is_edge_point.back());
    CHECK(std::count(open_ch.is_edge_point.begin(), open_ch.is_edge_point.end(), true) == long(2 * m - 2));

    for (bool closed : {true, false}) {
        const auto cu = make(pts, closed, SubdivisionRule::cubic_bspline()).levels(1).value()[1];
        REQUIRE(cu.points.size() == (closed ? 2 * m : 2 * m - 1));
        for (std::size_t j = 0; j < cu.points.size(); ++j) {
            const std::size_t i = j / 2;
            CHECK(cu.is_edge_point[j] == (j % 2 == 1));
            if (j % 2 == 1) {
                CHECK(distance(cu.points[j], 0.5 * (pts[i] + pts[(i + 1) % m])) < 1e-15);
            } else if (!closed && (i == 0 || i == m - 1)) {
                CHECK(cu.points[j] == pts[i]);
            } else {
                const auto v = (pts[(i + m - 1) % m] + 6.0 * pts[i] + pts[(i + 1) % m]) / 8.0;
                CHECK(distance(cu.points[j], v) < 1e-15);
            }
        }
    }
}

TEST_CASE("Lane-Riesenfeld flags: odd degrees keep vertex points, even ones have none") {
    const auto pts = random_points<glm::dvec2>(8, 42);
    for (int d = 1; d <= 7; ++d) {
        CAPTURE(d);
        const auto closed = make(pts, true, SubdivisionRule::lane_riesenfeld(d)).levels(1).value()[1];
        for (std::size_t j = 0; j < closed.points.size(); ++j) {
            CHECK(closed.is_edge_point[j] == (d % 2 == 0 || j % 2 == 1));
        }
        const auto open = make(pts, false, SubdivisionRule::lane_riesenfeld(d)).levels(1).value()[1];
        CHECK(open.points.size() == refined_count(SubdivisionRule::lane_riesenfeld(d), false, pts.size()));
        CHECK(open.is_edge_point.size() == open.points.size());
        CHECK(open.points.front() == pts.front());
        CHECK(open.points.back() == pts.back());
        // Open points between the ends equal the closed ones of the same
        // centre, where the closed stencil does not wrap: compare by value.
        std::size_t matched_vertices = 0;
        for (std::size_t j = 1; j + 1 < open.points.size(); ++j) {
            if (open.is_edge_point[j]) continue;
            ++matched_vertices;
            bool found = false;
            for (std::size_t k = 0; k < closed.points.size(); ++k) {
                if (!closed.is_edge_point[k] && distance(closed.points[k], open.points[j]) < 1e-14) found = true;
            }
            CHECK(found);
        }
        CHECK((matched_vertices > 0) == (d % 2 == 1));
    }
}

// [SECTION] The four-point scheme

TEST_CASE_TEMPLATE("four-point is interpolating at every level", P, glm::dvec2, glm::dvec3) {
    const auto pts = random_points<P>(6, 51);
    for (bool closed : {true, false}) {
        const auto lv = make(pts, closed, SubdivisionRule::four_point()).levels(5).value();
        for (std::size_t k = 1; k < lv.size(); ++k) {
            const auto& prev = lv[k - 1].points;
            const auto& cur = lv[k];
            REQUIRE(cur.points.size() == (closed ? 2 * prev.size() : 2 * prev.size() - 1));
            for (std::size_t i = 0; i < prev.size(); ++i) {
                CHECK(cur.points[2 * i] == prev[i]);
                CHECK_FALSE(cur.is_edge_point[2 * i]);
            }
            for (std::size_t j = 1; j < cur.points.size(); j += 2) CHECK(cur.is_edge_point[j]);
        }
    }
}

TEST_CASE("four-point with w = 1/16 reproduces cubics; other tensions use the DLG mask") {
    // Samples of a cubic curve at integers: the interior edge points are its
    // values at the half integers (the 4-point mask is cubic interpolation).
    auto f = [](double x) { return glm::dvec2(0.3 * x * x * x - x * x + 2 * x - 1, -0.2 * x * x * x + x + 4); };
    std::vector<glm::dvec2> pts;
    for (int i = 0; i < 7; ++i) pts.push_back(f(i));
    const auto out = make(pts, false, SubdivisionRule::four_point()).refined(1).value();
    for (std::size_t i = 1; i + 2 < pts.size(); ++i) CHECK(distance(out[2 * i + 1], f(double(i) + 0.5)) < 1e-12);
    // At the ends the phantom reflects the neighbour: p(-1) = 2 p0 - p1.
    const double w = 0.1;
    const auto tense = make(pts, false, SubdivisionRule::four_point(w)).refined(1).value();
    const auto phantom = 2.0 * pts[0] - pts[1];
    CHECK(distance(tense[1], (0.5 + w) * (pts[0] + pts[1]) - w * (phantom + pts[2])) < 1e-12);
    CHECK(distance(tense[5], (0.5 + w) * (pts[2] + pts[3]) - w * (pts[1] + pts[4])) < 1e-12);
    // w = 0 is the polygon: edge points are midpoints.
    const auto flat = make(pts, true, SubdivisionRule::four_point(0.0)).refined(1).value();
    for (std::size_t i = 0; i < pts.size(); ++i) {
        CHECK(distance(flat[2 * i + 1], 0.5 * (pts[i] + pts[(i + 1) % pts.size()])) < 1e-12);
    }
}

// [SECTION] Geometric properties

TEST_CASE("affine invariance for every rule") {
    const auto pts = random_points<glm::dvec2>(8, 61);
    const glm::dmat2 a{1.3, 0.4, -0.7, 0.9};
    const glm::dvec2 shift{2.0, -1.0};
    std::vector<glm::dvec2> moved;
    for (const auto& p : pts) moved.push_back(a * p + shift);
    std::vector<SubdivisionRule> rules(std::begin(kApproximating), std::end(kApproximating));
    rules.push_back(SubdivisionRule::four_point());
    rules.push_back(SubdivisionRule::four_point(0.12));
    for (const auto& rule : rules) {
        for (bool closed : {true, false}) {
            const auto r1 = make(pts, closed, rule).refined(4).value();
            const auto r2 = make(moved, closed, rule).refined(4).value();
            REQUIRE(r1.size() == r2.size());
            for (std::size_t i = 0; i < r1.size(); ++i) CHECK(distance(a * r1[i] + shift, r2[i]) < 1e-12);
        }
    }
}

TEST_CASE("approximating rules stay inside the convex hull; the four-point scheme need not") {
    for (unsigned seed = 1; seed <= 3; ++seed) {
        const auto pts = random_points<glm::dvec2>(8, seed);
        const auto hull = convex_hull(pts);
        for (const auto& rule : kApproximating) {
            for (bool closed : {true, false}) {
                const auto levels = make(pts, closed, rule).levels(5).value();
                for (const auto& level : levels) {
                    for (const auto& p : level.points) CHECK(convex_polygon_contains(hull, p, 1e-12));
                }
            }
        }
    }
    const std::vector<glm::dvec2> square{{0, 0}, {1, 0}, {1, 1}, {0, 1}};
    const auto out = make(square, true, SubdivisionRule::four_point()).refined(1).value();
    CHECK(distance(out[1], glm::dvec2(0.5, -0.125)) < 1e-15);
    CHECK_FALSE(convex_polygon_contains(convex_hull(square), out[1]));
}

TEST_CASE("closed polygons double per level, open ones keep their end points") {
    const auto pts = random_points<glm::dvec3>(5, 71);
    std::vector<SubdivisionRule> rules(std::begin(kApproximating), std::end(kApproximating));
    rules.push_back(SubdivisionRule::four_point());
    for (const auto& rule : rules) {
        const auto closed = make(pts, true, rule).levels(4).value();
        for (std::size_t k = 0; k < closed.size(); ++k) CHECK(closed[k].points.size() == pts.size() << k);
        if (rule.degree >= int(pts.size())) continue;  // open needs degree + 1 points
        const auto open = make(pts, false, rule).levels(4).value();
        for (std::size_t k = 1; k < open.size(); ++k) {
            CHECK(open[k].points.size() == refined_count(rule, false, open[k - 1].points.size()));
            CHECK(open[k].points.front() == pts.front());
            CHECK(open[k].points.back() == pts.back());
        }
    }
    // The counts as documented.
    CHECK(refined_count(SubdivisionRule::chaikin(), false, 5) == 10);
    CHECK(refined_count(SubdivisionRule::cubic_bspline(), false, 5) == 9);
    CHECK(refined_count(SubdivisionRule::lane_riesenfeld(4), false, 5) == 8);
    CHECK(refined_count(SubdivisionRule::lane_riesenfeld(1), false, 5) == 9);
}

TEST_CASE("refine_into writes the same points and reuses its buffers") {
    const auto pts = random_points<glm::dvec2>(1000, 81);
    const auto curve = make(pts, true, SubdivisionRule::cubic_bspline());
    std::vector<glm::dvec2> out, scratch;
    for (int levels : {3, 4}) {
        REQUIRE(curve.refine_into(levels, out, scratch).value() == pts.size() << levels);
        CHECK(out == curve.refined(levels).value());
    }
    const auto* data = out.data();
    const auto* other = scratch.data();
    REQUIRE(curve.refine_into(4, out, scratch).ok());
    CHECK(out.data() == data);
    CHECK(scratch.data() == other);
    REQUIRE(curve.refine_into(0, out, scratch).ok());
    CHECK(out == pts);
}

// refine_into leaves its buffers at their size and fills their fronts, so a
// buffer left long by an earlier call holds stale points past the new level:
// the result must still be exactly the level, for every rule and both kinds of
// polygon, computed step by step by levels() (which starts from empty vectors).
TEST_CASE("refine_into from buffers left longer by other rules gives each rule's own levels") {
    const auto pts = random_points<glm::dvec2>(9, 83);
    const SubdivisionRule rules[] = {SubdivisionRule::chaikin(), SubdivisionRule::cubic_bspline(),
                                     SubdivisionRule::four_point(), SubdivisionRule::lane_riesenfeld(1),
                                     SubdivisionRule::lane_riesenfeld(2), SubdivisionRule::lane_riesenfeld(5)};
    std::vector<glm::dvec2> out, scratch;
    REQUIRE(make(pts, true, SubdivisionRule::cubic_bspline()).refine_into(6, out, scratch).ok());  // long and dirty
    for (bool closed : {true, false})
        for (const SubdivisionRule& rule : rules)
            for (int levels : {1, 2, 3}) {
                CAPTURE(closed);
                CAPTURE(levels);
                CAPTURE(int(rule.scheme));
                const auto curve = make(pts, closed, rule);
                const auto written = curve.refine_into(levels, out, scratch);
                REQUIRE(written.ok());
                CHECK(*written == out.size());
                CHECK(out == curve.levels(levels).value().back().points);
            }
}

// [SECTION] Errors

TEST_CASE("too few points are rejected with the scheme's minimum") {
    const std::vector<glm::dvec2> two{{0, 0}, {1, 0}};
    CHECK(SubdivisionCurve<glm::dvec2>::create({{0, 0}}, false, SubdivisionRule::chaikin()).error() ==
          "need at least 2 points, got 1 (open Chaikin subdivision)");
    CHECK(SubdivisionCurve<glm::dvec2>::create(two, true, SubdivisionRule::cubic_bspline()).error() ==
          "need at least 3 points, got 2 (closed cubic B-spline subdivision)");
    CHECK(SubdivisionCurve<glm::dvec2>::create(two, true, SubdivisionRule::four_point()).error() ==
          "need at least 3 points, got 2 (closed four-point subdivision)");
    CHECK(SubdivisionCurve<glm::dvec2>::create(random_points<glm::dvec2>(4, 1), false,
                                               SubdivisionRule::lane_riesenfeld(4))
              .error() == "need at least 5 points, got 4 (open Lane-Riesenfeld subdivision of degree 4)");
    CHECK(SubdivisionCurve<glm::dvec2>::create({}, false, SubdivisionRule::cubic_bspline()).error() ==
          "need at least 2 points, got 0 (open cubic B-spline subdivision)");
    // The minimum is enough: two points refine to a straight line.
    const auto line = make(two, false, SubdivisionRule::four_point()).refined(3).value();
    for (const auto& p : line) CHECK(std::abs(p.y) < 1e-15);
    CHECK(minimum_points(SubdivisionRule::lane_riesenfeld(3), false) == 4);
    CHECK(minimum_points(SubdivisionRule::lane_riesenfeld(7), true) == 3);
}

TEST_CASE("non-finite points, bad degrees and tensions are rejected") {
    auto pts = random_points<glm::dvec3>(5, 91);
    pts[3].z = std::nan("");
    CHECK(SubdivisionCurve<glm::dvec3>::create(pts, true, SubdivisionRule::chaikin()).error() ==
          "point[3] is not a finite number");
    pts[3].z = HUGE_VAL;
    CHECK_FALSE(SubdivisionCurve<glm::dvec3>::create(pts, false, SubdivisionRule::four_point()).ok());

    const auto ok = random_points<glm::dvec2>(9, 92);
    CHECK(SubdivisionCurve<glm::dvec2>::create(ok, true, SubdivisionRule::lane_riesenfeld(0)).error() ==
          "Lane-Riesenfeld degree must lie in 1..7, got 0");
    CHECK(SubdivisionCurve<glm::dvec2>::create(ok, true, SubdivisionRule::lane_riesenfeld(8)).error() ==
          "Lane-Riesenfeld degree must lie in 1..7, got 8");
    // The degree field is ignored by the other schemes.
    SubdivisionRule chaikin = SubdivisionRule::chaikin();
    chaikin.degree = 99;
    CHECK(SubdivisionCurve<glm::dvec2>::create(ok, true, chaikin).ok());

    for (double w : {-0.01, 0.2, max_four_point_tension, std::nan(""), HUGE_VAL}) {
        const auto r = SubdivisionCurve<glm::dvec2>::create(ok, true, SubdivisionRule::four_point(w));
        CHECK_FALSE(r.ok());
        CHECK(r.error().rfind("four-point tension must lie in [0, (sqrt(5)-1)/8 = 0.154508), got ", 0) == 0);
    }
    CHECK(SubdivisionCurve<glm::dvec2>::create(ok, true, SubdivisionRule::four_point(0.15)).ok());
}

TEST_CASE("level counts out of range and oversized results are refused") {
    const auto curve = make(random_points<glm::dvec2>(5, 93), true, SubdivisionRule::cubic_bspline());
    CHECK(curve.refined(-1).error() == "subdivision levels must lie in 0..12, got -1");
    CHECK(curve.refined(13).error() == "subdivision levels must lie in 0..12, got 13");
    CHECK(curve.levels(13).error() == "subdivision levels must lie in 0..12, got 13");
    std::vector<glm::dvec2> out, scratch;
    CHECK_FALSE(curve.refine_into(-3, out, scratch).ok());
    CHECK(curve.refined(12).value().size() == 5u << 12);
    CHECK(curve.refined(0).value() == curve.polygon());

    // 10^5 points: 8 levels are 25.6 million points, beyond 2^24.
    const auto big = make(random_points<glm::dvec2>(100000, 94), true, SubdivisionRule::cubic_bspline());
    CHECK(big.refined(8).error() ==
          "8 levels would create 25600000 points, more than the limit of 16777216 (2^24)");
    // 2^14 points, 10 levels: the last level fits exactly, all levels together do not.
    const auto edge = make(random_points<glm::dvec2>(std::size_t(1) << 14, 95), true, SubdivisionRule::chaikin());
    CHECK(edge.levels(10).error() ==
          "10 levels would create 33538048 points in all, more than the limit of 16777216 (2^24)");
}

TEST_CASE("limit sampling errors") {
    const auto pts = random_points<glm::dvec2>(6, 96);
    const auto cubic = make(pts, true, SubdivisionRule::cubic_bspline());
    CHECK(cubic.sample_limit_curve(0).error() == "samples per span must lie in 1..1024, got 0");
    CHECK(cubic.sample_limit_curve(1025).error() == "samples per span must lie in 1..1024, got 1025");
    CHECK(make(pts, true, SubdivisionRule::four_point()).sample_limit_curve(8).error() ==
          "the limit of closed four-point subdivision has no closed form to sample");
    CHECK(make(pts, false, SubdivisionRule::lane_riesenfeld(4)).sample_limit_curve(8).error() ==
          "the limit of open Lane-Riesenfeld subdivision of degree 4 has no closed form to sample");
    CHECK(make(pts, true, SubdivisionRule::lane_riesenfeld(4)).sample_limit_curve(8).ok());
    // The four-point limit points are the polygon: it interpolates.
    CHECK(make(pts, false, SubdivisionRule::four_point()).limit_points() == pts);
}

TEST_CASE("a curve given up refines to the same points, and level_counts counts what levels() makes") {
    const auto pts = random_points<glm::dvec2>(40, 83);
    for (const SubdivisionRule rule : {SubdivisionRule::chaikin(), SubdivisionRule::cubic_bspline(),
                                       SubdivisionRule::four_point(), SubdivisionRule::lane_riesenfeld(1),
                                       SubdivisionRule::lane_riesenfeld(4), SubdivisionRule::lane_riesenfeld(5)}) {
        for (const bool closed : {false, true}) {
            CAPTURE(closed);
            const auto curve = make(pts, closed, rule);
            for (int levels : {0, 1, 3}) {
                auto given_up = curve;
                CHECK(std::move(given_up).refined(levels).value() == curve.refined(levels).value());
                const auto made = curve.levels(levels).value();
                const auto counts = curve.level_counts(levels).value();
                REQUIRE(counts.size() == made.size());
                for (std::size_t k = 0; k < made.size(); ++k) CHECK(counts[k] == made[k].points.size());
            }
            // The same refusals as the const overloads.
            auto big = curve;
            CHECK(std::move(big).refined(13).error() == curve.refined(13).error());
            CHECK(curve.level_counts(13).error() == curve.levels(13).error());
        }
    }
}

TEST_CASE("a level made in place is the level made in a buffer of its own") {
    using splinelab::detail::refine_in_place;
    using splinelab::detail::refine_once;
    for (const SubdivisionRule rule : {SubdivisionRule::chaikin(), SubdivisionRule::cubic_bspline(),
                                       SubdivisionRule::four_point(), SubdivisionRule::four_point(0.1),
                                       SubdivisionRule::lane_riesenfeld(1), SubdivisionRule::lane_riesenfeld(2),
                                       SubdivisionRule::lane_riesenfeld(3), SubdivisionRule::lane_riesenfeld(6)}) {
        for (const bool closed : {false, true}) {
            for (std::size_t m = minimum_points(rule, closed); m <= 24; ++m) {
                CAPTURE(closed);
                CAPTURE(m);
                const auto pts = random_points<glm::dvec2>(m, static_cast<unsigned>(90 + m));
                std::vector<glm::dvec2> apart;
                const std::size_t n = refine_once(pts.data(), m, closed, rule, apart);
                apart.resize(n);
                std::vector<glm::dvec2> in_place = pts;
                REQUIRE(refine_in_place(in_place, m, closed, rule) == n);
                CHECK(in_place == apart);
            }
        }
    }
}
