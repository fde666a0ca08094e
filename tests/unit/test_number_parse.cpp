// Numbers typed by a person read back as what the pages show: the U+2212
// minus of decimal_text and the keyboard's hyphen give the same value.
#include <doctest/doctest.h>

#include <cmath>

#include "math/number_parse.hpp"
#include "math/number_text.hpp"

using splinelab::decimal_text;
using splinelab::parse_decimal_text;

TEST_CASE("a typed number reads with either minus sign") {
    CHECK(parse_decimal_text("-1.5") == -1.5);
    CHECK(parse_decimal_text("\u22121.5") == -1.5);
    CHECK(parse_decimal_text(" 2e\u22123 ") == 2e-3);
    CHECK(parse_decimal_text("+0.25") == 0.25);
    CHECK(parse_decimal_text("7") == 7.0);
}

TEST_CASE("a typed number is nothing when it is not one whole finite number") {
    for (const char* text : {"", "  ", "1.5 cm", "x", "\u2212", "--1", "1,5", "inf", "nan", "1e999", "\u2212\u22121"})
        CHECK_MESSAGE(!parse_decimal_text(text), text);
}

TEST_CASE("what decimal_text shows reads back to the number at its precision") {
    for (const double v : {-1234.5678, -0.004, -1.0, 0.0, 0.5, 98765.4321}) {
        const auto back = parse_decimal_text(decimal_text(v, 3));
        REQUIRE(back);
        CHECK(std::abs(*back - v) <= 0.0005 + 1e-12);
    }
}
