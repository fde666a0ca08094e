// The page's canvas as a drawing surface: its WebGL 2 context, and a backing
// store that follows the canvas's container and the screen's pixel ratio, so
// lines stay sharp on high-DPI screens and the demo fills its room.
#pragma once

namespace splinelab::web {

struct CanvasSize {
    int css_width = 0, css_height = 0;      // what ImGui lays out in
    int pixel_width = 0, pixel_height = 0;  // the framebuffer
    float pixel_ratio() const { return css_width > 0 ? float(pixel_width) / float(css_width) : 1.0f; }
};

// Creates the WebGL 2 context on `canvas` (a CSS selector) and makes it
// current; false if the browser cannot give one.
bool create_webgl2_context(const char* canvas);

// Sizes `canvas` to the CSS size of `container` times devicePixelRatio (only
// when that changed) and returns the sizes.
CanvasSize follow_container(const char* canvas, const char* container);

}  // namespace splinelab::web
