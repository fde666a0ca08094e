// Knot vectors: the uniform and open-uniform constructions, span search
// against a linear scan, multiplicities, clamping, and every validation rule.
#include <doctest/doctest.h>

#include <cmath>
#include <random>

#include "math/knots.hpp"

using namespace splinelab;

namespace {

// The definition of the span, by linear scan: the last i in [p, n-1] with
// t_i <= u and t_i < t_(i+1).
std::size_t span_by_scan(const std::vector<double>& t, int p, std::size_t n, double u) {
    std::size_t span = static_cast<std::size_t>(p);
    for (std::size_t i = static_cast<std::size_t>(p); i < n; ++i) {
        if (t[i] <= u && t[i] < t[i + 1]) span = i;
    }
    return span;
}

// A random valid knot vector with repeated knots (multiplicity up to p+1).
std::vector<double> random_knots(int p, std::size_t n, unsigned seed) {
    std::mt19937 rng(seed);
    std::uniform_int_distribution<int> mult(1, p + 1);
    std::uniform_real_distribution<double> step(0.1, 2.0);
    std::vector<double> t;
    double v = -1.0;
    while (t.size() < n + static_cast<std::size_t>(p) + 1) {
        const int k = mult(rng);
        for (int j = 0; j < k && t.size() < n + static_cast<std::size_t>(p) + 1; ++j) t.push_back(v);
        v += step(rng);
    }
    return t;
}

}  // namespace

TEST_CASE("open uniform knots are clamped with equal interior steps") {
    const auto kv = KnotVector::open_uniform(3, 6);
    REQUIRE(kv.ok());
    const std::vector<double> expected{0, 0, 0, 0, 1.0 / 3, 2.0 / 3, 1, 1, 1, 1};
    REQUIRE(kv->size() == expected.size());
    for (std::size_t i = 0; i < expected.size(); ++i) CHECK((*kv)[i] == doctest::Approx(expected[i]).epsilon(1e-15));
    CHECK(kv->domain_begin() == 0.0);
    CHECK(kv->domain_end() == 1.0);
    CHECK(kv->multiplicity(0.0) == 4);
    CHECK(kv->multiplicity(1.0) == 4);
    CHECK(kv->control_count() == 6);
    // The smallest case, one span: the Bezier knot vector.
    const auto bezier = KnotVector::open_uniform(2, 3).value();
    CHECK(bezier.values() == std::vector<double>{0, 0, 0, 1, 1, 1});
}

TEST_CASE("uniform knots have unit spans and domain [0, n-p]") {
    for (int p = 0; p <= kMaxDegree; ++p) {
        const std::size_t n = static_cast<std::size_t>(p) + 5;
        const auto kv = KnotVector::uniform(p, n).value();
        CHECK(kv.size() == n + static_cast<std::size_t>(p) + 1);
        for (std::size_t i = 1; i < kv.size(); ++i) CHECK(kv[i] - kv[i - 1] == 1.0);
        CHECK(kv.domain_begin() == 0.0);
        CHECK(kv.domain_end() == double(n) - double(p));
    }
}

TEST_CASE("find span agrees with a linear scan, multiplicities included") {
    for (int p = 1; p <= kMaxDegree; ++p) {
        for (unsigned seed = 1; seed <= 6; ++seed) {
            const std::size_t n = static_cast<std::size_t>(p) + 1 + seed * 3;
            const auto t = random_knots(p, n, seed * 31 + unsigned(p));
            const auto kv = KnotVector::from_values(t, p, n);
            if (!kv) continue;  // a random draw with an empty domain
            std::mt19937 rng(seed);
            std::uniform_real_distribution<double> uni(kv->domain_begin(), kv->domain_end());
            std::vector<double> us{kv->domain_begin(), kv->domain_end()};
            for (std::size_t i = 0; i < t.size(); ++i)
                if (t[i] >= kv->domain_begin() && t[i] <= kv->domain_end()) us.push_back(t[i]);
            for (int i = 0; i < 200; ++i) us.push_back(uni(rng));
            for (double u : us) {
                const std::size_t span = kv->find_span(u);
                CHECK(span == span_by_scan(t, p, n, u));
                CHECK(t[span] < t[span + 1]);
                CHECK(span >= std::size_t(p));
                CHECK(span < n);
            }
        }
    }
}

TEST_CASE("span search and clamp handle the domain ends, outside values and NaN") {
    // Degree 2, the last interior knot repeated up to the domain end: the last
    // non-empty span must be found, not the empty one.
    const auto kv = KnotVector::from_values({0, 1, 2, 3, 3, 3, 4}, 2, 4).value();
    CHECK(kv.domain_begin() == 2.0);
    CHECK(kv.domain_end() == 3.0);
    CHECK(kv.find_span(3.0) == 2);
    CHECK(kv.find_span(100.0) == 2);
    CHECK(kv.find_span(-100.0) == 2);
    CHECK(kv.find_span(std::nan("")) == 2);
    CHECK(kv.clamp(-5.0) == 2.0);
    CHECK(kv.clamp(5.0) == 3.0);
    CHECK(kv.clamp(2.5) == 2.5);
    CHECK(kv.clamp(std::nan("")) == 2.0);
    CHECK(kv.multiplicity(3.0) == 3);
    CHECK(kv.multiplicity(2.5) == 0);
}

TEST_CASE("interior breakpoints are the distinct knots strictly inside the domain") {
    const auto kv = KnotVector::from_values({0, 0, 0, 0.25, 0.5, 0.5, 0.75, 1, 1, 1}, 2, 7).value();
    CHECK(kv.interior_breakpoints() == std::vector<double>{0.25, 0.5, 0.75});
    CHECK(KnotVector::open_uniform(3, 4).value().interior_breakpoints().empty());
}

TEST_CASE("degree 0 is a valid knot vector: the derivative of a polyline") {
    const auto kv = KnotVector::from_values({0, 1, 2}, 0, 2);
    REQUIRE(kv.ok());
    CHECK(kv->find_span(0.5) == 0);
    CHECK(kv->find_span(1.0) == 1);
    CHECK(kv->find_span(2.0) == 1);
}

TEST_CASE("invalid knot vectors are rejected with a message naming the problem") {
    CHECK(KnotVector::from_values({0, 0, 1, 1}, -1, 2).error() == "degree must be between 0 and 7, got -1");
    CHECK(KnotVector::uniform(8, 20).error() == "degree must be between 0 and 7, got 8");
    CHECK(KnotVector::open_uniform(9, 20).error() == "degree must be between 0 and 7, got 9");
    CHECK(KnotVector::from_values({0, 0, 0, 1, 1, 1}, 3, 2).error() ==
          "need at least 4 control points, got 2 (degree 3)");
    CHECK(KnotVector::open_uniform(3, 3).error() == "need at least 4 control points, got 3 (degree 3)");
    CHECK(KnotVector::from_values({0, 0, 1, 1, 1}, 1, 2).error() ==
          "knot vector has 5 knots, expected 4 (control points + degree + 1)");
    CHECK(KnotVector::from_values({0, 0, std::nan(""), 1}, 1, 2).error() == "knot[2] is not a finite number");
    CHECK(KnotVector::from_values({0, 0, HUGE_VAL, 1}, 1, 2).error() == "knot[2] is not a finite number");
    CHECK(KnotVector::from_values({0, 0, 2, 1, 3}, 1, 3).error() ==
          "knots must be non-decreasing, but knot[3] = 1 < knot[2] = 2");
    CHECK(KnotVector::from_values({0, 0, 0, 0.5, 0.5, 0.5, 0.5, 1, 1, 1}, 2, 7).error() ==
          "knot 0.5 has multiplicity 4, more than degree + 1 = 3");
    CHECK(KnotVector::from_values({0, 0, 0, 1, 1, 1, 1}, 2, 4).error() ==
          "knot 1 has multiplicity 4, more than degree + 1 = 3");
    CHECK(KnotVector::from_values({0, 1, 1, 2}, 1, 2).error() ==
          "knot vector has an empty domain: knot[1] = knot[2] = 1");
}
