#include "canvas_surface.hpp"

#include <emscripten/html5.h>

namespace splinelab::web {

bool create_webgl2_context(const char* canvas) {
    EmscriptenWebGLContextAttributes attributes;
    emscripten_webgl_init_context_attributes(&attributes);
    attributes.majorVersion = 2;  // WebGL 2 = GLES 3: 32-bit indices (cmake/Dependencies.cmake)
    attributes.minorVersion = 0;
    // An opaque canvas: ImGui blends into the framebuffer's alpha too, which
    // would otherwise let the page show through. ImGui draws its own
    // antialiased edges and needs no depth or stencil buffer.
    attributes.alpha = EM_FALSE;
    attributes.depth = EM_FALSE;
    attributes.stencil = EM_FALSE;
    attributes.antialias = EM_FALSE;
    // WebGL 2 itself has all that ImGui's OpenGL 3 renderer uses (vertex
    // arrays, 32-bit indices). Turning on every extension the browser offers
    // cost 280 ms before the first frame in the budget test's chromium
    // (WEBGL_multi_draw alone 135 ms), for nothing the page draws with.
    attributes.enableExtensionsByDefault = EM_FALSE;
    // The page script has already made this canvas's context with the same
    // attributes (web/site/splinelab-page.js), so this returns that one.
    const EMSCRIPTEN_WEBGL_CONTEXT_HANDLE context = emscripten_webgl_create_context(canvas, &attributes);
    return context > 0 && emscripten_webgl_make_context_current(context) == EMSCRIPTEN_RESULT_SUCCESS;
}

CanvasSize follow_container(const char* canvas, const char* container) {
    double w = 0, h = 0;
    emscripten_get_element_css_size(container, &w, &h);
    CanvasSize size;
    size.css_width = w > 1 ? int(w) : 1;
    size.css_height = h > 1 ? int(h) : 1;
    const double ratio = emscripten_get_device_pixel_ratio();
    size.pixel_width = int(size.css_width * ratio);
    size.pixel_height = int(size.css_height * ratio);
    // Setting a WebGL canvas's width or height reallocates its drawing buffer
    // (once for each), which cost 140-370 ms on the first frame in the budget
    // test's chromium. The page script sizes the canvas before it makes the
    // context (web/site/splinelab-page.js), so the first frame finds it right.
    int backing_width = 0, backing_height = 0;
    emscripten_get_canvas_element_size(canvas, &backing_width, &backing_height);
    if (backing_width != size.pixel_width || backing_height != size.pixel_height)
        emscripten_set_canvas_element_size(canvas, size.pixel_width, size.pixel_height);
    static CanvasSize styled;  // one canvas per page
    if (size.css_width != styled.css_width || size.css_height != styled.css_height) {
        // A canvas's CSS size is its backing store's unless set: scale it back.
        emscripten_set_element_css_size(canvas, size.css_width, size.css_height);
        styled = size;
    }
    return size;
}

}  // namespace splinelab::web
