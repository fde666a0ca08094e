#include "hermite.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "cubic_matrix_form.hpp"
#include "i18n/translate.hpp"
#include "validate.hpp"

namespace splinelab {

namespace {

// Clamps to [0,1]; NaN fails both comparisons and lands on 0.
double clamp_unit(double t) {
    if (!(t > 0.0)) return 0.0;
    return t < 1.0 ? t : 1.0;
}

template <class P>
P blend(const std::array<double, 4>& w, const P& p0, const P& p1, const P& m0, const P& m1) {
    return w[0] * p0 + w[1] * p1 + w[2] * m0 + w[3] * m1;
}

}  // namespace

std::array<double, 4> hermite_basis(double t) {
    const double t2 = t * t, t3 = t2 * t;
    return {2 * t3 - 3 * t2 + 1, -2 * t3 + 3 * t2, t3 - 2 * t2 + t, t3 - t2};
}

std::array<double, 4> hermite_basis_derivative(double t) {
    const double t2 = t * t;
    return {6 * t2 - 6 * t, -6 * t2 + 6 * t, 3 * t2 - 4 * t + 1, 3 * t2 - 2 * t};
}

std::array<double, 4> hermite_basis_second_derivative(double t) {
    return {12 * t - 6, -12 * t + 6, 6 * t - 4, 6 * t - 2};
}

std::array<std::array<double, 4>, 4> hermite_matrix() {
    // Rows are the coefficients of t^3, t^2, t, 1 in H0..H3.
    return {{{2, -2, 1, 1},
             {-3, 3, -2, -1},
             {0, 0, 1, 0},
             {1, 0, 0, 0}}};
}

template <class P>
P CubicHermite<P>::evaluate(double t) const {
    return blend(hermite_basis(clamp_unit(t)), p0, p1, m0, m1);
}

template <class P>
P CubicHermite<P>::derivative(double t) const {
    return blend(hermite_basis_derivative(clamp_unit(t)), p0, p1, m0, m1);
}

template <class P>
P CubicHermite<P>::second_derivative(double t) const {
    return blend(hermite_basis_second_derivative(clamp_unit(t)), p0, p1, m0, m1);
}

template <class P>
std::array<P, 4> CubicHermite<P>::to_bezier() const {
    return {p0, p0 + m0 / 3.0, p1 - m1 / 3.0, p1};
}

template <class P>
CubicHermite<P> CubicHermite<P>::from_bezier(const std::array<P, 4>& b) {
    return {b[0], b[3], 3.0 * (b[1] - b[0]), 3.0 * (b[3] - b[2])};
}

template <class P>
CubicHermite<P> hermite_on_interval(const P& p0, const P& p1, const P& g0, const P& g1, double h) {
    return {p0, p1, h * g0, h * g1};
}

template <class P>
P evaluate_hermite_matrix_form(const std::array<P, 4>& geometry, double t) {
    return evaluate_matrix_form(hermite_matrix(), geometry, t);
}

template <class P>
Result<HermiteSpline<P>> HermiteSpline<P>::from_tangents(std::vector<P> points, std::vector<P> tangents) {
    std::vector<double> params(points.size());
    for (std::size_t i = 0; i < params.size(); ++i) params[i] = double(i);
    return from_tangents(std::move(points), std::move(tangents), std::move(params));
}

template <class P>
Result<HermiteSpline<P>> HermiteSpline<P>::from_tangents(std::vector<P> points, std::vector<P> tangents,
                                                         std::vector<double> params) {
    if (auto e = check_count(points, 2, N_("need at least {count} points, got {got} (a segment joins two points)"))) return *e;
    if (tangents.size() != points.size()) {
        return make_error(ErrorCode::invalid, {}, N_("need one tangent per point: {points} points, {count} tangents"),
                          {{"points", std::to_string(points.size())}, {"count", std::to_string(tangents.size())}});
    }
    if (params.size() != points.size()) {
        return make_error(ErrorCode::invalid, {}, N_("need one parameter per point: {points} points, {count} parameters"),
                          {{"points", std::to_string(points.size())}, {"count", std::to_string(params.size())}});
    }
    if (auto e = check_finite(points, N_("point[{index}] is not a finite number"))) return *e;
    if (auto e = check_finite(tangents, N_("tangent[{index}] is not a finite number"))) return *e;
    if (auto e = check_finite(params, N_("parameter[{index}] is not a finite number"))) return *e;
    for (std::size_t i = 1; i < params.size(); ++i) {
        if (!(params[i] > params[i - 1])) {
            return make_error(ErrorCode::invalid, {},
                              N_("parameters must be strictly increasing: parameter[{index}] is not greater than parameter[{previous}]"),
                              {{"index", std::to_string(i)}, {"previous", std::to_string(i - 1)}});
        }
    }
    // Every segment's Bezier form b1 = p0 + h g0 / 3, b2 = p1 - h g1 / 3 must be
    // finite, so that evaluating, converting and measuring never overflow.
    for (std::size_t i = 1; i < params.size(); ++i) {
        const double h = params[i] - params[i - 1];
        if (!std::isfinite(h))
            return make_error(ErrorCode::invalid, {}, N_("parameter[{previous}] to parameter[{index}] is an interval beyond double range"),
                              {{"previous", std::to_string(i - 1)}, {"index", std::to_string(i)}});
        const auto b = hermite_on_interval(points[i - 1], points[i], tangents[i - 1], tangents[i], h).to_bezier();
        if (!is_finite(b[1]) || !is_finite(b[2]))
            return make_error(ErrorCode::invalid, {}, N_("tangent[{index}] times its parameter interval is beyond double range"),
                              {{"index", std::to_string(is_finite(b[1]) ? i : i - 1)}});
    }
    return HermiteSpline(std::move(points), std::move(tangents), std::move(params));
}

template <class P>
SegmentLocation HermiteSpline<P>::locate(double u) const {
    const std::size_t last = segment_count() - 1;
    if (!(u > params_.front())) return {0, 0.0};
    if (u >= params_.back()) return {last, 1.0};
    const auto it = std::upper_bound(params_.begin(), params_.end(), u);
    const auto i = std::min(static_cast<std::size_t>(it - params_.begin()) - 1, last);
    return {i, clamp_unit((u - params_[i]) / (params_[i + 1] - params_[i]))};
}

template <class P>
CubicHermite<P> HermiteSpline<P>::segment(std::size_t i) const {
    return hermite_on_interval(points_[i], points_[i + 1], tangents_[i], tangents_[i + 1],
                               params_[i + 1] - params_[i]);
}

template <class P>
P HermiteSpline<P>::evaluate(double u) const {
    const SegmentLocation at = locate(u);
    return segment(at.index).evaluate(at.t);
}

// dp/du = (dp/dt) / h and d2p/du2 = (d2p/dt2) / h^2 for u = u0 + h t.
template <class P>
P HermiteSpline<P>::derivative(double u) const {
    const SegmentLocation at = locate(u);
    const double h = params_[at.index + 1] - params_[at.index];
    return segment(at.index).derivative(at.t) / h;
}

template <class P>
P HermiteSpline<P>::second_derivative(double u) const {
    const SegmentLocation at = locate(u);
    const double h = params_[at.index + 1] - params_[at.index];
    return segment(at.index).second_derivative(at.t) / (h * h);
}

template <class P>
std::vector<std::array<P, 4>> HermiteSpline<P>::to_bezier_segments() const {
    std::vector<std::array<P, 4>> out;
    out.reserve(segment_count());
    for (std::size_t i = 0; i < segment_count(); ++i) out.push_back(segment(i).to_bezier());
    return out;
}

std::optional<glm::dvec2> segment_self_crossing(const CubicHermite<glm::dvec2>& seg) {
    using P = glm::dvec2;
    constexpr int k = 40;
    P s[k + 1];
    for (int i = 0; i <= k; ++i) s[i] = seg.evaluate(double(i) / k);
    const auto cross = [](P x, P y) { return x.x * y.y - x.y * y.x; };
    // Edges i and j (not neighbours) cross properly where both edge parameters lie in (0, 1).
    for (int i = 0; i < k; ++i)
        for (int j = i + 2; j < k; ++j) {
            const P r = s[i + 1] - s[i], q = s[j + 1] - s[j], w = s[j] - s[i];
            const double den = cross(r, q);
            if (std::abs(den) < 1e-300) continue;
            const double t = cross(w, q) / den, u = cross(w, r) / den;
            if (t <= 0.0 || t >= 1.0 || u <= 0.0 || u >= 1.0) continue;
            return s[i] + t * r;
        }
    return std::nullopt;
}

template struct CubicHermite<glm::dvec2>;
template struct CubicHermite<glm::dvec3>;
template class HermiteSpline<glm::dvec2>;
template class HermiteSpline<glm::dvec3>;
template CubicHermite<glm::dvec2> hermite_on_interval(const glm::dvec2&, const glm::dvec2&, const glm::dvec2&,
                                                      const glm::dvec2&, double);
template CubicHermite<glm::dvec3> hermite_on_interval(const glm::dvec3&, const glm::dvec3&, const glm::dvec3&,
                                                      const glm::dvec3&, double);
template glm::dvec2 evaluate_hermite_matrix_form(const std::array<glm::dvec2, 4>&, double);
template glm::dvec3 evaluate_hermite_matrix_form(const std::array<glm::dvec3, 4>&, double);

}  // namespace splinelab
