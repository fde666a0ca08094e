// Natural cubic spline interpolation: interpolation, C2 measured at the
// joints, each end condition, agreement with a dense solve of the full
// piecewise-polynomial system written here, and exact cubic reproduction.
#include <doctest/doctest.h>

#include <cmath>

#include "math/bezier.hpp"
#include "math/natural_cubic.hpp"
#include "test_helpers.hpp"

using namespace splinelab;
using splinelab::test::Dense;
using splinelab::test::dense_solve;
using splinelab::test::distance;
using splinelab::test::random_points;

namespace {

constexpr EndCondition kAllConditions[] = {EndCondition::Natural, EndCondition::Clamped, EndCondition::Closed,
                                           EndCondition::NotAKnot};

template <class P>
SplineEnds<P> ends_for(EndCondition c) {
    SplineEnds<P> e;
    e.condition = c;
    if (c == EndCondition::Clamped) {
        e.start_tangent = random_points<P>(1, 91)[0];
        e.end_tangent = random_points<P>(1, 92)[0];
    }
    return e;
}

// One-sided limits of the k-th derivative on either side of u.
template <class P>
P derivative_of_order(const HermiteSpline<P>& s, int k, double u) {
    if (k == 0) return s.evaluate(u);
    if (k == 1) return s.derivative(u);
    return s.second_derivative(u);
}

template <class P>
double jump(const HermiteSpline<P>& s, int k, double u) {
    const double e = 1e-9 * (s.domain_end() - s.domain_start());
    return distance(derivative_of_order(s, k, u - e), derivative_of_order(s, k, u + e));
}

// p''' of segment i w.r.t. u: the cubic coefficient of the Hermite form is
// 2 p0 - 2 p1 + m0 + m1 in the local parameter, so p''' = 6 (that) / h^3.
template <class P>
P third_derivative(const HermiteSpline<P>& s, std::size_t i) {
    const auto seg = s.segment(i);
    const double h = s.params()[i + 1] - s.params()[i];
    return 6.0 * (2.0 * seg.p0 - 2.0 * seg.p1 + seg.m0 + seg.m1) / (h * h * h);
}

// ---- The dense reference: every segment as a + b s + c s^2 + d s^3 with
// s = u - u_i, all 4 x segments unknowns in one system, per coordinate,
// solved by the dense elimination in test_helpers.hpp.

// Row of the k-th derivative of segment i at local offset s.
std::vector<double> derivative_row(std::size_t unknowns, std::size_t i, int k, double s) {
    std::vector<double> row(unknowns, 0.0);
    const double powers[4][4] = {{1, s, s * s, s * s * s}, {0, 1, 2 * s, 3 * s * s}, {0, 0, 2, 6 * s}, {0, 0, 0, 6}};
    for (std::size_t j = 0; j < 4; ++j) row[4 * i + j] = powers[k][j];
    return row;
}

// Coefficients (a, b, c, d) per segment, for one coordinate.
std::vector<double> dense_spline_coefficients(const std::vector<double>& y, const std::vector<double>& u,
                                              EndCondition c, double t_start, double t_end) {
    const bool closed = c == EndCondition::Closed;
    const std::size_t n = y.size();
    const std::size_t segs = closed ? n : n - 1;
    const std::size_t m = 4 * segs;
    Dense a;
    std::vector<double> r;
    const auto add = [&](std::vector<double> row, double value) {
        a.push_back(std::move(row));
        r.push_back(value);
    };
    const auto minus = [](std::vector<double> x, const std::vector<double>& y2) {
        for (std::size_t j = 0; j < x.size(); ++j) x[j] -= y2[j];
        return x;
    };
    for (std::size_t i = 0; i < segs; ++i) {
        const double h = u[i + 1] - u[i];
        add(derivative_row(m, i, 0, 0.0), y[i]);
        add(derivative_row(m, i, 0, h), y[(i + 1) % n]);
    }
    for (std::size_t j = closed ? 0 : 1; j < segs; ++j) {  // joint at the start of segment j
        const std::size_t left = j == 0 ? segs - 1 : j - 1;
        const double h = u[left + 1] - u[left];
        for (int k = 1; k <= 2; ++k) add(minus(derivative_row(m, left, k, h), derivative_row(m, j, k, 0.0)), 0.0);
    }
    const double h_last = u[segs] - u[segs - 1];
    if (c == EndCondition::Natural) {
        add(derivative_row(m, 0, 2, 0.0), 0.0);
        add(derivative_row(m, segs - 1, 2, h_last), 0.0);
    } else if (c == EndCondition::Clamped) {
        add(derivative_row(m, 0, 1, 0.0), t_start);
        add(derivative_row(m, segs - 1, 1, h_last), t_end);
    } else if (c == EndCondition::NotAKnot) {
        add(minus(derivative_row(m, 0, 3, 0.0), derivative_row(m, 1, 3, 0.0)), 0.0);
        add(minus(derivative_row(m, segs - 2, 3, 0.0), derivative_row(m, segs - 1, 3, 0.0)), 0.0);
    }
    REQUIRE(a.size() == m);
    return dense_solve(a, r);
}

}  // namespace

TEST_CASE_TEMPLATE("every end condition interpolates the points at their parameters", P, glm::dvec2, glm::dvec3) {
    const auto pts = random_points<P>(9, 1);
    for (EndCondition c : kAllConditions) {
        for (Parameterization kind : {Parameterization::Uniform, Parameterization::ChordLength}) {
            const auto s = natural_cubic_spline(pts, kind, ends_for<P>(c));
            REQUIRE(s.ok());
            const auto& params = s->params();
            REQUIRE(params.size() == (c == EndCondition::Closed ? pts.size() + 1 : pts.size()));
            for (std::size_t i = 0; i < params.size(); ++i) {
                CHECK(distance(s->evaluate(params[i]), pts[i % pts.size()]) < 1e-13);
            }
        }
    }
}

TEST_CASE("parameters: uniform are 0..n-1, chord length is the polyline length") {
    const std::vector<glm::dvec2> pts{{0, 0}, {3, 4}, {3, 5}};
    const auto uniform = cubic_spline_parameters(pts, Parameterization::Uniform, false).value();
    CHECK(uniform == std::vector<double>{0, 1, 2});
    const auto chord = cubic_spline_parameters(pts, Parameterization::ChordLength, false).value();
    CHECK(chord == std::vector<double>{0, 5, 6});
    const auto closed = cubic_spline_parameters(pts, Parameterization::ChordLength, true).value();
    REQUIRE(closed.size() == 4);
    CHECK(closed[3] == doctest::Approx(6 + std::sqrt(34.0)));
}

TEST_CASE_TEMPLATE("C2 at every interior joint, and across the seam when closed", P, glm::dvec2, glm::dvec3) {
    const auto pts = random_points<P>(8, 2);
    for (EndCondition c : kAllConditions) {
        const auto s = natural_cubic_spline(pts, Parameterization::ChordLength, ends_for<P>(c)).value();
        const auto& u = s.params();
        for (std::size_t i = 1; i + 1 < u.size(); ++i) {
            for (int k = 0; k <= 2; ++k) CHECK(jump(s, k, u[i]) < 1e-6);
        }
        if (c == EndCondition::Closed) {
            CHECK(distance(s.evaluate(u.front()), s.evaluate(u.back())) < 1e-14);
            CHECK(distance(s.derivative(u.front()), s.derivative(u.back())) < 1e-12);
            CHECK(distance(s.second_derivative(u.front()), s.segment(s.segment_count() - 1).second_derivative(1.0) /
                                                               std::pow(u.back() - u[u.size() - 2], 2)) < 1e-10);
        }
    }
    // The measurement is not vacuous: a Hermite spline with arbitrary tangents has jumps in p''.
    const auto arbitrary =
        HermiteSpline<P>::from_tangents(pts, random_points<P>(pts.size(), 3)).value();
    CHECK(jump(arbitrary, 2, 3.0) > 1e-3);
}

TEST_CASE_TEMPLATE("end conditions hold", P, glm::dvec2, glm::dvec3) {
    const auto pts = random_points<P>(7, 4);
    const auto natural = natural_cubic_spline(pts, Parameterization::ChordLength).value();
    CHECK(glm::length(natural.second_derivative(natural.domain_start())) < 1e-12);
    CHECK(glm::length(natural.second_derivative(natural.domain_end())) < 1e-12);

    const auto clamped_ends = ends_for<P>(EndCondition::Clamped);
    const auto clamped = natural_cubic_spline(pts, Parameterization::ChordLength, clamped_ends).value();
    CHECK(distance(clamped.derivative(clamped.domain_start()), clamped_ends.start_tangent) < 1e-13);
    CHECK(distance(clamped.derivative(clamped.domain_end()), clamped_ends.end_tangent) < 1e-13);

    const auto nak = natural_cubic_spline(pts, Parameterization::ChordLength, ends_for<P>(EndCondition::NotAKnot))
                         .value();
    const std::size_t last = nak.segment_count() - 1;
    CHECK(distance(third_derivative(nak, 0), third_derivative(nak, 1)) <
          1e-9 * glm::length(third_derivative(nak, 0)));
    CHECK(distance(third_derivative(nak, last - 1), third_derivative(nak, last)) <
          1e-9 * glm::length(third_derivative(nak, last)));
    // ...and a natural spline does not have that property, so the check can fail.
    CHECK(distance(third_derivative(natural, 0), third_derivative(natural, 1)) > 1e-3);
}

TEST_CASE_TEMPLATE("agrees with a dense solve of the full piecewise system", P, glm::dvec2, glm::dvec3) {
    const auto pts = random_points<P>(9, 5);
    for (EndCondition c : kAllConditions) {
        const auto ends = ends_for<P>(c);
        const auto s = natural_cubic_spline(pts, Parameterization::ChordLength, ends).value();
        const auto& u = s.params();
        for (int axis = 0; axis < P::length(); ++axis) {
            std::vector<double> y;
            for (const P& p : pts) y.push_back(p[axis]);
            const auto coef = dense_spline_coefficients(y, u, c, ends.start_tangent[axis], ends.end_tangent[axis]);
            for (std::size_t i = 0; i + 1 < u.size(); ++i) {
                for (double f : {0.0, 0.3, 0.71, 1.0}) {
                    const double ds = f * (u[i + 1] - u[i]);
                    const double* q = &coef[4 * i];
                    const double value = q[0] + ds * (q[1] + ds * (q[2] + ds * q[3]));
                    const double slope = q[1] + ds * (2 * q[2] + 3 * ds * q[3]);
                    const double uu = u[i] + ds;
                    // Evaluate inside the segment (the knot itself belongs to the next one).
                    const double inside = f == 1.0 ? uu - 1e-12 : uu;
                    CHECK(s.evaluate(inside)[axis] == doctest::Approx(value).epsilon(1e-9).scale(1.0));
                    if (f < 1.0) CHECK(s.derivative(uu)[axis] == doctest::Approx(slope).epsilon(1e-9).scale(1.0));
                }
            }
        }
    }
}

TEST_CASE("a cubic polynomial is reproduced by not-a-knot and by exactly clamped splines") {
    // q(u) = A + B u + C u^2 + D u^3 at non-uniform explicit parameters.
    const glm::dvec3 A{1, -2, 0.5}, B{0.3, 1, -1}, C{-0.7, 0.2, 0.4}, D{0.25, -0.1, 0.05};
    const auto q = [&](double u) { return A + u * (B + u * (C + u * D)); };
    const auto dq = [&](double u) { return B + u * (2.0 * C + 3.0 * u * D); };
    const std::vector<double> u{-1.0, -0.2, 0.1, 1.3, 1.5, 2.6, 4.0};
    std::vector<glm::dvec3> pts;
    for (double x : u) pts.push_back(q(x));

    SplineEnds<glm::dvec3> nak;
    nak.condition = EndCondition::NotAKnot;
    SplineEnds<glm::dvec3> clamped{EndCondition::Clamped, dq(u.front()), dq(u.back())};
    for (const auto& ends : {nak, clamped}) {
        const auto s = natural_cubic_spline(pts, u, ends).value();
        for (double x = -1.0; x <= 4.0; x += 0.037) {
            CHECK(distance(s.evaluate(x), q(x)) < 1e-12);
            CHECK(distance(s.derivative(x), dq(x)) < 1e-11);
        }
    }
    // With only four points not-a-knot is the single interpolating cubic.
    const std::vector<double> u4{0.0, 0.4, 1.9, 2.0};
    std::vector<glm::dvec3> pts4;
    for (double x : u4) pts4.push_back(q(x));
    const auto s4 = natural_cubic_spline(pts4, u4, nak).value();
    for (double x = 0.0; x <= 2.0; x += 0.05) CHECK(distance(s4.evaluate(x), q(x)) < 1e-12);
    // The natural spline does not reproduce it (q'' != 0 at the ends)...
    const auto natural = natural_cubic_spline(pts, u).value();
    CHECK(distance(natural.evaluate(0.5), q(0.5)) > 1e-4);
    // ...but it does reproduce a straight line traversed at constant speed.
    const std::vector<glm::dvec3> line{A, A + B, A + 2.0 * B, A + 3.0 * B};
    const auto s_line = natural_cubic_spline(line, Parameterization::Uniform).value();
    for (double x = 0.0; x <= 3.0; x += 0.1) CHECK(distance(s_line.evaluate(x), A + x * B) < 1e-13);
}

TEST_CASE("a closed spline through points on a circle stays close to the circle") {
    std::vector<glm::dvec2> pts;
    const double pi = std::acos(-1.0);
    for (int i = 0; i < 24; ++i) pts.emplace_back(std::cos(2 * pi * i / 24), std::sin(2 * pi * i / 24));
    const auto s = natural_cubic_spline(pts, Parameterization::ChordLength, {EndCondition::Closed}).value();
    // Cubic spline interpolation error is at most (5/384) h^4 max|q''''|, and a
    // unit circle parameterised (nearly) by arc length has |q''''| = 1.
    const double h = s.params()[1];
    for (double u = s.domain_start(); u <= s.domain_end(); u += 0.01) {
        CHECK(std::abs(glm::length(s.evaluate(u)) - 1.0) < 5.0 / 384.0 * std::pow(h, 4));
    }
}

TEST_CASE("Bezier segments reproduce the spline") {
    const auto s = natural_cubic_spline(random_points<glm::dvec2>(6, 8), Parameterization::ChordLength).value();
    const auto segments = s.to_bezier_segments();
    REQUIRE(segments.size() == s.segment_count());
    const auto& u = s.params();
    for (std::size_t i = 0; i < segments.size(); ++i) {
        const auto bez = BezierCurve<glm::dvec2>::from_points({segments[i].begin(), segments[i].end()}).value();
        for (double t : splinelab::test::parameters(9)) {
            const double x = std::min(u[i] + t * (u[i + 1] - u[i]), std::nextafter(u[i + 1], u[i]));
            CHECK(distance(bez.evaluate((x - u[i]) / (u[i + 1] - u[i])), s.evaluate(x)) < 1e-12);
        }
    }
}

TEST_CASE("a large spline is built with the same properties") {
    const std::size_t n = 100000;
    std::vector<glm::dvec2> pts(n);
    for (std::size_t i = 0; i < n; ++i) pts[i] = {double(i) * 0.01, std::sin(double(i) * 0.37)};
    NaturalCubicWorkspace ws;
    const auto u = cubic_spline_parameters(pts, Parameterization::ChordLength, false).value();
    for (int round = 0; round < 2; ++round) {  // the second build reuses the workspace
        const auto s = natural_cubic_spline(pts, u, {}, ws).value();
        for (std::size_t i : {std::size_t(1), n / 3, n - 2}) {
            CHECK(distance(s.evaluate(u[i]), pts[i]) < 1e-12);
            CHECK(jump(s, 2, u[i]) < 1e-3);
        }
    }
}

TEST_CASE("invalid input is rejected with a message") {
    using V = std::vector<glm::dvec2>;
    const V three{{0, 0}, {1, 0}, {2, 1}};
    CHECK(natural_cubic_spline(V{{0, 0}}, Parameterization::Uniform).error() ==
          "need at least 2 points, got 1 (natural end conditions)");
    CHECK(natural_cubic_spline(V{{0, 0}}, Parameterization::Uniform, {EndCondition::Clamped}).error() ==
          "need at least 2 points, got 1 (clamped end conditions)");
    CHECK(natural_cubic_spline(V{{0, 0}, {1, 1}}, Parameterization::Uniform, {EndCondition::Closed}).error() ==
          "need at least 3 points, got 2 (a closed spline)");
    CHECK(natural_cubic_spline(three, Parameterization::Uniform, {EndCondition::NotAKnot}).error() ==
          "need at least 4 points, got 3 (not-a-knot end conditions)");
    CHECK(natural_cubic_spline(V{{0, 0}, {1, std::nan("")}}, Parameterization::Uniform).error() ==
          "point[1] is not a finite number");
    CHECK(natural_cubic_spline(V{{0, 0}, {1, 1}, {1, 1}, {2, 0}}, Parameterization::ChordLength).error() ==
          "point[1] and point[2] coincide, so chord-length parameters give a zero interval");
    // Closed: the closing chord counts too; uniform parameters allow a repeated point.
    CHECK(natural_cubic_spline(V{{0, 0}, {1, 0}, {0, 0}}, Parameterization::ChordLength, {EndCondition::Closed})
              .error() == "point[2] and point[0] coincide, so chord-length parameters give a zero interval");
    CHECK(natural_cubic_spline(V{{0, 0}, {1, 1}, {1, 1}, {2, 0}}, Parameterization::Uniform).ok());

    CHECK(natural_cubic_spline(three, std::vector<double>{0, 1}).error() ==
          "need one parameter per point: 3 points, 2 parameters");
    CHECK(natural_cubic_spline(three, std::vector<double>{0, 1, 2}, {EndCondition::Closed}).error() ==
          "need one parameter per point plus one for the closing seam: 3 points, 3 parameters");
    CHECK(natural_cubic_spline(three, std::vector<double>{0, 1, 1}).error() ==
          "parameters must be strictly increasing: parameter[2] is not greater than parameter[1]");
    CHECK(natural_cubic_spline(three, std::vector<double>{0, 2, 1}).error() ==
          "parameters must be strictly increasing: parameter[2] is not greater than parameter[1]");
    CHECK(natural_cubic_spline(three, std::vector<double>{0, HUGE_VAL, 1}).error() ==
          "parameter[1] is not a finite number");

    SplineEnds<glm::dvec2> bad_start{EndCondition::Clamped, {std::nan(""), 0}, {0, 0}};
    CHECK(natural_cubic_spline(three, Parameterization::Uniform, bad_start).error() ==
          "start tangent is not a finite number");
    SplineEnds<glm::dvec2> bad_end{EndCondition::Clamped, {0, 0}, {0, HUGE_VAL}};
    CHECK(natural_cubic_spline(three, Parameterization::Uniform, bad_end).error() ==
          "end tangent is not a finite number");
    // Non-finite tangents are ignored when the end condition does not use them.
    SplineEnds<glm::dvec2> unused{EndCondition::Natural, {std::nan(""), 0}, {0, 0}};
    CHECK(natural_cubic_spline(three, Parameterization::Uniform, unused).ok());
    CHECK(cubic_spline_parameters(V{}, Parameterization::Uniform, false).error() == "need at least 1 points, got 0");
}
