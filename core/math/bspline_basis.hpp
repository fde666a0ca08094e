// B-spline basis functions by the Cox-de Boor recursion
//
//   N_(i,0)(u) = 1 if t_i <= u < t_(i+1), else 0
//   N_(i,p)(u) = (u - t_i) / (t_(i+p) - t_i) N_(i,p-1)(u)
//              + (t_(i+p+1) - u) / (t_(i+p+1) - t_(i+1)) N_(i+1,p-1)(u)     (0/0 := 0)
//
// On span i (t_i <= u < t_(i+1)) only N_(i-p,p) .. N_(i,p) are non-zero (local
// support), so the recursion is run as one triangle over those p+1 values
// (The NURBS Book, A2.2), and its derivatives by A2.3:
//   N'_(i,p) = p N_(i,p-1) / (t_(i+p) - t_i) - p N_(i+1,p-1) / (t_(i+p+1) - t_(i+1)).
// All values are taken at knots.clamp(u), like curve evaluation.
#pragma once

#include <array>
#include <cstddef>
#include <vector>

#include "knots.hpp"

namespace splinelab {

// values[j] = N_(span-p+j, p)(u), j = 0..p; entries above p are zero.
using BasisValues = std::array<double, kMaxDegree + 1>;
// derivatives[k][j] = d^k/du^k N_(span-p+j, p)(u) for k = 0..kMaxDegree;
// orders above p are zero.
using BasisDerivatives = std::array<BasisValues, kMaxDegree + 1>;

// Precondition: span == knots.find_span(u).
BasisValues cox_de_boor_basis(const KnotVector& knots, std::size_t span, double u);
// Orders 0..max_order (clamped to 0..kMaxDegree).
BasisDerivatives cox_de_boor_basis_derivatives(const KnotVector& knots, std::size_t span, double u, int max_order);

// Every N_(i,p)(u), i = 0..n-1, zeros included: what a plot of the basis needs.
std::vector<double> all_basis_values(const KnotVector& knots, double u);

}  // namespace splinelab
