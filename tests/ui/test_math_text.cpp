// Inline math of the exercises' texts as the panel and the mirror show it.
#include <doctest/doctest.h>

#include "ui/math_text.hpp"

using splinelab::ui::math_text;

TEST_CASE("math_text: sub- and superscripts, Greek, operators and fractions") {
    CHECK(math_text("$P_1$") == "P₁");
    CHECK(math_text("$P_{12}$") == "P₁₂");
    CHECK(math_text("$P_i - P_{i+1}$") == "Pᵢ − Pᵢ₊₁");
    CHECK(math_text("$t^2$ and $t^{n-1}$") == "t² and tⁿ⁻¹");
    CHECK(math_text("$p'(0) = 3(P_1 - P_0)$") == "p′(0) = 3(P₁ − P₀)");
    CHECK(math_text("$p^\\prime(0)$") == "p′(0)");
    CHECK(math_text("$\\alpha \\cdot \\beta$") == "α · β");
    CHECK(math_text("$a \\le b \\ge c \\ne d \\times e$") == "a ≤ b ≥ c ≠ d × e");
    CHECK(math_text("$\\frac{1}{2}$") == "1/2");
    CHECK(math_text("$\\frac{n+1}{2}$") == "(n+1)/2");
    CHECK(math_text("$\\frac{\\pi}{4}$") == "π/4");
    CHECK(math_text("$\\sqrt{2}$") == "√2");
}

TEST_CASE("math_text: only the $ spans change; what has no Unicode form stays readable") {
    CHECK(math_text("Move P_1 to (1, 2).") == "Move P_1 to (1, 2).");
    CHECK(math_text("It costs \\$5, and $x_0$ is the start.") == "It costs $5, and x₀ is the start.");
    CHECK(math_text("$w_q$") == "w_q");          // no subscript q in Unicode
    CHECK(math_text("$w_{qb}$") == "w_(qb)");
    CHECK(math_text("$N_{i,p}(u)$") == "N_(i,p)(u)");
    CHECK(math_text("$\\unknown x$") == "unknown x");
    CHECK(math_text("$a}b$") == "a}b");          // a stray brace is kept, not lost
    CHECK(math_text("$x_$") == "x_");
    CHECK(math_text("unclosed $t^2") == "unclosed t²");
    CHECK(math_text("") == "");
}
