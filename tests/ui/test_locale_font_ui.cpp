// The font follows the locale: the atlas gets exactly the glyphs the
// locale's catalog uses (cut at build time from Nanum Gothic for Korean),
// English carries no Hangul at all, and Korean text wraps inside the panel
// at spaces, or between syllables when one word is wider than the line.
#include <string>

#include <doctest/doctest.h>
#include <imgui.h>
#include <imgui_internal.h>

#include "i18n/catalog.hpp"
#include "locale_files.hpp"
#include "ui_harness.hpp"

using namespace splinelab;
using splinelab::test::UiHarness;

namespace {

// The code points of a UTF-8 text.
std::vector<unsigned> code_points(const std::string& text) {
    std::vector<unsigned> out;
    const char* s = text.c_str();
    const char* end = s + text.size();
    while (s < end) {
        unsigned c = 0;
        const int n = ImTextCharFromUtf8(&c, s, end);
        if (n <= 0) break;
        out.push_back(c);
        s += n;
    }
    return out;
}

// The break points ImGui's wrapping picks for `text` at `width` pixels: each
// must start a character (never inside a syllable's UTF-8 bytes).
std::vector<const char*> wrap_points(const std::string& text, float width) {
    ImFont* font = ImGui::GetFont();
    std::vector<const char*> out;
    const char* s = text.c_str();
    const char* end = s + text.size();
    while (s < end && out.size() < 200) {
        const char* eol = font->CalcWordWrapPositionA(ImGui::GetFontSize() / font->FontSize, s, end, width);
        if (eol <= s) eol = s + 1;
        if (eol < end) out.push_back(eol);
        s = eol;
        while (s < end && *s == ' ') ++s;
    }
    return out;
}

bool starts_character(const char* p) { return (static_cast<unsigned char>(*p) & 0xC0) != 0x80; }

}  // namespace

TEST_CASE("Korean: every character of the catalog is in the atlas; English has no Hangul") {
    UiHarness ui("bezier");
    ImFont* font = ImGui::GetFont();
    CHECK(font->FindGlyphNoFallback(0xAC00) == nullptr);  // 가: English loads no Korean glyph
    test::use_locale(ui.app(), "ko");
    ui.frames(2);
    font = ImGui::GetFont();
    const std::string text = i18n::active().all_text();
    REQUIRE(text.size() > 1000);
    int hangul = 0, missing = 0;
    for (unsigned c : code_points(text)) {
        if (c < 0x20 || c > 0xFFFF) continue;
        if (c >= 0xAC00 && c <= 0xD7A3) ++hangul;
        if (!font->FindGlyphNoFallback(static_cast<ImWchar>(c))) {
            ++missing;
            INFO("U+" << std::hex << c);
            CHECK(missing < 0);  // names the first few
            if (missing > 5) break;
        }
    }
    CHECK(hangul > 500);
    CHECK(missing == 0);
    // Only the syllables the catalog uses: far fewer than all 11,172.
    int atlas_hangul = 0;
    for (unsigned c = 0xAC00; c <= 0xD7A3; ++c) atlas_hangul += font->FindGlyphNoFallback(static_cast<ImWchar>(c)) != nullptr;
    CHECK(atlas_hangul > 100);
    CHECK(atlas_hangul < 3000);
    test::use_locale(ui.app(), "en");
    ui.frames(2);
    CHECK(ImGui::GetFont()->FindGlyphNoFallback(0xAC00) == nullptr);
}

TEST_CASE("Korean text wraps at spaces, and between syllables inside a word too wide for the line") {
    UiHarness ui("bezier");
    test::use_locale(ui.app(), "ko");
    ui.frames(2);
    const float width = 160.0f;
    const float line = ImGui::GetTextLineHeight();
    // A sentence from the catalog, so its glyphs are in the atlas.
    const std::string sentence = i18n::tr("Drag a point to see which segments change.");
    REQUIRE(sentence != "Drag a point to see which segments change.");
    const std::string text = sentence + " " + sentence + " " + sentence;
    const ImVec2 wrapped = ImGui::CalcTextSize(text.c_str(), nullptr, false, width);
    CHECK(wrapped.y >= 2.5f * line);
    CHECK(wrapped.x <= width + 1.0f);
    int at_space = 0;
    for (const char* p : wrap_points(text, width)) {
        CHECK(starts_character(p));
        at_space += p[0] == ' ' || p[-1] == ' ';
    }
    CHECK(at_space > 0);
    // The syllables without their spaces: one word wider than the line is
    // cut between syllables, and still fits.
    std::string word;
    for (char c : text)
        if (c != ' ') word += c;
    const ImVec2 cut = ImGui::CalcTextSize(word.c_str(), nullptr, false, width);
    CHECK(cut.y >= 2.5f * line);
    CHECK(cut.x <= width + 1.0f);
    for (const char* p : wrap_points(word, width)) CHECK(starts_character(p));
    test::use_locale(ui.app(), "en");
}
