// Small helpers shared by the unit tests.
#pragma once

#include <cmath>
#include <random>
#include <utility>
#include <vector>

#include <doctest/doctest.h>
#include <glm/glm.hpp>

namespace splinelab::test {

template <class P>
double distance(const P& a, const P& b) { return glm::length(a - b); }

// Reproducible random points in [-1,1]^d.
template <class P>
std::vector<P> random_points(std::size_t n, unsigned seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    std::vector<P> pts(n);
    for (auto& p : pts)
        for (int i = 0; i < P::length(); ++i) p[i] = u(rng);
    return pts;
}

// Parameters 0, 1/(n-1), ..., 1.
inline std::vector<double> parameters(int n) {
    std::vector<double> ts;
    for (int i = 0; i < n; ++i) ts.push_back(double(i) / double(n - 1));
    return ts;
}

// A dense reference for the solvers under test: Gaussian elimination with
// partial pivoting on a full n x n matrix, one right-hand side.
using Dense = std::vector<std::vector<double>>;

inline std::vector<double> dense_solve(Dense a, std::vector<double> r) {
    const std::size_t n = r.size();
    for (std::size_t k = 0; k < n; ++k) {
        std::size_t best = k;
        for (std::size_t i = k + 1; i < n; ++i)
            if (std::abs(a[i][k]) > std::abs(a[best][k])) best = i;
        std::swap(a[k], a[best]);
        std::swap(r[k], r[best]);
        for (std::size_t i = k + 1; i < n; ++i) {
            const double f = a[i][k] / a[k][k];
            for (std::size_t j = k; j < n; ++j) a[i][j] -= f * a[k][j];
            r[i] -= f * r[k];
        }
    }
    std::vector<double> x(n);
    for (std::size_t k = n; k-- > 0;) {
        double s = r[k];
        for (std::size_t j = k + 1; j < n; ++j) s -= a[k][j] * x[j];
        x[k] = s / a[k][k];
    }
    return x;
}

}  // namespace splinelab::test
