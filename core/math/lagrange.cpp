#include "lagrange.hpp"
#include "lagrange_derivatives.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <string>

#include "i18n/translate.hpp"
#include "validate.hpp"

namespace splinelab {

std::vector<double> equispaced_nodes(std::size_t count, double a, double b) {
    if (count == 0) return {};
    if (count == 1) return {a};
    std::vector<double> t(count);
    const double n = double(count - 1);
    for (std::size_t i = 0; i < count; ++i) t[i] = a + (b - a) * (double(i) / n);
    t.back() = b;
    return t;
}

std::vector<double> chebyshev_nodes(std::size_t count, double a, double b) {
    if (count == 0) return {};
    if (count == 1) return {0.5 * (a + b)};
    const double pi = std::acos(-1.0);
    std::vector<double> t(count);
    const double n = double(count - 1);
    for (std::size_t k = 0; k < count; ++k) {
        t[k] = 0.5 * (a + b) - 0.5 * (b - a) * std::cos(double(k) * pi / n);
    }
    // cos is not exactly +-1 / 0 at the ends and middle; pin the ends.
    t.front() = a;
    t.back() = b;
    return t;
}

template <class P>
Result<std::vector<double>> chord_length_nodes(const std::vector<P>& points) {
    if (auto e = check_count(points, 2, N_("need at least {count} points, got {got}"))) return *e;
    if (auto e = check_finite(points, N_("point[{index}] is not a finite number"))) return *e;
    std::vector<double> t(points.size(), 0.0);
    for (std::size_t i = 1; i < points.size(); ++i) {
        const double chord = glm::length(points[i] - points[i - 1]);
        if (!(chord > 0.0)) {
            return make_error(ErrorCode::invalid, {},
                              N_("chord-length parameters need distinct consecutive points: point[{index}] equals point[{previous}]"),
                              {{"index", std::to_string(i)}, {"previous", std::to_string(i - 1)}});
        }
        t[i] = t[i - 1] + chord;
    }
    const double total = t.back();
    for (double& ti : t) ti /= total;
    t.back() = 1.0;
    return t;
}

std::array<double, 3> three_point_quadratic_basis(double t) {
    return {2.0 * (0.5 - t) * (1.0 - t), 4.0 * t * (1.0 - t), 2.0 * t * (t - 0.5)};
}

template <class P>
P evaluate_three_point_quadratic(const P& p0, const P& p1, const P& p2, double t) {
    const auto b = three_point_quadratic_basis(t);
    return b[0] * p0 + b[1] * p1 + b[2] * p2;
}

template <class P>
LagrangeCurve<P>::LagrangeCurve(std::vector<P> points, std::vector<double> params, std::vector<double> weights)
    : points_(std::move(points)),
      params_(std::move(params)),
      weights_(std::move(weights)),
      domain_start_(*std::min_element(params_.begin(), params_.end())),
      domain_end_(*std::max_element(params_.begin(), params_.end())) {}

template <class P>
Result<LagrangeCurve<P>> LagrangeCurve<P>::from_points(std::vector<P> points, std::vector<double> params) {
    if (auto e = check_count(points, 2, N_("need at least {count} points, got {got} (a polynomial curve needs two or more)"))) return *e;
    if (params.size() != points.size()) {
        return make_error(ErrorCode::invalid, {}, N_("need one parameter per point: {points} points, {count} parameters"),
                          {{"points", std::to_string(points.size())}, {"count", std::to_string(params.size())}});
    }
    if (auto e = check_finite(points, N_("point[{index}] is not a finite number"))) return *e;
    if (auto e = check_finite(params, N_("parameter[{index}] is not a finite number"))) return *e;

    std::vector<std::size_t> order(params.size());
    std::iota(order.begin(), order.end(), std::size_t{0});
    std::sort(order.begin(), order.end(), [&](std::size_t i, std::size_t j) { return params[i] < params[j]; });
    for (std::size_t k = 1; k < order.size(); ++k) {
        if (params[order[k]] == params[order[k - 1]]) {
            const std::size_t i = std::min(order[k], order[k - 1]), j = std::max(order[k], order[k - 1]);
            return make_error(ErrorCode::invalid, {},
                              N_("parameter[{index}] equals parameter[{other}] (duplicate parameters make the interpolation singular)"),
                              {{"index", std::to_string(j)}, {"other", std::to_string(i)}});
        }
    }

    // Scaling every difference by 4 / (domain length) multiplies all weights
    // by one common factor, which cancels, and keeps the products near 1.
    const double scale = 4.0 / (params[order.back()] - params[order.front()]);
    std::vector<double> w(params.size());
    for (std::size_t i = 0; i < params.size(); ++i) {
        double prod = 1.0;
        for (std::size_t k = 0; k < params.size(); ++k) {
            if (k != i) prod *= scale * (params[i] - params[k]);
        }
        w[i] = 1.0 / prod;
        if (!std::isfinite(w[i]) || w[i] == 0.0) {
            return make_error(ErrorCode::invalid, {},
                              N_("barycentric weight {index} is out of double range (too many or too clustered parameters)"),
                              {{"index", std::to_string(i)}});
        }
    }
    // One more common factor: the largest weight becomes 1, so no term of the
    // barycentric sums exceeds its point.
    double largest = 0.0;
    for (double wi : w) largest = std::max(largest, std::abs(wi));
    for (double& wi : w) wi /= largest;
    return LagrangeCurve(std::move(points), std::move(params), std::move(w));
}

template <class P>
Result<LagrangeCurve<P>> LagrangeCurve<P>::from_points(std::vector<P> points, NodeSpacing spacing) {
    switch (spacing) {
        case NodeSpacing::Equispaced: {
            auto t = equispaced_nodes(points.size());
            return from_points(std::move(points), std::move(t));
        }
        case NodeSpacing::Chebyshev: {
            auto t = chebyshev_nodes(points.size());
            return from_points(std::move(points), std::move(t));
        }
        case NodeSpacing::ChordLength: {
            // Counted first so too few points reads the same for every spacing.
            if (auto e = check_count(points, 2, N_("need at least {count} points, got {got} (a polynomial curve needs two or more)"))) return *e;
            auto t = chord_length_nodes(points);
            if (!t.ok()) return recoded_error(t.failure(), ErrorCode::invalid);
            return from_points(std::move(points), std::move(t).value());
        }
    }
    return make_error(ErrorCode::invalid, N_("unknown node spacing"));
}

template <class P>
double LagrangeCurve<P>::clamp_to_domain(double t) const {
    if (!(t > domain_start_)) return domain_start_;
    return t < domain_end_ ? t : domain_end_;
}

template <class P>
std::size_t LagrangeCurve<P>::nearest_node(double t) const {
    std::size_t nearest = 0;
    for (std::size_t j = 1; j < params_.size(); ++j)
        if (std::abs(t - params_[j]) < std::abs(t - params_[nearest])) nearest = j;
    return nearest;
}

// The barycentric term w_j / (t - t_j) multiplied by near = t - t_k for the
// nearest node k (a common factor of all terms, which cancels): it is then at
// most |w_j| <= 1, so nothing overflows however close t comes to a node.
template <class P>
double LagrangeCurve<P>::scaled_term(std::size_t j, std::size_t k, double t) const {
    return j == k ? weights_[j] : weights_[j] * ((t - params_[k]) / (t - params_[j]));
}

template <class P>
P LagrangeCurve<P>::evaluate(double t) const {
    t = clamp_to_domain(t);
    const std::size_t k = nearest_node(t);
    if (t == params_[k]) return points_[k];
    P numerator(0.0);
    double denominator = 0.0;
    for (std::size_t j = 0; j < points_.size(); ++j) {
        const double c = scaled_term(j, k, t);
        numerator += c * points_[j];
        denominator += c;
    }
    return numerator / denominator;
}

template <class P>
std::vector<double> LagrangeCurve<P>::cardinal_functions(double t) const {
    std::vector<double> out;
    cardinal_functions(t, out);
    return out;
}

template <class P>
void LagrangeCurve<P>::cardinal_functions(double t, std::vector<double>& out) const {
    t = clamp_to_domain(t);
    const std::size_t k = nearest_node(t);
    out.assign(points_.size(), 0.0);
    if (t == params_[k]) {
        out[k] = 1.0;
        return;
    }
    double denominator = 0.0;
    for (std::size_t j = 0; j < points_.size(); ++j) {
        out[j] = scaled_term(j, k, t);
        denominator += out[j];
    }
    for (double& l : out) l /= denominator;
}

template class LagrangeCurve<glm::dvec2>;
template class LagrangeCurve<glm::dvec3>;
template Result<std::vector<double>> chord_length_nodes(const std::vector<glm::dvec2>&);
template Result<std::vector<double>> chord_length_nodes(const std::vector<glm::dvec3>&);
template glm::dvec2 evaluate_three_point_quadratic(const glm::dvec2&, const glm::dvec2&, const glm::dvec2&, double);
template glm::dvec3 evaluate_three_point_quadratic(const glm::dvec3&, const glm::dvec3&, const glm::dvec3&, double);

}  // namespace splinelab

// [SECTION] Derivatives of the barycentric form (see lagrange_derivatives)
namespace splinelab {
namespace {

template <class P>
LagrangeJet<P> jet_at_node(const LagrangeCurve<P>& curve, std::size_t j) {
    const auto& t = curve.params();
    const auto& w = curve.weights();
    const auto& p = curve.points();
    double d_jj = 0.0;
    for (std::size_t i = 0; i < t.size(); ++i)
        if (i != j) d_jj -= (w[i] / w[j]) / (t[j] - t[i]);
    LagrangeJet<P> jet{p[j], P(0.0), P(0.0)};
    for (std::size_t i = 0; i < t.size(); ++i) {
        if (i == j) continue;
        const double d_ji = (w[i] / w[j]) / (t[j] - t[i]);
        jet.first += d_ji * (p[i] - p[j]);
        jet.second += 2.0 * d_ji * (d_jj - 1.0 / (t[j] - t[i])) * (p[i] - p[j]);
    }
    return jet;
}

}  // namespace

template <class P>
LagrangeJet<P> lagrange_derivatives(const LagrangeCurve<P>& curve, double t) {
    const double a = curve.domain_start(), b = curve.domain_end();
    t = t > a ? (t < b ? t : b) : a;
    const auto& nodes = curve.params();
    const auto& p = curve.points();
    std::size_t j = 0;  // the nearest node
    for (std::size_t i = 1; i < nodes.size(); ++i)
        if (std::abs(t - nodes[i]) < std::abs(t - nodes[j])) j = i;
    const double delta = t - nodes[j];
    if (delta == 0.0 || !std::isfinite(curve.weights()[j] / delta)) return jet_at_node(curve, j);
    // Everything relative to p_j and g_j, so nothing cancels as t nears t_j:
    // the L_i (i != j) are then O(delta) and exact to rounding.
    const std::vector<double> l = curve.cardinal_functions(t);
    P e(0.0);  // p(t) - p_j
    for (std::size_t i = 0; i < p.size(); ++i)
        if (i != j) e += l[i] * (p[i] - p[j]);
    std::vector<P> g(p.size());
    g[j] = e / delta;
    for (std::size_t i = 0; i < p.size(); ++i)
        if (i != j) g[i] = ((p[i] - p[j]) - e) / (nodes[i] - t);
    P s(0.0);  // p'(t) - g_j, as the L_i sum to one
    for (std::size_t i = 0; i < p.size(); ++i)
        if (i != j) s += l[i] * (g[i] - g[j]);
    LagrangeJet<P> jet{p[j] + e, g[j] + s, P(0.0)};
    P half_second = l[j] * (s / delta);  // the j term: L_j (g_j - p') / (t_j - t)
    for (std::size_t i = 0; i < p.size(); ++i)
        if (i != j) half_second += l[i] * (g[i] - jet.first) / (nodes[i] - t);
    jet.second = 2.0 * half_second;
    return jet;
}

template LagrangeJet<glm::dvec2> lagrange_derivatives(const LagrangeCurve<glm::dvec2>&, double);
template LagrangeJet<glm::dvec3> lagrange_derivatives(const LagrangeCurve<glm::dvec3>&, double);

}  // namespace splinelab
