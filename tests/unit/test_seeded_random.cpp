// Spline Lab's own generator for seeded variants. The expected numbers were
// computed independently (SplitMix64 and FNV-1a written out in Python from
// their published definitions), not taken from this code's output.
#include <doctest/doctest.h>

#include <cmath>
#include <set>

#include "exercise/seeded_random.hpp"

using namespace splinelab::exercise;

TEST_CASE("exercise seeds: SplitMix64 gives the published sequence for a seed") {
    SeededRandom random(1234567);
    CHECK(random.next() == 6457827717110365317ull);
    CHECK(random.next() == 3203168211198807973ull);
    CHECK(random.next() == 9817491932198370423ull);
    SeededRandom zero(0);
    CHECK(zero.next() == 16294208416658607535ull);  // 0xE220A8397B1DCDAF, SplitMix64's first output from 0
    CHECK(zero.next() == 7960286522194355700ull);
}

TEST_CASE("exercise seeds: unit() is the top 53 bits of next() over 2^53: in [0, 1) and exact") {
    SeededRandom random(1234567);
    CHECK(random.unit() == 0.3500795420214081);
    CHECK(random.unit() == 0.17364409667091263);
    CHECK(random.unit() == 0.5322073040624192);
    SeededRandom many(99);
    for (int i = 0; i < 10000; ++i) {
        const double u = many.unit();
        REQUIRE(u >= 0.0);
        REQUIRE(u < 1.0);
    }
}

TEST_CASE("exercise seeds: in_steps draws min + k * step within [min, max], every k reachable") {
    SeededRandom random(1234567);
    CHECK(random.in_steps(-3, 3, 1.5) == -1.5);  // floor(0.35008 * 5) = 1
    CHECK(random.in_steps(3, 6, 1.5) == 3.0);    // floor(0.17364 * 3) = 0
    CHECK(random.in_steps(2, 5, 0) == 2.0 + 3.0 * 0.5322073040624192);

    SeededRandom draws(7);
    std::set<double> seen;
    for (int i = 0; i < 2000; ++i) {
        const double v = draws.in_steps(-3, 3, 1.5);
        REQUIRE(v >= -3.0);
        REQUIRE(v <= 3.0);
        REQUIRE(std::fmod(v + 3.0, 1.5) == 0.0);
        seen.insert(v);
    }
    CHECK(seen == std::set<double>{-3, -1.5, 0, 1.5, 3});
    // A range that is not a whole number of steps stops at the last step inside it.
    for (int i = 0; i < 200; ++i) REQUIRE(draws.in_steps(0, 1, 0.3) <= 0.9 + 1e-12);
    // step 0: any value in [min, max); an empty range gives min.
    for (int i = 0; i < 200; ++i) {
        const double v = draws.in_steps(1, 2, 0);
        REQUIRE(v >= 1.0);
        REQUIRE(v < 2.0);
    }
    CHECK(draws.in_steps(4, 4, 1) == 4.0);
}

TEST_CASE("exercise seeds: a text seed is FNV-1a 64 of its bytes, masked to 53 bits") {
    CHECK(seed_from_text("") == (0xCBF29CE484222325ull & kMaxSeed));  // the offset basis
    CHECK(seed_from_text("a") == (0xAF63DC4C8601EC8Cull & kMaxSeed));  // the reference value of "a"
    CHECK(seed_from_text("learner-42") == 7030175386564055ull);
    // The SCORM run-time hashes cmi.core.student_id in JavaScript (web/site/scorm-runtime.js);
    // tests/browser/scorm_runtime.mjs pins the same value there.
    CHECK(seed_from_text("student-42") == 5705494848953105ull);
    CHECK(seed_from_text("learner-42") != seed_from_text("learner-43"));
    CHECK(kMaxSeed == 9007199254740991ull);
}
