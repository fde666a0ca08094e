#include "bspline.hpp"

#include <string>

#include "bspline_basis.hpp"
#include "bspline_kernels.hpp"
#include "cubic_matrix_form.hpp"
#include "validate.hpp"

namespace splinelab {

namespace {

std::optional<Error> check_degree(int degree) {
    if (degree < 1 || degree > kMaxDegree) return degree_error(degree, 1, kMaxDegree);
    return std::nullopt;
}

template <class P>
std::optional<Error> check_control(const std::vector<P>& control, int degree) {
    if (auto e = check_count(control, static_cast<std::size_t>(degree) + 1,
                             N_("need at least {count} control points, got {got} (degree {degree})"),
                             {{"degree", std::to_string(degree)}}))
        return e;
    return check_finite(control, N_("control point[{index}] is not a finite number"));
}

}  // namespace

template <class P>
Result<BSpline<P>> BSpline<P>::create(std::vector<P> control, KnotVector knots) {
    if (auto e = check_degree(knots.degree())) return *e;
    if (auto e = check_control(control, knots.degree())) return *e;
    if (knots.control_count() != control.size()) {
        return make_error(ErrorCode::invalid, {}, N_("knot vector is for {count} control points, got {got}"),
                          {{"count", std::to_string(knots.control_count())}, {"got", std::to_string(control.size())}});
    }
    return BSpline(std::move(control), std::move(knots));
}

template <class P>
Result<BSpline<P>> BSpline<P>::from_knots(std::vector<P> control, int degree, std::vector<double> knots) {
    if (auto e = check_degree(degree)) return *e;
    if (auto e = check_control(control, degree)) return *e;
    auto kv = KnotVector::from_values(std::move(knots), degree, control.size());
    if (!kv) return recoded_error(kv.failure(), ErrorCode::invalid);
    return BSpline(std::move(control), std::move(kv).value());
}

template <class P>
Result<BSpline<P>> BSpline<P>::uniform(std::vector<P> control, int degree) {
    if (auto e = check_degree(degree)) return *e;
    if (auto e = check_control(control, degree)) return *e;
    auto kv = KnotVector::uniform(degree, control.size());
    return BSpline(std::move(control), std::move(kv).value());
}

template <class P>
Result<BSpline<P>> BSpline<P>::open_uniform(std::vector<P> control, int degree) {
    if (auto e = check_degree(degree)) return *e;
    if (auto e = check_control(control, degree)) return *e;
    auto kv = KnotVector::open_uniform(degree, control.size());
    return BSpline(std::move(control), std::move(kv).value());
}

template <class P>
Result<BSpline<P>> BSpline<P>::closed(const std::vector<P>& control, int degree) {
    if (auto e = check_degree(degree)) return *e;
    if (auto e = check_count(control, 3, N_("need at least {count} control points, got {got} (closed curve)"))) return *e;
    if (auto e = check_finite(control, N_("control point[{index}] is not a finite number"))) return *e;
    // Wrapping p points makes the last p spans see P_0.. again: the periodic basis.
    std::vector<P> wrapped(control);
    for (std::size_t i = 0; i < static_cast<std::size_t>(degree); ++i) wrapped.push_back(control[i % control.size()]);
    auto kv = KnotVector::uniform(degree, wrapped.size());
    return BSpline(std::move(wrapped), std::move(kv).value());
}

template <class P>
P BSpline<P>::evaluate(double u) const {
    u = knots_.clamp(u);
    const std::size_t span = knots_.find_span(u);
    const int p = degree();
    return detail::de_boor_point(control_.data() + (span - static_cast<std::size_t>(p)),
                                 detail::span_knots(knots_, span), p, u);
}

template <class P>
P BSpline<P>::evaluate_basis_sum(double u) const {
    const std::size_t span = knots_.find_span(u);
    const BasisValues n = cox_de_boor_basis(knots_, span, u);
    const auto p = static_cast<std::size_t>(degree());
    P sum(0.0);
    for (std::size_t j = 0; j <= p; ++j) sum += n[j] * control_[span - p + j];
    return sum;
}

template <class P>
DeBoorTriangle<P> BSpline<P>::de_boor_triangle(double u) const {
    u = knots_.clamp(u);
    const std::size_t span = knots_.find_span(u);
    const int p = degree();
    const double* t = detail::span_knots(knots_, span);
    DeBoorTriangle<P> tri{span, {}};
    tri.levels.emplace_back(control_.begin() + static_cast<std::ptrdiff_t>(span - static_cast<std::size_t>(p)),
                            control_.begin() + static_cast<std::ptrdiff_t>(span + 1));
    for (int r = 1; r <= p; ++r) {
        // Level r point j (0-based) blends level r-1 points j and j+1; it is d[j+r]
        // of the in-place kernel, hence the knot offsets.
        const std::vector<P>& prev = tri.levels.back();
        std::vector<P> next(prev.size() - 1);
        for (int j = 0; j + r <= p; ++j) {
            const int k = j + r;
            const double a = (u - t[k]) / (t[k + p + 1 - r] - t[k]);
            const auto s = static_cast<std::size_t>(j);
            next[s] = (1.0 - a) * prev[s] + a * prev[s + 1];
        }
        tri.levels.push_back(std::move(next));
    }
    return tri;
}

template <class P>
P BSpline<P>::derivative_at(double u, int order) const {
    u = knots_.clamp(u);
    const std::size_t span = knots_.find_span(u);
    const int p = degree();
    const P* c = control_.data() + (span - static_cast<std::size_t>(p));
    const double* t = detail::span_knots(knots_, span);
    if (order <= 0) return detail::de_boor_point(c, t, p, u);
    return detail::derivative_kernel(c, t, p, order, u);
}

template <class P>
BSpline<P> BSpline<P>::derivative() const {
    const int p = degree();
    const auto pu = static_cast<std::size_t>(p);
    const std::vector<double>& t = knots_.values();
    std::vector<P> q;
    std::vector<double> inner{t[1]};
    for (std::size_t i = 0; i + 1 < control_.size(); ++i) {
        const double width = t[i + pu + 1] - t[i + 1];
        // A zero width means p+1 equal knots t_(i+1)..t_(i+p+1) (a break of the
        // curve): N_(i,p-1) is identically zero there, so the point and one copy
        // of the knot are dropped, leaving a multiplicity valid for degree p-1.
        if (width > 0.0) {
            q.push_back((double(p) / width) * (control_[i + 1] - control_[i]));
            inner.push_back(t[i + 2]);
        }
    }
    for (std::size_t i = control_.size() + 1; i + 1 < t.size(); ++i) inner.push_back(t[i]);
    // Same domain [t_p, t_n] and multiplicities at most p = (p-1)+1: always valid.
    auto kv = KnotVector::from_values(std::move(inner), p - 1, q.size());
    return BSpline(std::move(q), std::move(kv).value());
}

std::array<std::array<double, 4>, 4> uniform_cubic_bspline_matrix() {
    constexpr double s = 1.0 / 6.0;
    return {{{-1 * s, 3 * s, -3 * s, 1 * s},
             {3 * s, -6 * s, 3 * s, 0},
             {-3 * s, 0, 3 * s, 0},
             {1 * s, 4 * s, 1 * s, 0}}};
}

template <class P>
P evaluate_uniform_cubic_matrix_form(const std::array<P, 4>& geometry, double t) {
    return evaluate_matrix_form(uniform_cubic_bspline_matrix(), geometry, t);
}

template class BSpline<glm::dvec2>;
template class BSpline<glm::dvec3>;
template glm::dvec2 evaluate_uniform_cubic_matrix_form(const std::array<glm::dvec2, 4>&, double);
template glm::dvec3 evaluate_uniform_cubic_matrix_form(const std::array<glm::dvec3, 4>&, double);

}  // namespace splinelab
