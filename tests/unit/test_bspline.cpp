// B-splines: the Cox-de Boor basis against its recursive definition, de Boor
// against the basis sum, derivatives against finite differences, knot
// insertion and Bezier decomposition against direct evaluation, the uniform
// cubic matrix form, continuity at multiple knots, convex hull, affine
// invariance, closed and interpolating curves, and every error path.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "math/bspline.hpp"
#include "math/bspline_basis.hpp"
#include "math/bspline_interpolation.hpp"
#include "math/bspline_refine.hpp"
#include "test_helpers.hpp"

using namespace splinelab;
using splinelab::test::distance;
using splinelab::test::random_points;

namespace {

// The Cox-de Boor recursion exactly as defined, with 0/0 := 0 and half-open
// support intervals: the oracle for the triangle implementation.
double basis_by_definition(const std::vector<double>& t, std::size_t i, int p, double u) {
    if (p == 0) return (t[i] <= u && u < t[i + 1]) ? 1.0 : 0.0;
    const auto q = static_cast<std::size_t>(p);
    double value = 0.0;
    if (t[i + q] > t[i]) value += (u - t[i]) / (t[i + q] - t[i]) * basis_by_definition(t, i, p - 1, u);
    if (t[i + q + 1] > t[i + 1])
        value += (t[i + q + 1] - u) / (t[i + q + 1] - t[i + 1]) * basis_by_definition(t, i + 1, p - 1, u);
    return value;
}

// Clamped knots with random interior knots, some repeated (multiplicity <= p).
std::vector<double> random_clamped_knots(int p, std::size_t n, unsigned seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> uni(0.0, 1.0);
    const auto pu = static_cast<std::size_t>(p);
    std::vector<double> interior;
    while (interior.size() < n - pu - 1) {
        const double v = uni(rng);
        const std::size_t copies = std::min<std::size_t>(n - pu - 1 - interior.size(), 1 + rng() % pu);
        for (std::size_t c = 0; c < copies; ++c) interior.push_back(v);
    }
    std::sort(interior.begin(), interior.end());
    std::vector<double> t(pu + 1, 0.0);
    t.insert(t.end(), interior.begin(), interior.end());
    t.insert(t.end(), pu + 1, 1.0);
    return t;
}

// Several knot vectors of each kind for degree p and n control points.
std::vector<KnotVector> knot_vectors(int p, std::size_t n) {
    std::vector<KnotVector> all{KnotVector::uniform(p, n).value(), KnotVector::open_uniform(p, n).value()};
    for (unsigned seed = 1; seed <= 3; ++seed) {
        auto kv = KnotVector::from_values(random_clamped_knots(p, n, seed * 17 + unsigned(p)), p, n);
        if (kv) all.push_back(std::move(kv).value());
    }
    return all;
}

std::vector<double> samples(double a, double b, int count) {
    std::vector<double> us;
    for (int i = 0; i < count; ++i) us.push_back(a + (b - a) * double(i) / double(count - 1));
    return us;
}

template <class P>
BSpline<P> curve_on(const KnotVector& kv, unsigned seed) {
    return BSpline<P>::create(random_points<P>(kv.control_count(), seed), kv).value();
}

}  // namespace

// [SECTION] basis functions

TEST_CASE("Cox-de Boor basis: partition of unity, non-negativity, the recursive definition") {
    for (int p = 1; p <= kMaxDegree; ++p) {
        for (const KnotVector& kv : knot_vectors(p, std::size_t(p) + 6)) {
            const std::size_t n = kv.control_count();
            for (double u : samples(kv.domain_begin(), kv.domain_end(), 57)) {
                const std::vector<double> all = all_basis_values(kv, u);
                REQUIRE(all.size() == n);
                double sum = 0.0;
                for (std::size_t i = 0; i < n; ++i) {
                    CHECK(all[i] >= 0.0);
                    sum += all[i];
                    // The definition is right-open, so it is 0 at the very end.
                    if (u < kv.domain_end())
                        CHECK(all[i] == doctest::Approx(basis_by_definition(kv.values(), i, p, u)).epsilon(1e-12));
                }
                CHECK(sum == doctest::Approx(1.0).epsilon(1e-13));
            }
        }
    }
}

TEST_CASE("basis functions have local support") {
    for (int p = 1; p <= kMaxDegree; ++p) {
        for (const KnotVector& kv : knot_vectors(p, std::size_t(p) + 8)) {
            const auto& t = kv.values();
            for (double u : samples(kv.domain_begin(), kv.domain_end(), 41)) {
                const std::vector<double> all = all_basis_values(kv, u);
                const std::size_t span = kv.find_span(u);
                for (std::size_t i = 0; i < all.size(); ++i) {
                    // Zero off [t_i, t_(i+p+1)] and outside the span's p+1 functions.
                    if (u < t[i] || u > t[i + std::size_t(p) + 1]) CHECK(all[i] == 0.0);
                    if (i + std::size_t(p) < span || i > span) CHECK(all[i] == 0.0);
                }
            }
        }
    }
}

TEST_CASE("basis derivatives agree with finite differences and sum to zero") {
    const double h = 1e-6;
    for (int p = 1; p <= kMaxDegree; ++p) {
        for (const KnotVector& kv : knot_vectors(p, std::size_t(p) + 5)) {
            for (double u : samples(kv.domain_begin(), kv.domain_end(), 23)) {
                const std::size_t span = kv.find_span(u);
                // Stay off the knots, where one-sided pieces differ.
                if (u - h < kv[span] || u + h >= kv[span + 1]) continue;
                const auto ders = cox_de_boor_basis_derivatives(kv, span, u, kMaxDegree);
                const auto below = cox_de_boor_basis(kv, span, u - h);
                const auto above = cox_de_boor_basis(kv, span, u + h);
                const auto here = cox_de_boor_basis(kv, span, u);
                double sum1 = 0.0;
                for (std::size_t j = 0; j <= std::size_t(p); ++j) {
                    CHECK(ders[0][j] == doctest::Approx(here[j]).epsilon(1e-13));
                    const double fd = (above[j] - below[j]) / (2 * h);
                    CHECK(std::abs(ders[1][j] - fd) < 1e-6 * (1 + std::abs(fd)));
                    // Degree p: the (p+1)-th derivative vanishes (stored up to kMaxDegree).
                    if (p < kMaxDegree) CHECK(ders[std::size_t(p) + 1][j] == 0.0);
                    sum1 += ders[1][j];
                }
                CHECK(std::abs(sum1) < 1e-9);
            }
        }
    }
}

TEST_CASE("second basis derivatives agree with differences of first derivatives") {
    const double h = 1e-6;
    for (int p = 2; p <= kMaxDegree; ++p) {
        const KnotVector kv = KnotVector::from_values(random_clamped_knots(p, std::size_t(p) + 4, 5), p,
                                                      std::size_t(p) + 4).value();
        for (double u : samples(kv.domain_begin(), kv.domain_end(), 19)) {
            const std::size_t span = kv.find_span(u);
            if (u - h < kv[span] || u + h >= kv[span + 1]) continue;
            const auto d = cox_de_boor_basis_derivatives(kv, span, u, 2);
            const auto lo = cox_de_boor_basis_derivatives(kv, span, u - h, 1);
            const auto hi = cox_de_boor_basis_derivatives(kv, span, u + h, 1);
            for (std::size_t j = 0; j <= std::size_t(p); ++j) {
                const double fd = (hi[1][j] - lo[1][j]) / (2 * h);
                CHECK(std::abs(d[2][j] - fd) < 1e-5 * (1 + std::abs(fd)));
            }
        }
    }
}

// [SECTION] evaluation

TEST_CASE_TEMPLATE("de Boor agrees with the sum of basis values times control points", P, glm::dvec2, glm::dvec3) {
    for (int p = 1; p <= kMaxDegree; ++p) {
        for (const KnotVector& kv : knot_vectors(p, std::size_t(p) + 7)) {
            const auto curve = curve_on<P>(kv, unsigned(p));
            for (double u : samples(kv.domain_begin(), kv.domain_end(), 61)) {
                CHECK(distance(curve.evaluate(u), curve.evaluate_basis_sum(u)) < 1e-13);
            }
        }
    }
}

TEST_CASE("de Boor triangle: levels shrink by one and end in C(u)") {
    const auto kv = KnotVector::open_uniform(4, 9).value();
    const auto curve = curve_on<glm::dvec2>(kv, 3);
    for (double u : {0.0, 0.31, 0.6, 1.0}) {
        const auto tri = curve.de_boor_triangle(u);
        REQUIRE(tri.levels.size() == 5);
        CHECK(tri.span == kv.find_span(u));
        for (std::size_t r = 0; r < tri.levels.size(); ++r) CHECK(tri.levels[r].size() == 5 - r);
        for (std::size_t j = 0; j < 5; ++j) CHECK(tri.levels[0][j] == curve.control()[tri.span - 4 + j]);
        CHECK(distance(tri.levels.back()[0], curve.evaluate(u)) < 1e-15);
        // Every level-r point lies on the segment between its two parents.
        for (std::size_t r = 1; r < tri.levels.size(); ++r) {
            for (std::size_t j = 0; j < tri.levels[r].size(); ++j) {
                const glm::dvec2 a = tri.levels[r - 1][j], b = tri.levels[r - 1][j + 1], q = tri.levels[r][j];
                CHECK(std::abs(distance(a, q) + distance(q, b) - distance(a, b)) < 1e-12);
            }
        }
    }
}

TEST_CASE("evaluation clamps the parameter into the domain and survives NaN") {
    const auto curve = BSpline<glm::dvec2>::uniform(random_points<glm::dvec2>(6, 2), 3).value();
    CHECK(curve.domain_begin() == 0.0);
    CHECK(curve.domain_end() == 3.0);
    CHECK(distance(curve.evaluate(-10.0), curve.evaluate(0.0)) == 0.0);
    CHECK(distance(curve.evaluate(10.0), curve.evaluate(3.0)) == 0.0);
    CHECK(distance(curve.evaluate(std::nan("")), curve.evaluate(0.0)) == 0.0);
    CHECK(distance(curve.tangent(std::nan("")), curve.tangent(0.0)) == 0.0);
}

TEST_CASE_TEMPLATE("open uniform curves interpolate their end points with tangents along the end legs", P,
                   glm::dvec2, glm::dvec3) {
    for (int p = 1; p <= kMaxDegree; ++p) {
        const auto pts = random_points<P>(std::size_t(p) + 4, unsigned(p) + 40);
        const auto curve = BSpline<P>::open_uniform(pts, p).value();
        CHECK(distance(curve.evaluate(0.0), pts.front()) < 1e-15);
        CHECK(distance(curve.evaluate(1.0), pts.back()) < 1e-14);
        // C'(0) = p / t_(p+1) (P_1 - P_0) for clamped knots.
        const double t1 = curve.knots()[std::size_t(p) + 1];
        CHECK(distance(curve.tangent(0.0), double(p) / t1 * (pts[1] - pts[0])) < 1e-12);
    }
}

// [SECTION] derivatives

TEST_CASE_TEMPLATE("derivatives agree with central finite differences", P, glm::dvec2, glm::dvec3) {
    const double h = 1e-6;
    for (int p = 1; p <= kMaxDegree; ++p) {
        for (const KnotVector& kv : knot_vectors(p, std::size_t(p) + 6)) {
            const auto curve = curve_on<P>(kv, unsigned(p) + 7);
            for (double u : samples(kv.domain_begin(), kv.domain_end(), 29)) {
                const std::size_t span = kv.find_span(u);
                if (u - h < kv[span] || u + h >= kv[span + 1]) continue;
                const P fd1 = (curve.evaluate(u + h) - curve.evaluate(u - h)) / (2 * h);
                CHECK(distance(curve.derivative_at(u, 1), fd1) < 1e-6 * (1 + glm::length(fd1)));
                if (p >= 2) {
                    const P fd2 = (curve.derivative_at(u + h, 1) - curve.derivative_at(u - h, 1)) / (2 * h);
                    CHECK(distance(curve.derivative_at(u, 2), fd2) < 1e-5 * (1 + glm::length(fd2)));
                }
                CHECK(glm::length(curve.derivative_at(u, p + 1)) == 0.0);
                CHECK(distance(curve.derivative_at(u, 0), curve.evaluate(u)) < 1e-15);
            }
        }
    }
}

TEST_CASE_TEMPLATE("the derivative curve has degree p-1 and matches derivative_at", P, glm::dvec2, glm::dvec3) {
    for (int p = 1; p <= kMaxDegree; ++p) {
        for (const KnotVector& kv : knot_vectors(p, std::size_t(p) + 5)) {
            const auto curve = curve_on<P>(kv, unsigned(p) + 11);
            const auto d1 = curve.derivative();
            CHECK(d1.degree() == p - 1);
            CHECK(d1.control().size() == curve.control().size() - 1);
            CHECK(d1.domain_begin() == curve.domain_begin());
            CHECK(d1.domain_end() == curve.domain_end());
            for (double u : samples(kv.domain_begin(), kv.domain_end(), 31)) {
                const double scale = 1 + glm::length(curve.derivative_at(u, 1));
                CHECK(distance(d1.evaluate(u), curve.derivative_at(u, 1)) < 1e-11 * scale);
                if (p >= 2) {
                    const double scale2 = 1 + glm::length(curve.derivative_at(u, 2));
                    CHECK(distance(d1.derivative().evaluate(u), curve.derivative_at(u, 2)) < 1e-10 * scale2);
                    CHECK(distance(d1.tangent(u), curve.derivative_at(u, 2)) < 1e-10 * scale2);
                }
            }
        }
    }
}

TEST_CASE("derivative of a curve with a break (interior multiplicity p+1) is still valid") {
    // Cubic, the knot 0.5 four times: two separate pieces.
    const std::vector<double> t{0, 0, 0, 0, 0.5, 0.5, 0.5, 0.5, 1, 1, 1, 1};
    const auto curve = BSpline<glm::dvec2>::from_knots(random_points<glm::dvec2>(8, 4), 3, t).value();
    CHECK(distance(curve.evaluate(0.5), curve.control()[4]) < 1e-15);  // right-continuous
    const auto d = curve.derivative();
    CHECK(d.degree() == 2);
    CHECK(d.control().size() == 6);  // the zero-support function was dropped
    for (double u : samples(0.0, 1.0, 41)) {
        CHECK(distance(d.evaluate(u), curve.derivative_at(u, 1)) < 1e-12 * (1 + glm::length(d.evaluate(u))));
    }
}

TEST_CASE("the derivative of a polyline is piecewise constant") {
    const std::vector<glm::dvec2> pts{{0, 0}, {1, 0}, {1, 2}, {4, 2}};
    const auto line = BSpline<glm::dvec2>::uniform(pts, 1).value();
    const auto d = line.derivative();
    CHECK(d.degree() == 0);
    CHECK(distance(d.evaluate(0.5), glm::dvec2(1, 0)) < 1e-15);
    CHECK(distance(d.evaluate(1.5), glm::dvec2(0, 2)) < 1e-15);
    CHECK(distance(d.evaluate(2.5), glm::dvec2(3, 0)) < 1e-15);
    CHECK(distance(d.evaluate(3.0), glm::dvec2(3, 0)) < 1e-15);
    CHECK(distance(line.evaluate(1.5), glm::dvec2(1, 1)) < 1e-15);
}

// [SECTION] knot insertion and Bezier segments

TEST_CASE_TEMPLATE("knot insertion adds one control point per insertion and keeps the curve", P, glm::dvec2,
                   glm::dvec3) {
    std::mt19937 rng(5);
    for (int p = 1; p <= kMaxDegree; ++p) {
        for (const KnotVector& kv : knot_vectors(p, std::size_t(p) + 5)) {
            const auto curve = curve_on<P>(kv, unsigned(p) + 21);
            std::uniform_real_distribution<double> uni(kv.domain_begin(), kv.domain_end());
            std::vector<double> where{uni(rng), uni(rng), kv.domain_begin(), kv.domain_end()};
            for (std::size_t i = std::size_t(p) + 1; i < kv.control_count(); ++i) where.push_back(kv[i]);
            for (double u : where) {
                const int room = p - kv.multiplicity(u);
                for (int times = 1; times <= room; ++times) {
                    const auto refined = insert_knot(curve, u, times);
                    REQUIRE(refined.ok());
                    CHECK(refined->control().size() == curve.control().size() + std::size_t(times));
                    CHECK(refined->knots().multiplicity(u) == kv.multiplicity(u) + times);
                    for (double s : samples(kv.domain_begin(), kv.domain_end(), 23))
                        CHECK(distance(refined->evaluate(s), curve.evaluate(s)) < 1e-13);
                }
            }
        }
    }
}

TEST_CASE("Boehm insertion into a uniform cubic gives the midpoint rule") {
    // Inserting u = 1.5 into the uniform knots blends P_i, P_(i+1) with a_i = (u - t_i) / 3.
    const auto pts = random_points<glm::dvec2>(6, 8);
    const auto curve = BSpline<glm::dvec2>::uniform(pts, 3).value();
    const auto refined = insert_knot(curve, 1.5).value();
    const auto& q = refined.control();
    REQUIRE(q.size() == 7);
    // t_i = i - 3; the affected points are Q_2..Q_4 (k = 4: t_4 = 1 <= 1.5 < t_5 = 2).
    CHECK(q[0] == pts[0]);
    CHECK(q[1] == pts[1]);
    CHECK(distance(q[2], (1 - 2.5 / 3) * pts[1] + 2.5 / 3 * pts[2]) < 1e-15);
    CHECK(distance(q[3], 0.5 * pts[2] + 0.5 * pts[3]) < 1e-15);
    CHECK(distance(q[4], (1 - 0.5 / 3) * pts[3] + 0.5 / 3 * pts[4]) < 1e-15);
    CHECK(q[5] == pts[4]);
    CHECK(q[6] == pts[5]);
}

TEST_CASE_TEMPLATE("Bezier segments reproduce the curve piece by piece", P, glm::dvec2, glm::dvec3) {
    for (int p = 1; p <= kMaxDegree; ++p) {
        for (const KnotVector& kv : knot_vectors(p, std::size_t(p) + 6)) {
            const auto curve = curve_on<P>(kv, unsigned(p) + 31);
            const auto pieces = to_bezier_segments(curve);
            CHECK(pieces.size() == kv.interior_breakpoints().size() + 1);
            CHECK(pieces.front().begin == kv.domain_begin());
            CHECK(pieces.back().end == kv.domain_end());
            for (std::size_t k = 0; k < pieces.size(); ++k) {
                const auto& piece = pieces[k];
                CHECK(piece.curve.degree() == p);
                if (k > 0) CHECK(piece.begin == pieces[k - 1].end);
                for (double s : samples(0.0, 1.0, 13)) {
                    const double u = piece.begin + s * (piece.end - piece.begin);
                    CHECK(distance(piece.curve.evaluate(s), curve.evaluate(u)) < 1e-12);
                }
            }
        }
    }
}

// [SECTION] matrix form, continuity, geometric properties

TEST_CASE_TEMPLATE("uniform cubic matrix form agrees with de Boor on every segment", P, glm::dvec2, glm::dvec3) {
    const auto pts = random_points<P>(9, 12);
    const auto curve = BSpline<P>::uniform(pts, 3).value();
    // Segment i of the uniform cubic is u in [i, i+1], with P_i .. P_(i+3).
    for (std::size_t i = 0; i + 3 < pts.size(); ++i) {
        const std::array<P, 4> g{pts[i], pts[i + 1], pts[i + 2], pts[i + 3]};
        for (double t : samples(0.0, 1.0, 17)) {
            CHECK(distance(evaluate_uniform_cubic_matrix_form(g, t), curve.evaluate(double(i) + t)) < 1e-14);
        }
    }
    // The last row holds C(0) = (P_0 + 4 P_1 + P_2) / 6, so it sums to one.
    const auto m = uniform_cubic_bspline_matrix();
    CHECK(m[3][0] + m[3][1] + m[3][2] + m[3][3] == doctest::Approx(1.0));
}

TEST_CASE("a knot of multiplicity k leaves the curve C^(p-k) there, and no smoother") {
    const double h = 1e-7;
    for (int p = 2; p <= 5; ++p) {
        for (int k = 1; k <= p; ++k) {
            std::vector<double> t(std::size_t(p) + 1, 0.0);
            t.push_back(0.3);
            for (int c = 0; c < k; ++c) t.push_back(0.5);
            t.push_back(0.7);
            t.insert(t.end(), std::size_t(p) + 1, 1.0);
            const std::size_t n = t.size() - std::size_t(p) - 1;
            const auto curve = BSpline<glm::dvec2>::from_knots(random_points<glm::dvec2>(n, unsigned(p * 10 + k)),
                                                               p, t).value();
            for (int order = 0; order <= p - k + 1; ++order) {
                const glm::dvec2 left = curve.derivative_at(0.5 - h, order);
                const glm::dvec2 right = curve.derivative_at(0.5 + h, order);
                const double jump = distance(left, right) / (1 + glm::length(right));
                if (order <= p - k) CHECK(jump < 1e-3);
                else CHECK(jump > 1e-2);
            }
        }
    }
}

TEST_CASE("convex hull: every point lies in the hull of its span's p+1 control points") {
    for (int p = 2; p <= kMaxDegree; ++p) {
        for (const KnotVector& kv : knot_vectors(p, std::size_t(p) + 6)) {
            const auto curve = curve_on<glm::dvec2>(kv, unsigned(p) + 50);
            const auto global = convex_hull(curve.control());
            const auto box = curve.control_bounds();
            for (double u : samples(kv.domain_begin(), kv.domain_end(), 47)) {
                const glm::dvec2 c = curve.evaluate(u);
                const std::size_t span = kv.find_span(u);
                const std::vector<glm::dvec2> local(curve.control().begin() + std::ptrdiff_t(span) - p,
                                                    curve.control().begin() + std::ptrdiff_t(span) + 1);
                CHECK(convex_polygon_contains(convex_hull(local), c, 1e-12));
                CHECK(convex_polygon_contains(global, c, 1e-12));
                CHECK(box.contains(c, 1e-14));
            }
        }
    }
    // Not vacuous: a point far away is outside.
    CHECK_FALSE(convex_polygon_contains(convex_hull(random_points<glm::dvec2>(6, 1)), glm::dvec2(3, 3)));
}

TEST_CASE("affine invariance: transforming control points transforms the curve") {
    const glm::dmat3 a{1.2, 0.3, -0.4, -0.5, 0.9, 0.2, 0.1, 0.7, 1.4};
    const glm::dvec3 shift{0.5, -2.0, 1.0};
    for (int p = 1; p <= kMaxDegree; ++p) {
        const KnotVector kv = knot_vectors(p, std::size_t(p) + 4).back();
        const auto pts = random_points<glm::dvec3>(kv.control_count(), unsigned(p));
        std::vector<glm::dvec3> moved;
        for (const auto& q : pts) moved.push_back(a * q + shift);
        const auto c1 = BSpline<glm::dvec3>::create(pts, kv).value();
        const auto c2 = BSpline<glm::dvec3>::create(moved, kv).value();
        for (double u : samples(kv.domain_begin(), kv.domain_end(), 19))
            CHECK(distance(a * c1.evaluate(u) + shift, c2.evaluate(u)) < 1e-13);
    }
}

// [SECTION] closed and interpolating curves

TEST_CASE_TEMPLATE("closed curves meet themselves with C^(p-1) continuity at the seam", P, glm::dvec2, glm::dvec3) {
    for (int p = 1; p <= kMaxDegree; ++p) {
        for (std::size_t count : {std::size_t(3), std::size_t(p) + 3}) {
            const auto pts = random_points<P>(count, unsigned(p * 7) + unsigned(count));
            const auto curve = BSpline<P>::closed(pts, p).value();
            CHECK(curve.domain_begin() == 0.0);
            CHECK(curve.domain_end() == double(count));
            CHECK(curve.control().size() == count + std::size_t(p));
            for (int order = 0; order < p; ++order) {
                const P start = curve.derivative_at(0.0, order);
                const P end = curve.derivative_at(double(count), order);
                CHECK(distance(start, end) < 1e-11 * (1 + glm::length(start)));
            }
        }
    }
}

TEST_CASE("a closed cubic is C2 at the seam, measured with finite differences") {
    const auto curve = BSpline<glm::dvec2>::closed(random_points<glm::dvec2>(7, 3), 3).value();
    const double h = 1e-4, end = curve.domain_end();
    // One-sided differences on each side of the seam, joined as if periodic.
    const glm::dvec2 c_minus = curve.evaluate(end - h), c0 = curve.evaluate(0.0), c_plus = curve.evaluate(h);
    CHECK(distance(curve.evaluate(end), c0) < 1e-15);
    const glm::dvec2 d1 = (c_plus - c_minus) / (2 * h);
    const glm::dvec2 d2 = (c_plus - 2.0 * c0 + c_minus) / (h * h);
    CHECK(distance(d1, curve.tangent(0.0)) < 1e-6);
    CHECK(distance(d1, curve.tangent(end)) < 1e-6);
    // A jump in the second derivative would show as half its size; the third
    // derivative may jump there, which costs only O(h).
    CHECK(distance(d2, curve.derivative_at(0.0, 2)) < 1e-3);
    CHECK(distance(d2, curve.derivative_at(end, 2)) < 1e-3);
}

TEST_CASE_TEMPLATE("the interpolating cubic B-spline passes through its points with natural ends", P, glm::dvec2,
                   glm::dvec3) {
    for (std::size_t count : {2u, 3u, 4u, 7u, 25u}) {
        const auto pts = random_points<P>(count, unsigned(count));
        const auto curve = interpolate_cubic_bspline(pts);
        REQUIRE(curve.ok());
        CHECK(curve->degree() == 3);
        CHECK(curve->domain_end() == double(count - 1));
        for (std::size_t i = 0; i < count; ++i) CHECK(distance(curve->evaluate(double(i)), pts[i]) < 1e-13);
        CHECK(glm::length(curve->derivative_at(0.0, 2)) < 1e-12);
        CHECK(glm::length(curve->derivative_at(curve->domain_end(), 2)) < 1e-12);
    }
}

TEST_CASE_TEMPLATE("the closed interpolating cubic passes through its points and is C2 at the seam", P, glm::dvec2,
                   glm::dvec3) {
    for (std::size_t count : {3u, 4u, 9u, 30u}) {
        const auto pts = random_points<P>(count, unsigned(count) + 100);
        const auto curve = interpolate_cubic_bspline_closed(pts);
        REQUIRE(curve.ok());
        CHECK(curve->domain_end() == double(count));
        for (std::size_t i = 0; i < count; ++i) CHECK(distance(curve->evaluate(double(i)), pts[i]) < 1e-13);
        CHECK(distance(curve->evaluate(double(count)), pts[0]) < 1e-13);
        for (int order = 1; order <= 2; ++order) {
            CHECK(distance(curve->derivative_at(0.0, order), curve->derivative_at(double(count), order)) < 1e-11);
        }
    }
}

TEST_CASE("coincident points are not degenerate for the uniform interpolating spline") {
    const std::vector<glm::dvec2> same(5, glm::dvec2(2, -1));
    const auto open = interpolate_cubic_bspline(same).value();
    const auto closed = interpolate_cubic_bspline_closed(same).value();
    for (double u : samples(0.0, 4.0, 9)) {
        CHECK(distance(open.evaluate(u), same[0]) < 1e-14);
        CHECK(distance(closed.evaluate(u), same[0]) < 1e-14);
    }
}

// [SECTION] errors

TEST_CASE("invalid B-spline input is rejected with a message naming the problem") {
    using C = BSpline<glm::dvec2>;
    const auto four = random_points<glm::dvec2>(4, 1);
    CHECK(C::uniform(four, 0).error() == "degree must be between 1 and 7, got 0");
    CHECK(C::open_uniform(random_points<glm::dvec2>(10, 1), 8).error() == "degree must be between 1 and 7, got 8");
    CHECK(C::closed(four, -2).error() == "degree must be between 1 and 7, got -2");
    CHECK(C::from_knots(four, 9, {}).error() == "degree must be between 1 and 7, got 9");
    CHECK(C::create(four, KnotVector::uniform(0, 4).value()).error() == "degree must be between 1 and 7, got 0");
    CHECK(C::uniform(random_points<glm::dvec2>(3, 1), 3).error() ==
          "need at least 4 control points, got 3 (degree 3)");
    CHECK(C::open_uniform({}, 1).error() == "need at least 2 control points, got 0 (degree 1)");
    CHECK(C::closed(random_points<glm::dvec2>(2, 1), 2).error() ==
          "need at least 3 control points, got 2 (closed curve)");
    CHECK(C::uniform({{0, 0}, {1, 1}, {HUGE_VAL, 0}}, 2).error() == "control point[2] is not a finite number");
    CHECK(C::closed({{0, 0}, {1, 1}, {0, std::nan("")}}, 2).error() == "control point[2] is not a finite number");
    CHECK(C::from_knots(four, 2, {0, 0, 0, 1, 1, 1}).error() ==
          "knot vector has 6 knots, expected 7 (control points + degree + 1)");
    CHECK(C::from_knots(four, 1, {0, 1, 3, 2, 4, 5}).error() ==
          "knots must be non-decreasing, but knot[3] = 2 < knot[2] = 3");
    CHECK(C::from_knots(four, 1, {0, 1, std::nan(""), 2, 4, 5}).error() == "knot[2] is not a finite number");
    CHECK(C::create(four, KnotVector::uniform(2, 5).value()).error() ==
          "knot vector is for 5 control points, got 4");
}

TEST_CASE("invalid knot insertions are rejected with a message") {
    const auto curve = BSpline<glm::dvec2>::open_uniform(random_points<glm::dvec2>(6, 3), 3).value();
    CHECK(insert_knot(curve, std::nan("")).error() == "knot to insert is not a finite number");
    CHECK(insert_knot(curve, 1.5).error() == "knot to insert lies outside the domain [0, 1]");
    CHECK(insert_knot(curve, 0.5, 0).error() == "knot must be inserted at least once, got 0");
    CHECK(insert_knot(curve, 0.5, 4).error() ==
          "inserting the knot would raise its multiplicity to 4, above the degree 3");
    CHECK(insert_knot(curve, 1.0).error() ==
          "inserting the knot would raise its multiplicity to 5, above the degree 3");
    CHECK(insert_knot(curve, 0.5, 3).ok());
}

TEST_CASE("invalid interpolation input is rejected with a message") {
    CHECK(interpolate_cubic_bspline(std::vector<glm::dvec2>{{1, 1}}).error() ==
          "need at least 2 points, got 1 (interpolating cubic B-spline)");
    CHECK(interpolate_cubic_bspline(std::vector<glm::dvec3>{{1, 1, 1}, {0, std::nan(""), 0}}).error() ==
          "point[1] is not a finite number");
    CHECK(interpolate_cubic_bspline_closed(std::vector<glm::dvec2>{{1, 1}, {2, 2}}).error() ==
          "need at least 3 points, got 2 (closed interpolating cubic B-spline)");
    CHECK(interpolate_cubic_bspline_closed(std::vector<glm::dvec2>{{1, 1}, {2, 2}, {HUGE_VAL, 0}}).error() ==
          "point[2] is not a finite number");
}
