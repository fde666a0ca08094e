// WCAG 2.1 contrast of the theme tables (WCAG criteria 1.4.3 and 1.4.11):
// text at least 4.5:1, curves, handles and the focus ring at least 3:1
// against the canvas background, in both themes. Contrast ratio per WCAG:
// (L1 + 0.05) / (L2 + 0.05) with L the relative luminance of the sRGB colour.
#include <algorithm>
#include <cmath>
#include <ios>

#include <doctest/doctest.h>

#include "ui/theme.hpp"

using namespace splinelab;

namespace {

double linear(unsigned channel) {
    const double c = channel / 255.0;
    return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4);
}

// An opaque colour, or one with alpha composited over `under` first.
double luminance(ImU32 c, ImU32 under) {
    const auto ch = [](ImU32 v, int shift) { return (v >> shift) & 0xFFu; };
    const double a = ch(c, IM_COL32_A_SHIFT) / 255.0;
    double rgb[3];
    for (int k = 0; k < 3; ++k) {
        const int shift = k == 0 ? IM_COL32_R_SHIFT : k == 1 ? IM_COL32_G_SHIFT : IM_COL32_B_SHIFT;
        rgb[k] = a * ch(c, shift) + (1 - a) * ch(under, shift);
    }
    const double r = linear(unsigned(std::lround(rgb[0]))), g = linear(unsigned(std::lround(rgb[1]))),
                 b = linear(unsigned(std::lround(rgb[2])));
    return 0.2126 * r + 0.7152 * g + 0.0722 * b;
}

double contrast(ImU32 fg, ImU32 bg) {
    const double a = luminance(fg, bg), b = luminance(bg, bg);
    return (std::max(a, b) + 0.05) / (std::min(a, b) + 0.05);
}

}  // namespace

TEST_CASE("contrast ratio: the WCAG formula's fixed points") {
    CHECK(contrast(IM_COL32(0, 0, 0, 255), IM_COL32(255, 255, 255, 255)) == doctest::Approx(21.0));
    CHECK(contrast(IM_COL32(90, 90, 90, 255), IM_COL32(90, 90, 90, 255)) == doctest::Approx(1.0));
    // #767676 on white is the classic just-passing grey: 4.54:1.
    CHECK(contrast(IM_COL32(0x76, 0x76, 0x76, 255), IM_COL32(255, 255, 255, 255)) == doctest::Approx(4.54).epsilon(0.01));
}

TEST_CASE("both themes: text 4.5:1, curves, handles and the focus ring 3:1 on the canvas") {
    for (bool dark : {false, true}) {
        const ui::Theme t = ui::make_theme(dark);
        INFO((dark ? "dark" : "light"));
        const ImU32 bg = t.background;
        CHECK(contrast(t.text, bg) >= 4.5);
        CHECK(contrast(t.muted_text, bg) >= 4.5);
        CHECK(contrast(t.notice_text, t.notice_fill) >= 4.5);
        for (ImU32 c : {t.curve, t.polygon, t.point, t.point_hover, t.point_active, t.tangent, t.marker,
                        t.focus_ring, t.hull_edge}) {
            INFO("colour " << std::hex << c);
            CHECK(contrast(c, bg) >= 3.0);
        }
        for (std::size_t i = 0; i < t.series.size(); ++i) {
            INFO("series " << i);
            CHECK(contrast(t.series[i], bg) >= 3.0);
        }
    }
}
