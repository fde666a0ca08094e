#include "bspline_interpolation.hpp"

#include "tridiagonal.hpp"
#include "validate.hpp"

namespace splinelab {

template <class P>
Result<BSpline<P>> interpolate_cubic_bspline(const std::vector<P>& points) {
    if (auto e = check_count(points, 2, N_("need at least {count} points, got {got} (interpolating cubic B-spline)"))) return *e;
    if (auto e = check_finite(points, N_("point[{index}] is not a finite number"))) return *e;
    const std::size_t n = points.size();
    std::vector<double> sub(n, 1.0), diag(n, 4.0), super(n, 1.0);
    std::vector<P> rhs(n);
    for (std::size_t i = 0; i < n; ++i) rhs[i] = 6.0 * points[i];
    // Natural ends: the rows collapse to P_0 = Q_0 and P_n = Q_n.
    diag.front() = diag.back() = 1.0;
    super.front() = sub.back() = 0.0;
    rhs.front() = points.front();
    rhs.back() = points.back();
    auto solved = solve_tridiagonal(sub, diag, super, std::move(rhs));
    if (!solved) return recoded_error(solved.failure(), ErrorCode::invalid);
    const std::vector<P>& x = *solved;
    std::vector<P> control;
    control.reserve(n + 2);
    control.push_back(2.0 * x[0] - x[1]);
    control.insert(control.end(), x.begin(), x.end());
    control.push_back(2.0 * x[n - 1] - x[n - 2]);
    return BSpline<P>::uniform(std::move(control), 3);
}

template <class P>
Result<BSpline<P>> interpolate_cubic_bspline_closed(const std::vector<P>& points) {
    if (auto e = check_count(points, 3, N_("need at least {count} points, got {got} (closed interpolating cubic B-spline)"))) return *e;
    if (auto e = check_finite(points, N_("point[{index}] is not a finite number"))) return *e;
    const std::size_t n = points.size();
    std::vector<double> sub(n, 1.0), diag(n, 4.0), super(n, 1.0);
    std::vector<P> rhs(n);
    for (std::size_t i = 0; i < n; ++i) rhs[i] = 6.0 * points[i];
    auto solved = solve_tridiagonal_cyclic(sub, diag, super, std::move(rhs));
    if (!solved) return recoded_error(solved.failure(), ErrorCode::invalid);
    const std::vector<P>& x = *solved;
    // closed() puts C(i) at (P_i + 4 P_(i+1) + P_(i+2)) / 6, so P_(i+1) = X_i:
    // rotate the solution by one.
    std::vector<P> control;
    control.reserve(n);
    control.push_back(x[n - 1]);
    control.insert(control.end(), x.begin(), x.end() - 1);
    return BSpline<P>::closed(control, 3);
}

template Result<BSpline<glm::dvec2>> interpolate_cubic_bspline(const std::vector<glm::dvec2>&);
template Result<BSpline<glm::dvec3>> interpolate_cubic_bspline(const std::vector<glm::dvec3>&);
template Result<BSpline<glm::dvec2>> interpolate_cubic_bspline_closed(const std::vector<glm::dvec2>&);
template Result<BSpline<glm::dvec3>> interpolate_cubic_bspline_closed(const std::vector<glm::dvec3>&);

}  // namespace splinelab
