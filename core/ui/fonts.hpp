// The embedded UI font (DejaVu Sans from fonts-dejavu-core, subset at build
// time; see core/CMakeLists.txt), rasterised for the UI scale and the
// screen's pixel density so text stays sharp on projectors and HiDPI screens.
#pragma once

#include <string>
#include <vector>

namespace splinelab::ui {

// Rebuilds ImGui's font atlas: `ui_scale` 1..3 and `pixel_ratio` device
// pixels per ImGui pixel. The caller re-uploads the atlas texture.
void load_ui_font(float ui_scale, float pixel_ratio);

// A font merged into the UI font for the locale's script (Hangul from a
// subset of Nanum Gothic), with the glyphs that `text` uses; empty bytes
// remove it. Takes effect at the next load_ui_font.
void set_locale_font(std::vector<unsigned char> ttf, const std::string& text);

}  // namespace splinelab::ui
