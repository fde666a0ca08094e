// The numbers the panel shows are written with one minus sign, U+2212, as
// the announcements write them: in the result tables, the demos' own panel
// lines and a plot's values at its marker. (Editable fields keep the
// keyboard's hyphen: ImGui prints and reads them with one printf format.)
#include <string>

#include <doctest/doctest.h>
#include <imgui.h>

#include "ui/demo.hpp"
#include "ui/result_table.hpp"
#include "ui_harness.hpp"

using namespace splinelab;
using splinelab::test::UiHarness;

namespace {

// Where `text` writes a number with the keyboard's hyphen ("-1.5", "1e-05");
// npos when it writes none. A hyphen between words ("Catmull-Rom", "P0-P1")
// is not a minus sign.
std::size_t ascii_minus_number(const std::string& text) {
    const auto digit = [](char c) { return c >= '0' && c <= '9'; };
    const auto letter = [](char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z'); };
    for (std::size_t i = 0; i + 1 < text.size(); ++i) {
        if (text[i] != '-' || !(digit(text[i + 1]) || text[i + 1] == '.')) continue;
        const char before = i > 0 ? text[i - 1] : ' ';
        const bool exponent = (before == 'e' || before == 'E') && i > 1 && digit(text[i - 2]);
        if (exponent || !(letter(before) || digit(before))) return i;
    }
    return std::string::npos;
}

}  // namespace

TEST_CASE("format_cell writes U+2212 for the number's minus and keeps the text around it") {
    CHECK(ui::format_cell(-1.5, "%.2f") == "\u22121.50");
    CHECK(ui::format_cell(-0.25, "p(%.2f)") == "p(\u22120.25)");
    CHECK(ui::format_cell(-12.5, "%.1f%%") == "\u221212.5%");
    CHECK(ui::format_cell(-2.0, "%.2f s") == "\u22122.00 s");
    CHECK(ui::format_cell(-0.5, "Catmull-Rom %.2f") == "Catmull-Rom \u22120.50");
    CHECK(ui::format_cell(1.5e-7, "%.1e") == "1.5e\u221207");
    CHECK(ui::format_cell(-0.001, "%.2f") == "0.00");  // never "−0.00"
    CHECK(ui::format_cell(3.0, "%.0f°") == "3°");
    CHECK(ui::format_cell(0.125) == "0.125");
    CHECK(ascii_minus_number("x -1.50") == 2u);
    CHECK(ascii_minus_number("1e-05") == 2u);
    CHECK(ascii_minus_number("Catmull-Rom, P0-P1, \u22121.50") == std::string::npos);
}

TEST_CASE("no table and no panel line of any demo writes a number with the keyboard's hyphen") {
    int negatives = 0;
    for (const auto* info : ui::DemoRegistry::instance().list()) {
        UiHarness ui(info->id);
        ui.frames(2);
        for (const ui::ResultTable& t : ui.app().demo().tables()) {
            std::string cells = t.caption;
            for (const std::string& c : t.columns) cells += " | " + c;
            for (const auto& row : t.rows)
                for (const std::string& c : row) cells += " | " + c;
            INFO(info->id << ", table " << t.id << ": " << cells);
            CHECK(ascii_minus_number(cells) == std::string::npos);
            negatives += cells.find("\u2212") != std::string::npos;
        }
        const std::string panel = ui.demo_panel_text();
        INFO(info->id << "'s panel: " << panel);
        CHECK(ascii_minus_number(panel) == std::string::npos);
        negatives += panel.find("\u2212") != std::string::npos;
    }
    CHECK(negatives >= 3);  // the camera keys' table, Hermite's H₃ at its marker, ... do show negative numbers
}

TEST_CASE("Hermite's plot writes its negative basis value at the marker with U+2212") {
    UiHarness ui("hermite");
    ui.frames(2);
    // H₃(t) = t³ − t² is negative inside (0, 1), where the marker starts.
    const std::string panel = ui.demo_panel_text();
    CHECK(panel.find("3: \u2212") != std::string::npos);
}

TEST_CASE("the font atlas draws U+2212") {
    UiHarness ui("bezier");
    ui.frames(1);  // the atlas for the default scale
    const ImFont* font = ImGui::GetIO().Fonts->Fonts[0];
    REQUIRE(font != nullptr);
    CHECK(font->FindGlyphNoFallback(0x2212) != nullptr);
}
