#include "bezier.hpp"

#include <algorithm>

#include "cubic_matrix_form.hpp"
#include "validate.hpp"

namespace splinelab {

double bernstein(int n, int i, double t) {
    if (i < 0 || i > n || n < 0) return 0.0;
    return bernstein_basis(n, t)[static_cast<std::size_t>(i)];
}

std::vector<double> bernstein_basis(int n, double t) {
    if (n < 0) return {};
    std::vector<double> b(static_cast<std::size_t>(n) + 1, 0.0);
    b[0] = 1.0;
    const double s = 1.0 - t;
    for (int k = 1; k <= n; ++k) {
        // Walk downwards so b[i-1] still holds degree k-1 when it is read.
        for (int i = k; i >= 1; --i) {
            const auto u = static_cast<std::size_t>(i);
            b[u] = s * b[u] + t * b[u - 1];
        }
        b[0] *= s;
    }
    return b;
}

template <class P>
Result<BezierCurve<P>> BezierCurve<P>::from_points(std::vector<P> control) {
    if (auto e = check_count(control, 1, N_("need at least {count} control points, got {got}"))) return *e;
    if (auto e = check_finite(control, N_("control point[{index}] is not a finite number"))) return *e;
    return BezierCurve(std::move(control));
}

template <class P>
P BezierCurve<P>::evaluate(double t) const {
    std::vector<P> level = control_;
    for (std::size_t k = level.size(); k > 1; --k) {
        for (std::size_t i = 0; i + 1 < k; ++i) level[i] = glm::mix(level[i], level[i + 1], t);
    }
    return level[0];
}

template <class P>
P BezierCurve<P>::evaluate_bernstein(double t) const {
    const std::vector<double> b = bernstein_basis(degree(), t);
    P sum(0.0);
    for (std::size_t i = 0; i < control_.size(); ++i) sum += b[i] * control_[i];
    return sum;
}

template <class P>
std::vector<std::vector<P>> BezierCurve<P>::de_casteljau_levels(double t) const {
    std::vector<std::vector<P>> levels{control_};
    while (levels.back().size() > 1) {
        const std::vector<P>& prev = levels.back();
        std::vector<P> next(prev.size() - 1);
        for (std::size_t i = 0; i < next.size(); ++i) next[i] = glm::mix(prev[i], prev[i + 1], t);
        levels.push_back(std::move(next));
    }
    return levels;
}

template <class P>
BezierCurve<P> BezierCurve<P>::derivative() const {
    const int n = degree();
    if (n == 0) return BezierCurve(std::vector<P>{P(0.0)});
    std::vector<P> d(static_cast<std::size_t>(n));
    for (std::size_t i = 0; i < d.size(); ++i) d[i] = double(n) * (control_[i + 1] - control_[i]);
    return BezierCurve(std::move(d));
}

template <class P>
P BezierCurve<P>::tangent(double t) const {
    return derivative().evaluate(t);
}

template <class P>
std::pair<BezierCurve<P>, BezierCurve<P>> BezierCurve<P>::split(double t) const {
    const auto levels = de_casteljau_levels(t);
    std::vector<P> left, right;
    left.reserve(levels.size());
    right.reserve(levels.size());
    for (const auto& level : levels) {
        left.push_back(level.front());
        right.push_back(level.back());
    }
    std::reverse(right.begin(), right.end());
    return {BezierCurve(std::move(left)), BezierCurve(std::move(right))};
}

template <class P>
BezierCurve<P> BezierCurve<P>::elevated() const {
    const std::size_t n = control_.size() - 1;
    std::vector<P> q(n + 2);
    q.front() = control_.front();
    q.back() = control_.back();
    for (std::size_t i = 1; i <= n; ++i) {
        const double a = double(i) / double(n + 1);
        q[i] = a * control_[i - 1] + (1.0 - a) * control_[i];
    }
    return BezierCurve(std::move(q));
}

std::array<std::array<double, 4>, 4> cubic_bezier_matrix() {
    // Rows are the coefficients of t^3, t^2, t, 1 in the four Bernstein cubics.
    return {{{-1, 3, -3, 1},
             {3, -6, 3, 0},
             {-3, 3, 0, 0},
             {1, 0, 0, 0}}};
}

template <class P>
P evaluate_cubic_matrix_form(const std::array<P, 4>& geometry, double t) {
    return evaluate_matrix_form(cubic_bezier_matrix(), geometry, t);
}

template class BezierCurve<glm::dvec2>;
template class BezierCurve<glm::dvec3>;
template glm::dvec2 evaluate_cubic_matrix_form(const std::array<glm::dvec2, 4>&, double);
template glm::dvec3 evaluate_cubic_matrix_form(const std::array<glm::dvec3, 4>&, double);

}  // namespace splinelab
