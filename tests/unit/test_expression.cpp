// "= expression" numbers of an exercise: the grammar, the functions, and
// errors that say what and where.
#include <doctest/doctest.h>

#include <cmath>
#include <string>

#include "exercise/expression.hpp"

using namespace splinelab::exercise;

namespace {

double value(const std::string& text, const Variables& v = {}) {
    auto r = evaluate_expression(text, v);
    REQUIRE_MESSAGE(r.ok(), text, ": ", r.error());
    return r.value();
}

std::string error(const std::string& text, const Variables& v = {}) {
    auto r = evaluate_expression(text, v);
    REQUIRE_MESSAGE(!r.ok(), text, " gave ", r.ok() ? r.value() : 0.0);
    return r.error();
}

}  // namespace

TEST_CASE("exercise expressions: precedence, associativity and signs") {
    CHECK(value("1 + 2 * 3") == 7);
    CHECK(value("(1 + 2) * 3") == 9);
    CHECK(value("8 / 4 / 2") == 1);
    CHECK(value("10 - 4 - 3") == 3);
    CHECK(value("2 ^ 3 ^ 2") == 512);  // right-associative: 2^(3^2)
    CHECK(value("-2 ^ 2") == -4);      // the sign applies to the power
    CHECK(value("2 ^ -1") == 0.5);
    CHECK(value("--3") == 3);
    CHECK(value("+4") == 4);
    CHECK(value("-(1 + 1) * 2") == -4);
}

TEST_CASE("exercise expressions: numbers as written") {
    CHECK(value("0.25") == 0.25);
    CHECK(value(".5") == 0.5);
    CHECK(value("5.") == 5);
    CHECK(value("1e3") == 1000);
    CHECK(value("2.5E-1") == 0.25);
    CHECK(value("007") == 7);
    CHECK(value("  3\t") == 3);
}

TEST_CASE("exercise expressions: variables, pi and the functions") {
    const Variables v = {{"tx", -1.5}, {"a_2", 4}};
    CHECK(value("tx / 3", v) == -0.5);
    CHECK(value("-(a_2 + 1) * 2", v) == -10);
    CHECK(value("pi") == doctest::Approx(3.14159265358979));
    CHECK(value("sqrt(2) / 2") == doctest::Approx(std::sqrt(0.5)));
    CHECK(value("abs(tx)", v) == 1.5);
    CHECK(value("min(3, -1, 2)") == -1);
    CHECK(value("max(3, -1, 2)") == 3);
    CHECK(value("sin(pi / 2)") == doctest::Approx(1));
    CHECK(value("cos(0)") == 1);
    CHECK(value("tan(pi / 4)") == doctest::Approx(1));
    CHECK(value("atan2(1, 1)") == doctest::Approx(std::atan(1.0)));
    CHECK(value("floor(-1.5)") == -2);
    CHECK(value("round(2.5)") == 3);
    CHECK(value("round(-2.5)") == -3);  // halves away from zero, on every platform
}

TEST_CASE("exercise expressions: errors name what is wrong and where") {
    CHECK(error("q + 1") == "unknown variable \"q\" at 1");
    CHECK(error("1 + q", {{"tx", 1}}) == "unknown variable \"q\" at 5");
    CHECK(error("(1 + 2") == "expected ')' at 7");
    CHECK(error("sqrt(2") == "expected ')' at 7");
    CHECK(error("1 +") == "expected a number, a name or '(' at 4");
    CHECK(error("1 2") == "unexpected '2' at 3");
    CHECK(error("2 # 3") == "unexpected '#' at 3");
    CHECK(error("foo(1)") == "unknown function \"foo\" at 1");
    CHECK(error("atan2(1)") == "atan2 takes 2 arguments, got 1 at 1");
    CHECK(error("1 + sqrt(1, 2)") == "sqrt takes 1 argument, got 2 at 5");
    CHECK(error("min(1)") == "min takes 2 to 16 arguments, got 1 at 1");
    CHECK(error("") == "expected a number, a name or '(' at 1");
    CHECK(error(".") == "expected a digit at 2");
}

TEST_CASE("exercise expressions: values that are not finite are refused") {
    CHECK(error("1 / 0") == "the expression's value is not finite");
    CHECK(error("sqrt(-1)") == "the expression's value is not finite");
    CHECK(error("10 ^ 400") == "the expression's value is not finite");
}

TEST_CASE("exercise expressions: the length and the nesting are bounded") {
    const std::string at_limit = "1" + std::string(198, ' ') + "2";  // 200 characters
    CHECK(error(at_limit) == "unexpected '2' at 200");                 // read, then refused for its content
    CHECK(error(std::string(201, '1')).find("201 characters long, more than the limit of 200") != std::string::npos);
    CHECK(value(std::string(32, '(') + "1" + std::string(32, ')')) == 1);
    CHECK(error(std::string(40, '(') + "1" + std::string(40, ')')).find("nests more than 32 levels") != std::string::npos);
    CHECK(value(std::string(30, '-') + "1") == 1);
    CHECK(error(std::string(60, '-') + "1").find("nests more than 32 levels") != std::string::npos);
}
