// A number as the panel and the announcements show it: one minus sign,
// U+2212 (what a screen reader says as "minus"), for the sign and for an
// exponent, and no minus on a value that rounds to zero.
#include <doctest/doctest.h>

#include <cstdio>
#include <cstdlib>
#include <limits>

#include "math/number_parse.hpp"
#include "math/number_text.hpp"

using splinelab::decimal_text;
using splinelab::minus_sign_text;
using splinelab::parse_decimal_text;

TEST_CASE("printf's minus becomes U+2212, in the sign and in the exponent") {
    CHECK(minus_sign_text("-1.50") == "\u22121.50");
    CHECK(minus_sign_text("1.5e-07") == "1.5e\u221207");
    CHECK(minus_sign_text("-2.5e-03") == "\u22122.5e\u221203");
    CHECK(minus_sign_text("-inf") == "\u2212inf");
    CHECK(minus_sign_text("0.25") == "0.25");
    CHECK(minus_sign_text("1e+06") == "1e+06");
    CHECK(minus_sign_text("") == "");
}

TEST_CASE("a value that rounds to zero has no sign") {
    CHECK(minus_sign_text("-0.00") == "0.00");
    CHECK(minus_sign_text("-0") == "0");
    CHECK(minus_sign_text("-0.000e+00") == "0.000e+00");
    CHECK(minus_sign_text("-nan") == "nan");
    CHECK(decimal_text(-0.001, 2) == "0.00");
    CHECK(decimal_text(-0.006, 2) == "\u22120.01");
    CHECK(decimal_text(std::numeric_limits<double>::quiet_NaN(), 2) == "undefined");
}

TEST_CASE("what minus_sign_text shows reads back as the number printf wrote") {
    char buf[32];
    for (const double v : {-1234.5678, -0.004, -1e-9, 3.25e-12, 0.5}) {
        std::snprintf(buf, sizeof buf, "%.3g", v);
        const auto back = parse_decimal_text(minus_sign_text(buf));
        REQUIRE(back);
        CHECK(*back == doctest::Approx(std::strtod(buf, nullptr)));
    }
}
