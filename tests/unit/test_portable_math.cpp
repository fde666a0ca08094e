// The trigonometric functions of expressions, built from exactly rounded
// operations only: they agree with the C library to a few units in the last
// place, and give the textbook values.
#include <doctest/doctest.h>

#include <cmath>

#include "exercise/portable_math.hpp"

using namespace splinelab::exercise;

namespace {
constexpr double kPi = 3.14159265358979323846;

// Within about 4 units in the last place of the reference (absolute below 1).
bool close(double got, double want) { return std::abs(got - want) <= 8e-16 * std::max(1.0, std::abs(want)); }
}  // namespace

TEST_CASE("exercise expressions: portable sin, cos and tan agree with the C library") {
    for (int i = -20000; i <= 20000; ++i) {
        const double x = i * 0.00731;  // about ±146, every quadrant many times
        CAPTURE(x);
        REQUIRE(close(portable::sin(x), std::sin(x)));
        REQUIRE(close(portable::cos(x), std::cos(x)));
        // tan's condition grows as 1 + tan²: compared relative to it, away from the poles.
        const double t = std::tan(x);
        if (std::abs(std::cos(x)) > 1e-3) REQUIRE(std::abs(portable::tan(x) - t) <= 1e-15 * (1.0 + t * t));
    }
    CHECK(portable::sin(0.0) == 0.0);
    CHECK(portable::cos(0.0) == 1.0);
    CHECK(close(portable::sin(kPi / 6), 0.5));
    CHECK(close(portable::cos(kPi / 3), 0.5));
    CHECK(close(portable::tan(kPi / 4), 1.0));
    CHECK(close(portable::sin(1e5), std::sin(1e5)));
    CHECK(std::isnan(portable::sin(INFINITY)));
}

TEST_CASE("exercise expressions: portable atan2 agrees with the C library in every quadrant") {
    for (int i = -300; i <= 300; ++i)
        for (int j = -300; j <= 300; j += 7) {
            const double y = i * 0.0137, x = j * 0.0211;
            CAPTURE(y);
            CAPTURE(x);
            REQUIRE(close(portable::atan2(y, x), std::atan2(y, x)));
        }
    CHECK(portable::atan2(0.0, 1.0) == 0.0);
    CHECK(close(portable::atan2(1.0, 1.0), kPi / 4));
    CHECK(close(portable::atan2(1.0, 0.0), kPi / 2));
    CHECK(close(portable::atan2(0.0, -1.0), kPi));
    CHECK(close(portable::atan2(-1.0, -1.0), -3 * kPi / 4));
    CHECK(close(portable::atan2(1e-300, 1e300), 0.0));
}
