#include "bspline_basis.hpp"

#include <algorithm>

namespace splinelab {

BasisValues cox_de_boor_basis(const KnotVector& knots, std::size_t span, double u) {
    u = knots.clamp(u);
    const int p = knots.degree();
    const double* t = knots.values().data() + span;  // t[0] is t_span
    BasisValues values{};
    double* n = values.data();
    double left[kMaxDegree + 1] = {};
    double right[kMaxDegree + 1] = {};
    n[0] = 1.0;
    for (int j = 1; j <= p; ++j) {
        left[j] = u - t[1 - j];
        right[j] = t[j] - u;
        double saved = 0.0;
        for (int r = 0; r < j; ++r) {
            // right[r+1] + left[j-r] = t_(span+r+1) - t_(span+r+1-j) > 0 on a non-empty span.
            const double temp = n[r] / (right[r + 1] + left[j - r]);
            n[r] = saved + right[r + 1] * temp;
            saved = left[j - r] * temp;
        }
        n[j] = saved;
    }
    return values;
}

BasisDerivatives cox_de_boor_basis_derivatives(const KnotVector& knots, std::size_t span, double u, int max_order) {
    u = knots.clamp(u);
    const int p = knots.degree();
    const int order = std::clamp(max_order, 0, kMaxDegree);
    const int top = std::min(order, p);
    const double* t = knots.values().data() + span;
    // ndu: upper triangle holds the basis of every degree 0..p, lower triangle
    // the knot differences that divide them.
    double ndu[kMaxDegree + 1][kMaxDegree + 1] = {};
    double left[kMaxDegree + 1] = {};
    double right[kMaxDegree + 1] = {};
    ndu[0][0] = 1.0;
    for (int j = 1; j <= p; ++j) {
        left[j] = u - t[1 - j];
        right[j] = t[j] - u;
        double saved = 0.0;
        for (int r = 0; r < j; ++r) {
            ndu[j][r] = right[r + 1] + left[j - r];
            const double temp = ndu[r][j - 1] / ndu[j][r];
            ndu[r][j] = saved + right[r + 1] * temp;
            saved = left[j - r] * temp;
        }
        ndu[j][j] = saved;
    }
    BasisDerivatives ders{};
    for (int j = 0; j <= p; ++j) ders[0].data()[j] = ndu[j][p];
    // a holds the coefficients of the k-th derivative as differences of the
    // degree p-k basis functions (two alternating rows).
    double a[2][kMaxDegree + 1] = {};
    for (int r = 0; r <= p; ++r) {
        int s1 = 0, s2 = 1;
        a[0][0] = 1.0;
        for (int k = 1; k <= top; ++k) {
            double d = 0.0;
            const int rk = r - k, pk = p - k;
            if (r >= k) {
                a[s2][0] = a[s1][0] / ndu[pk + 1][rk];
                d = a[s2][0] * ndu[rk][pk];
            }
            const int j1 = rk >= -1 ? 1 : -rk;
            const int j2 = (r - 1 <= pk) ? k - 1 : p - r;
            for (int j = j1; j <= j2; ++j) {
                a[s2][j] = (a[s1][j] - a[s1][j - 1]) / ndu[pk + 1][rk + j];
                d += a[s2][j] * ndu[rk + j][pk];
            }
            if (r <= pk) {
                a[s2][k] = -a[s1][k - 1] / ndu[pk + 1][r];
                d += a[s2][k] * ndu[r][pk];
            }
            ders[static_cast<std::size_t>(k)].data()[r] = d;
            std::swap(s1, s2);
        }
    }
    double factor = p;  // p! / (p-k)!
    for (int k = 1; k <= top; ++k) {
        for (int j = 0; j <= p; ++j) ders[static_cast<std::size_t>(k)].data()[j] *= factor;
        factor *= double(p - k);
    }
    return ders;
}

std::vector<double> all_basis_values(const KnotVector& knots, double u) {
    std::vector<double> all(knots.control_count(), 0.0);
    const std::size_t span = knots.find_span(u);
    const BasisValues local = cox_de_boor_basis(knots, span, u);
    const auto p = static_cast<std::size_t>(knots.degree());
    for (std::size_t j = 0; j <= p; ++j) all[span - p + j] = local[j];
    return all;
}

}  // namespace splinelab
