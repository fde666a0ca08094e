// Every character written in the UI layer's sources (labels, plot titles,
// explanations, notices) has a glyph in the font atlas the app builds, so none
// is drawn as ImGui's '?'. The embedded font is subset to these characters
// (core/CMakeLists.txt), but the atlas only takes the code point ranges that
// ui/fonts.cpp lists; a new block in a label must be added there too.
#include <filesystem>
#include <fstream>
#include <iterator>
#include <set>
#include <sstream>
#include <string>

#include <doctest/doctest.h>
#include <imgui.h>
#include <imgui_internal.h>

#include "ui_harness.hpp"

using splinelab::test::UiHarness;

namespace {

// The code points above ASCII in UTF-8 text, read with ImGui's own decoder,
// the one that turns labels into glyphs; a malformed sequence reads as
// U+FFFD, which the atlas lacks, so it is reported too.
std::set<unsigned> non_ascii_code_points(const std::string& text) {
    std::set<unsigned> out;
    const char* const end = text.data() + text.size();
    for (const char* p = text.data(); p < end;) {
        unsigned cp = 0;
        p += ImTextCharFromUtf8(&cp, p, end);
        if (cp >= 0x80) out.insert(cp);
    }
    return out;
}

}  // namespace

TEST_CASE("every character in the UI layer's sources has a glyph in the font atlas") {
    UiHarness ui("bezier");
    ui.frames(1);  // builds the atlas for the default scale
    const ImFont* font = ImGui::GetIO().Fonts->Fonts[0];
    REQUIRE(font != nullptr);

    std::string missing;
    int files = 0;
    for (const auto& entry : std::filesystem::recursive_directory_iterator(SPLINELAB_UI_SOURCE_DIR)) {
        const auto ext = entry.path().extension();
        if (!entry.is_regular_file() || (ext != ".cpp" && ext != ".hpp")) continue;
        ++files;
        std::ifstream in(entry.path(), std::ios::binary);
        const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
        for (const unsigned cp : non_ascii_code_points(text)) {
            const bool drawable = cp <= 0xFFFF && font->FindGlyphNoFallback(static_cast<ImWchar>(cp)) != nullptr;
            if (drawable) continue;
            std::ostringstream line;
            line << "U+" << std::hex << std::uppercase << cp << " in " << entry.path().filename().string() << "\n";
            missing += line.str();
        }
    }
    CHECK(files > 50);  // the walk found the sources
    // A combining mark takes no room of its own: u̇ (u, U+0307) is as wide as u,
    // its dot drawn over the letter.
    CHECK(ImGui::CalcTextSize("u\xCC\x87").x == doctest::Approx(ImGui::CalcTextSize("u").x));
    CHECK_MESSAGE(missing.empty(), "not in the atlas (add the block to ui/fonts.cpp):\n" << missing);
}
