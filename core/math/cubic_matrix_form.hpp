// The matrix form of a cubic segment, shared by the Hermite, Bezier and
// uniform B-spline bases:
//
//   p(t) = [t^3 t^2 t 1] M G,   t in [0,1]
//
// with M the basis matrix (given row by row) and G the four geometry entries
// (points, or points and tangents). Kept beside the blending evaluations as an
// independent second algorithm for cross-checking them.
#pragma once

#include <array>
#include <cstddef>

namespace splinelab {

using CubicBasisMatrix = std::array<std::array<double, 4>, 4>;

template <class P>
P evaluate_matrix_form(const CubicBasisMatrix& m, const std::array<P, 4>& geometry, double t) {
    const std::array<double, 4> powers{t * t * t, t * t, t, 1.0};
    P p(0.0);
    for (std::size_t col = 0; col < 4; ++col) {
        double weight = 0.0;  // ([t^3 t^2 t 1] M)_col
        for (std::size_t row = 0; row < 4; ++row) weight += powers[row] * m[row][col];
        p += weight * geometry[col];
    }
    return p;
}

}  // namespace splinelab
