// Tridiagonal linear systems, the O(n) core of every global interpolating
// spline (natural cubic, interpolating cubic B-spline).
//
// Row i reads   sub[i] x[i-1] + diag[i] x[i] + super[i] x[i+1] = rhs[i].
//
// solve_tridiagonal: the Thomas algorithm (Gaussian elimination without
//   pivoting, specialised to three bands). sub[0] and super[n-1] are ignored.
// solve_tridiagonal_cyclic: the periodic system of closed curves, where
//   sub[0] multiplies x[n-1] and super[n-1] multiplies x[0]. The two corner
//   entries are a rank-one correction u v^T of a tridiagonal matrix A', so the
//   Sherman-Morrison formula solves it with one elimination of A' applied to
//   two right-hand sides:
//     x = y - z (v.y) / (1 + v.z),   A' y = rhs,  A' z = u.
//
// Without pivoting these are stable for diagonally dominant matrices, which
// all spline systems here are. A zero (or non-finite) pivot is reported as an
// error instead of dividing by it.
//
// The right-hand side type P is generic, so one elimination of the scalar
// matrix solves for all coordinates at once. The vector forms are
// instantiated for double, glm::dvec2, glm::dvec3 and glm::dvec4 (homogeneous
// points); the generated forms are templates usable with any P.
#pragma once

#include <cmath>
#include <cstddef>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "i18n/translate.hpp"
#include "result.hpp"

namespace splinelab {

// Reusable memory for the in-place solvers, so repeated solves (interactive
// dragging, benchmarks) do not allocate. Contents are meaningless between calls.
struct TridiagonalScratch {
    std::vector<double> modified_super;  // c'_i of the forward sweep
    std::vector<double> correction;      // z of Sherman-Morrison (cyclic)
};

// Allocating forms: rhs is taken by value and returned solved.
template <class P>
Result<std::vector<P>> solve_tridiagonal(const std::vector<double>& sub, const std::vector<double>& diag,
                                         const std::vector<double>& super, std::vector<P> rhs);
template <class P>
Result<std::vector<P>> solve_tridiagonal_cyclic(const std::vector<double>& sub, const std::vector<double>& diag,
                                                const std::vector<double>& super, std::vector<P> rhs);

// In-place forms: rhs is overwritten by the solution (left unspecified on
// error). Returns the error, or nullopt on success. Needs n >= 1 (n >= 3
// for the cyclic system) and all four vectors of equal length.
template <class P>
std::optional<Error> solve_tridiagonal_in_place(const std::vector<double>& sub, const std::vector<double>& diag,
                                                const std::vector<double>& super, std::vector<P>& rhs,
                                                TridiagonalScratch& scratch);
template <class P>
std::optional<Error> solve_tridiagonal_cyclic_in_place(const std::vector<double>& sub,
                                                       const std::vector<double>& diag,
                                                       const std::vector<double>& super, std::vector<P>& rhs,
                                                       TridiagonalScratch& scratch);

// ---- Generated forms, for structured systems too large to store as bands.
// row(i) returns a TridiagonalRow<P>; it is called exactly once per row, in
// order i = 0 .. n-1, so it may carry state from one row to the next. x
// receives the solution (n values). If x already holds n values, x[i] is
// written only after row(i) returned, so row(i) may read its right-hand side
// from x[i] (an in-place solve). Otherwise x is emptied and filled in row
// order: fresh memory is written once, never zero-filled first (value-
// initialising n elements would touch every page twice on a cold build).

template <class P>
struct TridiagonalRow {
    double sub;
    double diag;
    double super;
    P rhs;
};

namespace detail {

// A pivot this small relative to the terms it was formed from is a zero that
// rounding disguised: dividing by it would amplify noise without bound.
inline bool is_zero_pivot(double pivot, double magnitude) {
    return !std::isfinite(pivot) || std::abs(pivot) <= 64.0 * std::numeric_limits<double>::epsilon() * magnitude;
}

inline Error zero_pivot_error(std::size_t row) {
    return make_error(ErrorCode::invalid, {}, N_("tridiagonal system is singular (zero pivot in row {row})"),
                      {{"row", std::to_string(row)}});
}

// The forward sweep's value of row i: over the right-hand side already in v,
// or appended to v (rows come in order, so v.size() == i then).
template <class T>
void store_forward(std::vector<T>& v, bool in_place, std::size_t i, const typename std::vector<T>::value_type& value) {
    if (in_place) v[i] = value;
    else v.push_back(value);
}

// Empties v for store_forward and reserves n, unless it is solved in place.
template <class T>
bool prepare_forward(std::vector<T>& v, std::size_t n) {
    if (v.size() == n) return true;
    v.clear();
    v.reserve(n);
    return false;
}

}  // namespace detail

template <class P, class RowFn>
std::optional<Error> solve_tridiagonal_generated(std::size_t n, RowFn&& row, std::vector<P>& x,
                                                 TridiagonalScratch& scratch) {
    if (n == 0)
        return make_error(ErrorCode::invalid, {}, N_("need at least {count} unknowns in a tridiagonal system, got {got}"),
                          {{"count", "1"}, {"got", "0"}});
    std::vector<double>& c = scratch.modified_super;
    c.clear();  // its old values are never read: refilled in row order
    c.reserve(n);
    const bool in_place = detail::prepare_forward(x, n);
    // Forward elimination, fused with the right-hand side.
    double previous_c = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
        const TridiagonalRow<P> r = row(i);
        const double eliminated = i == 0 ? 0.0 : r.sub * previous_c;
        const double pivot = r.diag - eliminated;
        if (detail::is_zero_pivot(pivot, std::abs(r.diag) + std::abs(eliminated))) {
            return detail::zero_pivot_error(i);
        }
        const double inv = 1.0 / pivot;
        previous_c = r.super * inv;
        c.push_back(previous_c);
        detail::store_forward(x, in_place, i, i == 0 ? r.rhs * inv : (r.rhs - r.sub * x[i - 1]) * inv);
    }
    // Back substitution.
    for (std::size_t i = n - 1; i-- > 0;) x[i] = x[i] - c[i] * x[i + 1];
    return std::nullopt;
}

template <class P, class RowFn>
std::optional<Error> solve_tridiagonal_cyclic_generated(std::size_t n, RowFn&& row, std::vector<P>& x,
                                                        TridiagonalScratch& scratch) {
    if (n < 3) {
        return make_error(ErrorCode::invalid, {}, N_("need at least {count} unknowns in a cyclic tridiagonal system, got {got}"),
                          {{"count", "3"}, {"got", std::to_string(n)}});
    }
    std::vector<double>& c = scratch.modified_super;
    std::vector<double>& z = scratch.correction;
    c.clear();  // old values are never read: both are refilled in row order
    c.reserve(n);
    z.clear();
    z.reserve(n);
    const bool in_place = detail::prepare_forward(x, n);
    // A = A' + u v^T with u = (gamma, 0.., bottom_left), v = (1, 0.., top_right / gamma):
    // A' has diag[0] - gamma and diag[n-1] - bottom_left top_right / gamma.
    // gamma = -diag[0] keeps A'[0][0] = 2 diag[0] away from cancellation.
    double gamma = -1.0;
    double top_right = 0.0;  // sub[0], multiplies x[n-1] in row 0
    double previous_c = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
        const TridiagonalRow<P> r = row(i);
        double diag = r.diag;
        double u = 0.0;
        if (i == 0) {
            if (r.diag != 0.0) gamma = -r.diag;
            top_right = r.sub;
            diag -= gamma;
            u = gamma;
        } else if (i == n - 1) {
            diag -= r.super * top_right / gamma;  // r.super is bottom_left, multiplying x[0]
            u = r.super;
        }
        const double eliminated = i == 0 ? 0.0 : r.sub * previous_c;
        const double pivot = diag - eliminated;
        if (detail::is_zero_pivot(pivot, std::abs(diag) + std::abs(eliminated))) return detail::zero_pivot_error(i);
        const double inv = 1.0 / pivot;
        previous_c = r.super * inv;
        c.push_back(previous_c);
        if (i == 0) {
            detail::store_forward(x, in_place, i, r.rhs * inv);
            z.push_back(u * inv);
        } else {
            detail::store_forward(x, in_place, i, (r.rhs - r.sub * x[i - 1]) * inv);
            z.push_back((u - r.sub * z[i - 1]) * inv);
        }
    }
    for (std::size_t i = n - 1; i-- > 0;) {
        x[i] = x[i] - c[i] * x[i + 1];
        z[i] = z[i] - c[i] * z[i + 1];
    }
    const double v_dot_z = z[0] + top_right * z[n - 1] / gamma;
    const double denominator = 1.0 + v_dot_z;
    if (detail::is_zero_pivot(denominator, 1.0 + std::abs(v_dot_z))) {
        return make_error(ErrorCode::invalid, N_("cyclic tridiagonal system is singular (Sherman-Morrison denominator is zero)"));
    }
    const P factor = (x[0] + (top_right / gamma) * x[n - 1]) / denominator;
    for (std::size_t i = 0; i < n; ++i) x[i] = x[i] - z[i] * factor;
    return std::nullopt;
}

}  // namespace splinelab
