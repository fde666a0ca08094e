// Tridiagonal solvers (Thomas, cyclic Sherman-Morrison) against a dense
// Gaussian elimination with partial pivoting written here, plus residuals and
// every error path.
#include <doctest/doctest.h>

#include <cmath>
#include <random>

#include "math/tridiagonal.hpp"
#include "test_helpers.hpp"

using namespace splinelab;
using splinelab::test::Dense;
using splinelab::test::dense_solve;

namespace {

struct Bands {
    std::vector<double> sub, diag, super;
};

// Random diagonally dominant bands, the kind spline systems produce.
Bands random_bands(std::size_t n, unsigned seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    Bands b{std::vector<double>(n), std::vector<double>(n), std::vector<double>(n)};
    for (std::size_t i = 0; i < n; ++i) {
        b.sub[i] = u(rng);
        b.super[i] = u(rng);
        b.diag[i] = (std::abs(b.sub[i]) + std::abs(b.super[i]) + 0.5) * (u(rng) < 0 ? -1.0 : 1.0);
    }
    return b;
}

Dense dense_matrix(const Bands& b, bool cyclic) {
    const std::size_t n = b.diag.size();
    Dense a(n, std::vector<double>(n, 0.0));
    for (std::size_t i = 0; i < n; ++i) {
        a[i][i] = b.diag[i];
        if (i > 0) a[i][i - 1] = b.sub[i];
        if (i + 1 < n) a[i][i + 1] = b.super[i];
    }
    if (cyclic) {
        a[0][n - 1] += b.sub[0];
        a[n - 1][0] += b.super[n - 1];
    }
    return a;
}

template <class P>
void check_against_dense(std::size_t n, unsigned seed, bool cyclic) {
    const Bands b = random_bands(n, seed);
    const auto rhs = splinelab::test::random_points<P>(n, seed + 100);
    const auto x = cyclic ? solve_tridiagonal_cyclic(b.sub, b.diag, b.super, rhs)
                          : solve_tridiagonal(b.sub, b.diag, b.super, rhs);
    REQUIRE(x.ok());
    REQUIRE(x->size() == n);
    const Dense a = dense_matrix(b, cyclic);
    for (int c = 0; c < P::length(); ++c) {
        std::vector<double> column(n);
        for (std::size_t i = 0; i < n; ++i) column[i] = rhs[i][c];
        const auto expected = dense_solve(a, column);
        for (std::size_t i = 0; i < n; ++i) CHECK((*x)[i][c] == doctest::Approx(expected[i]).epsilon(1e-11));
    }
}

}  // namespace

TEST_CASE_TEMPLATE("Thomas algorithm agrees with dense Gaussian elimination", P, glm::dvec2, glm::dvec3) {
    for (std::size_t n : {1u, 2u, 3u, 7u, 40u}) check_against_dense<P>(n, unsigned(n), false);
}

TEST_CASE_TEMPLATE("cyclic solver agrees with dense Gaussian elimination", P, glm::dvec2, glm::dvec3) {
    for (std::size_t n : {3u, 4u, 9u, 50u}) check_against_dense<P>(n, unsigned(n) + 7, true);
}

TEST_CASE("scalar right-hand side: residual of a long system is tiny") {
    const std::size_t n = 2000;
    const Bands b = random_bands(n, 5);
    std::vector<double> rhs(n);
    for (std::size_t i = 0; i < n; ++i) rhs[i] = std::sin(double(i));
    for (bool cyclic : {false, true}) {
        const auto x = cyclic ? solve_tridiagonal_cyclic(b.sub, b.diag, b.super, rhs)
                              : solve_tridiagonal(b.sub, b.diag, b.super, rhs);
        REQUIRE(x.ok());
        const auto& v = *x;
        for (std::size_t i = 0; i < n; ++i) {
            const std::size_t prev = i == 0 ? n - 1 : i - 1;
            const std::size_t next = i + 1 == n ? 0 : i + 1;
            double lhs = b.diag[i] * v[i];
            if (i > 0 || cyclic) lhs += b.sub[i] * v[prev];
            if (i + 1 < n || cyclic) lhs += b.super[i] * v[next];
            CHECK(lhs == doctest::Approx(rhs[i]).epsilon(1e-12).scale(1.0));
        }
    }
}

TEST_CASE("in-place solves reuse scratch and give the same answer") {
    const Bands b = random_bands(30, 3);
    const auto rhs = splinelab::test::random_points<glm::dvec2>(30, 4);
    TridiagonalScratch scratch;
    auto x1 = rhs;
    REQUIRE_FALSE(solve_tridiagonal_in_place(b.sub, b.diag, b.super, x1, scratch).has_value());
    auto x2 = rhs;
    REQUIRE_FALSE(solve_tridiagonal_cyclic_in_place(b.sub, b.diag, b.super, x2, scratch).has_value());
    auto x3 = rhs;
    REQUIRE_FALSE(solve_tridiagonal_in_place(b.sub, b.diag, b.super, x3, scratch).has_value());
    const auto ref = solve_tridiagonal(b.sub, b.diag, b.super, rhs).value();
    const auto ref_cyclic = solve_tridiagonal_cyclic(b.sub, b.diag, b.super, rhs).value();
    for (std::size_t i = 0; i < 30; ++i) {
        CHECK(x1[i] == ref[i]);
        CHECK(x3[i] == ref[i]);
        CHECK(x2[i] == ref_cyclic[i]);
    }
    // The cyclic corners matter: the two solutions differ.
    CHECK(glm::length(ref[0] - ref_cyclic[0]) > 1e-6);
}

TEST_CASE("singular and malformed systems are reported") {
    // Zero leading pivot.
    const auto zero = solve_tridiagonal<double>({0, 1}, {0, 1}, {1, 0}, {1, 1});
    CHECK_FALSE(zero.ok());
    CHECK(zero.error() == "tridiagonal system is singular (zero pivot in row 0)");
    // Two equal rows [1 1; 1 1]: the pivot of row 1 cancels to zero.
    const auto equal_rows = solve_tridiagonal<glm::dvec2>({0, 1}, {1, 1}, {1, 0}, {{1, 2}, {3, 4}});
    CHECK_FALSE(equal_rows.ok());
    CHECK(equal_rows.error() == "tridiagonal system is singular (zero pivot in row 1)");
    // NaN coefficient gives a non-finite pivot, not a NaN solution.
    const auto nan = solve_tridiagonal<double>({0, 1}, {1, std::nan("")}, {1, 0}, {1, 1});
    CHECK(nan.error() == "tridiagonal system is singular (zero pivot in row 1)");
    // The periodic second-difference matrix (every row 1 -2 1) has the constants in its kernel.
    const std::vector<double> ones(5, 1.0), twos(5, -2.0);
    const auto periodic = solve_tridiagonal_cyclic<double>(ones, twos, ones, std::vector<double>(5, 1.0));
    CHECK_FALSE(periodic.ok());
    CHECK(periodic.error().find("cyclic tridiagonal system is singular") == 0);
    // ...while the same bands without the corners are regular.
    CHECK(solve_tridiagonal<double>(ones, twos, ones, std::vector<double>(5, 1.0)).ok());

    const auto mismatch = solve_tridiagonal<double>({0, 0}, {1, 1, 1}, {0, 0, 0}, {1, 1, 1});
    CHECK(mismatch.error() == "tridiagonal system has mismatched sizes (sub 2, diag 3, super 3, rhs 3)");
    const auto empty = solve_tridiagonal<double>({}, {}, {}, {});
    CHECK(empty.error() == "need at least 1 unknowns in a tridiagonal system, got 0");
    const auto small = solve_tridiagonal_cyclic<double>({1, 1}, {4, 4}, {1, 1}, {1, 1});
    CHECK(small.error() == "need at least 3 unknowns in a cyclic tridiagonal system, got 2");
}

TEST_CASE("generated rows: each row is asked for once, in order, and matches the stored bands") {
    const Bands b = random_bands(12, 8);
    const auto rhs = splinelab::test::random_points<glm::dvec3>(12, 9);
    for (bool cyclic : {false, true}) {
        std::vector<std::size_t> asked;
        const auto row = [&](std::size_t i) {
            asked.push_back(i);
            return TridiagonalRow<glm::dvec3>{b.sub[i], b.diag[i], b.super[i], rhs[i]};
        };
        TridiagonalScratch scratch;
        std::vector<glm::dvec3> x;
        const auto e = cyclic ? solve_tridiagonal_cyclic_generated(12, row, x, scratch)
                              : solve_tridiagonal_generated(12, row, x, scratch);
        REQUIRE_FALSE(e.has_value());
        REQUIRE(asked.size() == 12);
        for (std::size_t i = 0; i < 12; ++i) CHECK(asked[i] == i);
        const auto ref = cyclic ? solve_tridiagonal_cyclic(b.sub, b.diag, b.super, rhs).value()
                                : solve_tridiagonal(b.sub, b.diag, b.super, rhs).value();
        for (std::size_t i = 0; i < 12; ++i) CHECK(x[i] == ref[i]);
    }
    std::vector<double> x;
    TridiagonalScratch scratch;
    const auto none = [](std::size_t) { return TridiagonalRow<double>{0, 1, 0, 1}; };
    CHECK(solve_tridiagonal_generated(0, none, x, scratch)->message ==
          "need at least 1 unknowns in a tridiagonal system, got 0");
    CHECK(solve_tridiagonal_cyclic_generated(2, none, x, scratch)->message ==
          "need at least 3 unknowns in a cyclic tridiagonal system, got 2");
}
