// Arc length, and reparameterisation by arc length, for any parametric curve.
//
//   s(u) = integral from u0 to u of |p'(v)| dv
//
// The integral has no closed form for polynomial curves (|p'| is a square
// root of a polynomial), so it is computed by adaptive Gauss-Legendre
// quadrature: an 8-point rule on an interval is compared with the same rule on
// its two halves, and intervals that disagree are split further. Where |p'|
// has a kink (the knots of a C1 spline) the adaptive rule would have to split
// many times, so the table below puts breakpoints on the knots.
//
// [SECTION] The curve interface
// Every algorithm here (and curvature, closest point) is a template over a
// curve type C that provides
//     P position(double u) const;     P derivative(double u) const;
//     double domain_start() const;    double domain_end() const;
// and, for curvature, P second_derivative(double u) const. Parameters outside
// [domain_start, domain_end] are clamped; NaN maps to domain_start.
// spline_curve() adapts the spline classes (which name position evaluate());
// function_curve() wraps callables.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <glm/glm.hpp>

#include "i18n/translate.hpp"
#include "result.hpp"

namespace splinelab {

// A view of a spline class with evaluate / derivative / second_derivative /
// domain_start / domain_end. It holds a pointer: it must not outlive the spline.
template <class Spline>
class SplineCurve {
public:
    explicit SplineCurve(const Spline& spline) : spline_(&spline) {}
    auto position(double u) const { return spline_->evaluate(u); }
    auto derivative(double u) const { return spline_->derivative(u); }
    auto second_derivative(double u) const { return spline_->second_derivative(u); }
    double domain_start() const { return spline_->domain_start(); }
    double domain_end() const { return spline_->domain_end(); }

private:
    const Spline* spline_;
};

template <class Spline>
SplineCurve<Spline> spline_curve(const Spline& spline) {
    return SplineCurve<Spline>(spline);
}

// A curve given by callables p(u), p'(u) (and optionally p''(u)) on [start, end].
template <class Position, class Derivative>
struct FunctionCurve {
    Position position_of;
    Derivative derivative_of;
    double start;
    double end;
    auto position(double u) const { return position_of(u); }
    auto derivative(double u) const { return derivative_of(u); }
    double domain_start() const { return start; }
    double domain_end() const { return end; }
};

template <class Position, class Derivative, class SecondDerivative>
struct FunctionCurveWithSecond : FunctionCurve<Position, Derivative> {
    SecondDerivative second_derivative_of;
    auto second_derivative(double u) const { return second_derivative_of(u); }
};

template <class Position, class Derivative>
FunctionCurve<Position, Derivative> function_curve(Position p, Derivative d, double start, double end) {
    return {std::move(p), std::move(d), start, end};
}

template <class Position, class Derivative, class SecondDerivative>
FunctionCurveWithSecond<Position, Derivative, SecondDerivative> function_curve(Position p, Derivative d,
                                                                              SecondDerivative d2, double start,
                                                                              double end) {
    return {{std::move(p), std::move(d), start, end}, std::move(d2)};
}

// u clamped to the curve's domain; NaN maps to domain_start.
template <class Curve>
double clamp_to_domain(const Curve& curve, double u) {
    const double lo = curve.domain_start(), hi = curve.domain_end();
    if (!(u > lo)) return lo;
    return u < hi ? u : hi;
}

// [SECTION] Quadrature

namespace detail {

// 8-point Gauss-Legendre nodes (positive half) and weights on [-1, 1].
constexpr std::array<double, 4> kGaussNodes{0.1834346424956498, 0.5255324099163290, 0.7966664774136267,
                                            0.9602898564975363};
constexpr std::array<double, 4> kGaussWeights{0.3626837833783620, 0.3137066458778873, 0.2223810344533745,
                                              0.1012285362903763};

template <class Curve>
double gauss_legendre_speed(const Curve& curve, double a, double b) {
    const double mid = 0.5 * (a + b), half = 0.5 * (b - a);
    double sum = 0.0;
    for (std::size_t k = 0; k < kGaussNodes.size(); ++k) {
        const double x = half * kGaussNodes[k];
        sum += kGaussWeights[k] * (glm::length(curve.derivative(mid - x)) + glm::length(curve.derivative(mid + x)));
    }
    return half * sum;
}

}  // namespace detail

// The length of the curve between parameters a and b (clamped to the domain),
// to a relative accuracy of about `tolerance` (at most 2^14 splits, so noisy
// derivatives cost a bounded time). Negative when b < a. No heap
// allocation: the pending intervals live on a fixed-size stack.
template <class Curve>
double arc_length(const Curve& curve, double a, double b, double tolerance = 1e-12) {
    a = clamp_to_domain(curve, a);
    b = clamp_to_domain(curve, b);
    if (b < a) return -arc_length(curve, b, a, tolerance);
    if (!(b > a)) return 0.0;
    struct Pending {
        double a, b, whole, tolerance;
        int depth;
    };
    constexpr int kMaxDepth = 40;
    // Splits in all: noisy derivatives (finite differences, rounding at huge
    // scales) may never meet a halved tolerance, and without a budget the
    // depth limit alone would allow 2^40 intervals.
    constexpr int kMaxSplits = 1 << 14;
    int splits = 0;
    std::array<Pending, kMaxDepth + 2> stack;
    std::size_t top = 0;
    const double whole = detail::gauss_legendre_speed(curve, a, b);
    const double tol = std::max(tolerance, 1e-15) * std::max(std::abs(whole), 1e-300);
    stack[top++] = {a, b, whole, tol, 0};
    double total = 0.0;
    while (top > 0) {
        const Pending p = stack[--top];
        const double mid = 0.5 * (p.a + p.b);
        const double left = detail::gauss_legendre_speed(curve, p.a, mid);
        const double right = detail::gauss_legendre_speed(curve, mid, p.b);
        if (std::abs(left + right - p.whole) <= p.tolerance || p.depth >= kMaxDepth || splits >= kMaxSplits ||
            !(mid > p.a && mid < p.b)) {
            total += left + right;
            continue;
        }
        ++splits;
        // Depth first: at most one pending interval per level, so the stack cannot overflow.
        stack[top++] = {mid, p.b, right, 0.5 * p.tolerance, p.depth + 1};
        stack[top++] = {p.a, mid, left, 0.5 * p.tolerance, p.depth + 1};
    }
    return total;
}

// The whole curve.
template <class Curve>
double arc_length(const Curve& curve, double tolerance = 1e-12) {
    return arc_length(curve, curve.domain_start(), curve.domain_end(), tolerance);
}

// [SECTION] Arc-length table and reparameterisation

// Cumulative length at breakpoints u_0 < ... < u_m covering the domain. The
// table answers s(u) and u(s) together with the curve it was built from
// (which the member templates take again, as the table stores no curve):
// the table locates the piece, quadrature / Newton on s(u) - s = 0 finish
// inside it, so results are exact to the quadrature tolerance, not
// interpolated.
class ArcLengthTable {
public:
    // Breakpoints at `pieces` equal parameter steps. Needs pieces >= 1.
    template <class Curve>
    static Result<ArcLengthTable> build(const Curve& curve, int pieces = 64, double tolerance = 1e-12);
    // Breakpoints at the knots of a piecewise curve (strictly increasing, the
    // first and last being the domain ends), each knot interval split into
    // `subdivisions` equal pieces so |p'| is smooth on every piece.
    template <class Curve>
    static Result<ArcLengthTable> build(const Curve& curve, const std::vector<double>& knots, int subdivisions = 4,
                                        double tolerance = 1e-12);

    const std::vector<double>& breakpoints() const { return breakpoints_; }
    const std::vector<double>& cumulative_lengths() const { return lengths_; }
    double total_length() const { return lengths_.back(); }

    // s(u), u clamped to the domain.
    template <class Curve>
    double length_at(const Curve& curve, double u) const;
    // u(s): the parameter at distance s from the start, s clamped to
    // [0, total_length()]; NaN maps to 0.
    template <class Curve>
    double parameter_at(const Curve& curve, double s) const;

private:
    ArcLengthTable(std::vector<double> breakpoints, std::vector<double> lengths, double tolerance)
        : breakpoints_(std::move(breakpoints)), lengths_(std::move(lengths)), tolerance_(tolerance) {}
    template <class Curve>
    static ArcLengthTable from_breakpoints(const Curve& curve, std::vector<double> breakpoints, double tolerance);
    std::size_t piece_of_parameter(double u) const;
    std::size_t piece_of_length(double s) const;
    double clamp_length(double s) const;

    std::vector<double> breakpoints_;
    std::vector<double> lengths_;
    double tolerance_;
};

// Validation shared by the two build() overloads (in arc_length.cpp).
std::optional<Error> check_arc_length_knots(const std::vector<double>& knots, double domain_start, double domain_end,
                                            int subdivisions);

template <class Curve>
ArcLengthTable ArcLengthTable::from_breakpoints(const Curve& curve, std::vector<double> breakpoints,
                                                double tolerance) {
    std::vector<double> lengths(breakpoints.size(), 0.0);
    for (std::size_t i = 1; i < breakpoints.size(); ++i) {
        lengths[i] = lengths[i - 1] + arc_length(curve, breakpoints[i - 1], breakpoints[i], tolerance);
    }
    return ArcLengthTable(std::move(breakpoints), std::move(lengths), tolerance);
}

template <class Curve>
Result<ArcLengthTable> ArcLengthTable::build(const Curve& curve, int pieces, double tolerance) {
    if (pieces < 1)
        return make_error(ErrorCode::invalid, {}, N_("need at least {count} arc-length piece, got {got}"),
                          {{"count", "1"}, {"got", std::to_string(pieces)}});
    return build(curve, std::vector<double>{curve.domain_start(), curve.domain_end()}, pieces, tolerance);
}

template <class Curve>
Result<ArcLengthTable> ArcLengthTable::build(const Curve& curve, const std::vector<double>& knots, int subdivisions,
                                             double tolerance) {
    if (auto e = check_arc_length_knots(knots, curve.domain_start(), curve.domain_end(), subdivisions)) return *e;
    std::vector<double> breakpoints;
    breakpoints.reserve((knots.size() - 1) * static_cast<std::size_t>(subdivisions) + 1);
    for (std::size_t i = 0; i + 1 < knots.size(); ++i) {
        for (int k = 0; k < subdivisions; ++k) {
            breakpoints.push_back(knots[i] + (knots[i + 1] - knots[i]) * double(k) / double(subdivisions));
        }
    }
    breakpoints.push_back(knots.back());
    return from_breakpoints(curve, std::move(breakpoints), tolerance);
}

template <class Curve>
double ArcLengthTable::length_at(const Curve& curve, double u) const {
    u = clamp_to_domain(curve, u);
    const std::size_t i = piece_of_parameter(u);
    return lengths_[i] + arc_length(curve, breakpoints_[i], u, tolerance_);
}

template <class Curve>
double ArcLengthTable::parameter_at(const Curve& curve, double s) const {
    s = clamp_length(s);
    const std::size_t i = piece_of_length(s);
    double lo = breakpoints_[i], hi = breakpoints_[i + 1];
    const double s0 = lengths_[i], piece = lengths_[i + 1] - lengths_[i];
    if (!(piece > 0.0)) return lo;  // a stationary piece: every u in it has this length
    // Newton on f(u) = s(u) - s with f' = |p'(u)|, safeguarded by bisection
    // inside the bracket [lo, hi] where f changes sign.
    double u = lo + (hi - lo) * (s - s0) / piece;
    const double goal = std::max(1e-14, tolerance_) * std::max(total_length(), 1e-300);
    for (int iteration = 0; iteration < 60; ++iteration) {
        const double f = s0 + arc_length(curve, breakpoints_[i], u, tolerance_) - s;
        if (std::abs(f) <= goal) break;
        if (f > 0.0) {
            hi = u;
        } else {
            lo = u;
        }
        const double speed = glm::length(curve.derivative(u));
        const double newton = speed > 0.0 ? u - f / speed : lo - 1.0;
        u = (newton > lo && newton < hi) ? newton : 0.5 * (lo + hi);
        if (!(hi > lo)) break;
    }
    return u;
}

// The point at arc-length distance d from the start (d clamped to the length).
template <class Curve>
auto point_at_distance(const Curve& curve, const ArcLengthTable& table, double d) {
    return curve.position(table.parameter_at(curve, d));
}

// `count` parameters with equal arc length between neighbours, first and last
// at the domain ends. count < 2 gives {} or {domain_start}.
template <class Curve>
std::vector<double> evenly_spaced_parameters(const Curve& curve, const ArcLengthTable& table, std::size_t count) {
    std::vector<double> us;
    if (count == 0) return us;
    us.reserve(count);
    if (count == 1) {
        us.push_back(curve.domain_start());
        return us;
    }
    for (std::size_t k = 0; k < count; ++k) {
        us.push_back(table.parameter_at(curve, table.total_length() * double(k) / double(count - 1)));
    }
    return us;
}

template <class Curve>
auto evenly_spaced_points(const Curve& curve, const ArcLengthTable& table, std::size_t count) {
    std::vector<decltype(curve.position(0.0))> points;
    points.reserve(count);
    for (double u : evenly_spaced_parameters(curve, table, count)) points.push_back(curve.position(u));
    return points;
}

}  // namespace splinelab
