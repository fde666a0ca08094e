#include "fonts.hpp"

#include <string>
#include <vector>

#include <imgui.h>
#include <imgui_internal.h>  // ImFontAtlasGetBuilderForStbTruetype

extern const unsigned char embedded_font[];
extern const unsigned embedded_font_size;

namespace splinelab::ui {
namespace {

// The locale's font and its glyph ranges: ImGui keeps pointers to both
// until the atlas is rebuilt, so they live here, beside the atlas they feed.
struct LocaleFont {
    std::vector<unsigned char> ttf;
    ImVector<ImWchar> ranges;
};

LocaleFont& locale_font() {
    static LocaleFont font;
    return font;
}

}  // namespace

void set_locale_font(std::vector<unsigned char> ttf, const std::string& text) {
    LocaleFont& font = locale_font();
    font.ttf = std::move(ttf);
    font.ranges.clear();
    if (font.ttf.empty()) return;
    // Only the characters the catalog's texts use, not the 11,172 Hangul
    // syllables: the atlas stays small at every scale. Characters the UI
    // font has already are kept from it (ImGui merges without overwriting).
    ImFontGlyphRangesBuilder builder;
    builder.AddText(text.c_str(), text.c_str() + text.size());
    builder.BuildRanges(&font.ranges);
}

void load_ui_font(float ui_scale, float pixel_ratio) {
    // Every block the subset can draw from (core/CMakeLists.txt: font_glyphs.txt
    // plus the characters in the core's sources); code points the subset
    // lacks are skipped by the atlas builder, so they cost nothing. The
    // combining marks (u̇, a time derivative) have no advance of their own in
    // DejaVu Sans, so ImGui draws them over the letter before; 2C60-2C7F has
    // the subscript j; 2030-205F the primes of p′(0), and 2713/2717 the
    // exercise panel's tick and cross. tests/ui/test_font_coverage_ui.cpp
    // keeps this list in step with the sources.
    static const ImWchar ranges[] = {0x0020, 0x00FF, 0x0300, 0x036F, 0x0391, 0x03C9, 0x1D00, 0x1DBF, 0x2010, 0x205F,
                                     0x2070, 0x209F, 0x2190, 0x21FF, 0x2200, 0x22FF, 0x2300, 0x23FF, 0x25A0, 0x25FF,
                                     0x2713, 0x2713, 0x2717, 0x2717, 0x2C60, 0x2C7F, 0};
    ImGuiIO& io = ImGui::GetIO();
    io.Fonts->Clear();
    ImFontConfig config;
    config.FontDataOwnedByAtlas = false;  // the bytes are static
    config.OversampleH = 2;
    config.OversampleV = 1;
    const float pixels = 16.0f * ui_scale * pixel_ratio;
    io.Fonts->AddFontFromMemoryTTF(const_cast<unsigned char*>(embedded_font), static_cast<int>(embedded_font_size),
                                   pixels, &config, ranges);
    const LocaleFont& extra = locale_font();
    if (!extra.ttf.empty() && extra.ranges.Size > 1) {
        ImFontConfig merged = config;
        merged.MergeMode = true;
        merged.OversampleH = 1;  // Hangul's dense strokes gain little from oversampling, and the atlas halves
        io.Fonts->AddFontFromMemoryTTF(const_cast<unsigned char*>(extra.ttf.data()), static_cast<int>(extra.ttf.size()),
                                       pixels, &merged, extra.ranges.Data);
    }
    // The atlas builder called directly: ImFontAtlas::Build() would give an
    // empty atlas ImGui's own font, and so links its compressed copy (12 KB)
    // into every page's module, where the atlas always has the UI font.
    ImFontAtlasGetBuilderForStbTruetype()->FontBuilder_Build(io.Fonts);
    io.FontGlobalScale = 1.0f / pixel_ratio;
}

}  // namespace splinelab::ui
