// Inline math in an exercise's texts ("$P_1 - P_0$", "$t^2$", "$\alpha$")
// as plain Unicode for the panel and the accessible mirror: ImGui draws no
// TeX, and a screen reader reads "P₁ − P₀" where it would spell out
// "P underscore 1". Only the small vocabulary the prompts use is converted;
// anything else is kept readable rather than dropped.
#pragma once

#include <string>

namespace splinelab::ui {

// `text` with each $…$ span converted (outside the spans only "\$" becomes
// "$"): P_1 -> P₁, P_{12} -> P₁₂, t^2 -> t², t^{n-1} -> tⁿ⁻¹, \alpha -> α,
// \cdot -> ·, \le -> ≤, \ge -> ≥, \ne -> ≠, \times -> ×, \prime -> ′,
// \frac{a}{b} -> a/b ((a+1)/b for a compound part), - -> − (U+2212).
// A sub- or superscript with a character that has no Unicode form is
// written as _(…) or ^(…).
std::string math_text(const std::string& text);

}  // namespace splinelab::ui
