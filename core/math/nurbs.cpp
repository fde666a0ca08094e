#include "nurbs.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "bspline_basis.hpp"
#include "bspline_kernels.hpp"
#include "i18n/translate.hpp"
#include "validate.hpp"

namespace splinelab {

namespace {

constexpr double kPi = 3.14159265358979323846;

template <class P>
using HomogeneousOf = typename NurbsCurve<P>::Homogeneous;

template <class P>
HomogeneousOf<P> lift(const P& p, double w) {
    HomogeneousOf<P> h(0.0);
    for (int i = 0; i < P::length(); ++i) h[i] = w * p[i];
    h[P::length()] = w;
    return h;
}

template <class P>
P cartesian_part(const HomogeneousOf<P>& h) {
    P p(0.0);
    for (int i = 0; i < P::length(); ++i) p[i] = h[i];
    return p;
}

std::optional<Error> check_weights(const std::vector<double>& weights, std::size_t control_count) {
    if (weights.size() != control_count) {
        return make_error(ErrorCode::invalid, {}, N_("got {count} weights for {points} control points"),
                          {{"count", std::to_string(weights.size())}, {"points", std::to_string(control_count)}});
    }
    if (auto e = check_finite(weights, N_("weight[{index}] is not a finite number"))) return e;
    for (std::size_t i = 0; i < weights.size(); ++i) {
        if (!(weights[i] > 0.0)) {
            return make_error(ErrorCode::invalid, {}, N_("weight[{index}] must be positive, got {value}"),
                              {{"index", std::to_string(i)}, {"value", format_number(weights[i])}});
        }
    }
    return std::nullopt;
}

// Squared sine of the angle between the axes, relative: 0 for parallel or zero axes.
template <class P>
std::optional<Error> check_axes(const P& center, const P& axis_u, const P& axis_v) {
    if (!is_finite(center)) return make_error(ErrorCode::invalid, N_("conic center is not a finite number"));
    if (!is_finite(axis_u) || !is_finite(axis_v)) return make_error(ErrorCode::invalid, N_("conic axis is not a finite number"));
    const double uu = glm::dot(axis_u, axis_u), vv = glm::dot(axis_v, axis_v), uv = glm::dot(axis_u, axis_v);
    if (!(uu * vv - uv * uv > 1e-24 * uu * vv) || uu == 0.0 || vv == 0.0) {
        return make_error(ErrorCode::invalid, N_("conic axes are zero or parallel: the conic would be degenerate"));
    }
    return std::nullopt;
}

// The conic arcs of the file comment: `arcs` arcs of equal angle from start
// over sweep. Input already checked.
template <class P>
NurbsCurve<P> conic_arcs(const P& c, const P& axis_u, const P& axis_v, double start, double sweep, int arcs) {
    const double delta = sweep / double(arcs);
    const double w_mid = std::cos(0.5 * delta);
    const auto on = [&](double a, double r) { return c + r * (std::cos(a) * axis_u + std::sin(a) * axis_v); };
    std::vector<P> control{on(start, 1.0)};
    std::vector<double> weights{1.0};
    std::vector<double> knots{0.0, 0.0, 0.0};
    for (int k = 0; k < arcs; ++k) {
        const double a0 = start + double(k) * delta;
        control.push_back(on(a0 + 0.5 * delta, 1.0 / w_mid));
        control.push_back(on(a0 + delta, 1.0));
        weights.push_back(w_mid);
        weights.push_back(1.0);
        const double knot = double(k + 1) / double(arcs);
        knots.push_back(knot);
        knots.push_back(knot);
    }
    knots.push_back(1.0);  // the last pair became 1, 1: clamp with a third
    return NurbsCurve<P>::from_knots(std::move(control), std::move(weights), 2, std::move(knots)).value();
}

}  // namespace

template <class P>
NurbsCurve<P>::NurbsCurve(std::vector<P> control, std::vector<double> weights, KnotVector knots)
    : control_(std::move(control)), weights_(std::move(weights)), knots_(std::move(knots)) {
    homogeneous_.reserve(control_.size());
    for (std::size_t i = 0; i < control_.size(); ++i) homogeneous_.push_back(lift(control_[i], weights_[i]));
}

template <class P>
Result<NurbsCurve<P>> NurbsCurve<P>::create(std::vector<P> control, std::vector<double> weights, KnotVector knots) {
    if (knots.degree() < 1) return degree_error(knots.degree(), 1, kMaxDegree);
    if (auto e = check_count(control, static_cast<std::size_t>(knots.degree()) + 1,
                             N_("need at least {count} control points, got {got} (degree {degree})"),
                             {{"degree", std::to_string(knots.degree())}}))
        return *e;
    if (auto e = check_finite(control, N_("control point[{index}] is not a finite number"))) return *e;
    if (knots.control_count() != control.size()) {
        return make_error(ErrorCode::invalid, {}, N_("knot vector is for {count} control points, got {got}"),
                          {{"count", std::to_string(knots.control_count())}, {"got", std::to_string(control.size())}});
    }
    if (auto e = check_weights(weights, control.size())) return *e;
    // The homogeneous points (w P, w) are what every evaluation and the
    // Bezier decomposition work on: they must be finite too.
    for (std::size_t i = 0; i < control.size(); ++i) {
        if (!is_finite(lift(control[i], weights[i])))
            return make_error(ErrorCode::invalid, {}, N_("weight[{index}] times control point[{index}] is beyond double range"),
                              {{"index", std::to_string(i)}});
    }
    return NurbsCurve(std::move(control), std::move(weights), std::move(knots));
}

template <class P>
Result<NurbsCurve<P>> NurbsCurve<P>::from_knots(std::vector<P> control, std::vector<double> weights, int degree,
                                                std::vector<double> knots) {
    if (degree < 1 || degree > kMaxDegree) return degree_error(degree, 1, kMaxDegree);
    if (auto e = check_count(control, static_cast<std::size_t>(degree) + 1,
                             N_("need at least {count} control points, got {got} (degree {degree})"),
                             {{"degree", std::to_string(degree)}}))
        return *e;
    auto kv = KnotVector::from_values(std::move(knots), degree, control.size());
    if (!kv) return recoded_error(kv.failure(), ErrorCode::invalid);
    return create(std::move(control), std::move(weights), std::move(kv).value());
}

template <class P>
Result<NurbsCurve<P>> NurbsCurve<P>::open_uniform(std::vector<P> control, std::vector<double> weights, int degree) {
    if (degree < 1 || degree > kMaxDegree) return degree_error(degree, 1, kMaxDegree);
    auto kv = KnotVector::open_uniform(degree, control.size());
    if (!kv) return recoded_error(kv.failure(), ErrorCode::invalid);
    return create(std::move(control), std::move(weights), std::move(kv).value());
}

template <class P>
P NurbsCurve<P>::evaluate(double u) const {
    u = knots_.clamp(u);
    const std::size_t span = knots_.find_span(u);
    const int p = degree();
    const Homogeneous h = detail::de_boor_point(homogeneous_.data() + (span - static_cast<std::size_t>(p)),
                                                detail::span_knots(knots_, span), p, u);
    return cartesian_part<P>(h) / h[P::length()];
}

template <class P>
P NurbsCurve<P>::evaluate_rational_basis(double u) const {
    const std::size_t span = knots_.find_span(u);
    const BasisValues n = cox_de_boor_basis(knots_, span, u);
    const auto p = static_cast<std::size_t>(degree());
    P numerator(0.0);
    double denominator = 0.0;
    for (std::size_t j = 0; j <= p; ++j) {
        const std::size_t i = span - p + j;
        numerator += n[j] * weights_[i] * control_[i];
        denominator += n[j] * weights_[i];
    }
    return numerator / denominator;
}

template <class P>
P NurbsCurve<P>::tangent(double u) const {
    u = knots_.clamp(u);
    const std::size_t span = knots_.find_span(u);
    const int p = degree();
    const Homogeneous* c = homogeneous_.data() + (span - static_cast<std::size_t>(p));
    const double* t = detail::span_knots(knots_, span);
    const Homogeneous h = detail::de_boor_point(c, t, p, u);
    const Homogeneous dh = detail::derivative_kernel(c, t, p, 1, u);
    const double w = h[P::length()];
    const P point = cartesian_part<P>(h) / w;
    return (cartesian_part<P>(dh) - dh[P::length()] * point) / w;
}

template <class P>
Result<NurbsCurve<P>> nurbs_circle_9_point(const P& center, const P& axis_u, const P& axis_v) {
    if (auto e = check_axes(center, axis_u, axis_v)) return *e;
    // Four quarter arcs: corners of the circumscribed square, weight sqrt(2)/2.
    return conic_arcs(center, axis_u, axis_v, 0.0, 2.0 * kPi, 4);
}

template <class P>
Result<NurbsCurve<P>> nurbs_circle_7_point(const P& center, const P& axis_u, const P& axis_v) {
    if (auto e = check_axes(center, axis_u, axis_v)) return *e;
    // Three 120-degree arcs: corners of the circumscribed triangle, weight 1/2.
    return conic_arcs(center, axis_u, axis_v, 0.0, 2.0 * kPi, 3);
}

template <class P>
Result<NurbsCurve<P>> nurbs_ellipse_arc(const P& center, const P& axis_u, const P& axis_v, double start_angle,
                                        double end_angle) {
    if (auto e = check_axes(center, axis_u, axis_v)) return *e;
    if (!std::isfinite(start_angle) || !std::isfinite(end_angle)) return make_error(ErrorCode::invalid, N_("arc angle is not a finite number"));
    const double sweep = end_angle - start_angle;
    if (sweep == 0.0) return make_error(ErrorCode::invalid, N_("arc has a zero angle span"));
    if (std::abs(sweep) > 2.0 * kPi * (1.0 + 1e-12)) return make_error(ErrorCode::invalid, N_("arc spans more than a full turn"));
    // The weight cos(d/2) of an arc reaches 0 at d = 180 degrees; 90 degrees
    // keeps it at sqrt(2)/2 and the middle points close to the curve.
    const int arcs = std::max(1, static_cast<int>(std::ceil(std::abs(sweep) / (0.5 * kPi) - 1e-9)));
    return conic_arcs(center, axis_u, axis_v, start_angle, sweep, arcs);
}

namespace {

std::optional<Error> check_radius(double radius) {
    if (!std::isfinite(radius)) return make_error(ErrorCode::invalid, N_("circle radius is not a finite number"));
    if (!(radius > 0.0)) return make_error(ErrorCode::invalid, {}, N_("circle radius must be positive, got {value}"), {{"value", format_number(radius)}});
    return std::nullopt;
}

}  // namespace

Result<NurbsCurve<glm::dvec2>> nurbs_circle_9_point(const glm::dvec2& center, double radius) {
    if (auto e = check_radius(radius)) return *e;
    return nurbs_circle_9_point(center, glm::dvec2(radius, 0.0), glm::dvec2(0.0, radius));
}

Result<NurbsCurve<glm::dvec2>> nurbs_circle_7_point(const glm::dvec2& center, double radius) {
    if (auto e = check_radius(radius)) return *e;
    return nurbs_circle_7_point(center, glm::dvec2(radius, 0.0), glm::dvec2(0.0, radius));
}

template class NurbsCurve<glm::dvec2>;
template class NurbsCurve<glm::dvec3>;

#define SPLINELAB_INSTANTIATE_CONICS(P)                                                                   \
    template Result<NurbsCurve<P>> nurbs_circle_9_point(const P&, const P&, const P&);                    \
    template Result<NurbsCurve<P>> nurbs_circle_7_point(const P&, const P&, const P&);                    \
    template Result<NurbsCurve<P>> nurbs_ellipse_arc(const P&, const P&, const P&, double, double);
SPLINELAB_INSTANTIATE_CONICS(glm::dvec2)
SPLINELAB_INSTANTIATE_CONICS(glm::dvec3)
#undef SPLINELAB_INSTANTIATE_CONICS

}  // namespace splinelab
