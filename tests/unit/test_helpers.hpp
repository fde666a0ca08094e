// Small helpers shared by the unit tests.
#pragma once

#include <random>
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

}  // namespace splinelab::test
