// Dear ImGui's platform half on the web: the canvas's DOM events, through
// emscripten's <emscripten/html5.h> callbacks, into ImGuiIO. It takes the
// place of SDL2 and imgui_impl_sdl in the browser (SDL's video core and its
// JS glue were the largest part of the module the page did not need);
// the desktop app keeps SDL2.
#pragma once

#include <imgui.h>

namespace splinelab::web {

// Installs the callbacks on `canvas` (a CSS selector) and sets up ImGui's
// key map and backend flags. Call once, after ImGui::CreateContext.
void html5_input_init(const char* canvas);

// Before ImGui::NewFrame: the input gathered since the last frame, the
// display size in CSS pixels and the framebuffer's scale, and the mouse
// cursor the last frame asked for.
void html5_input_new_frame(ImVec2 display_size, float pixel_ratio, float delta_time);

}  // namespace splinelab::web
