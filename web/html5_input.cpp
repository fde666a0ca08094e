#include "html5_input.hpp"

#include <cfloat>

#include <emscripten.h>
#include <emscripten/html5.h>

namespace splinelab::web {
namespace {

// Keys are indexed by the DOM keyCode (below 256): the key as the layout
// labels it, so Ctrl+Z is the key marked Z on any layout.
constexpr int kKeys = 256;
enum KeyCode : int {
    kBackspace = 8, kTab = 9, kEnter = 13, kEscape = 27, kSpace = 32, kPageUp = 33, kPageDown = 34,
    kEnd = 35, kHome = 36, kLeft = 37, kUp = 38, kRight = 39, kDown = 40, kInsert = 45, kDelete = 46,
};

// Buttons and keys are sampled once per frame by ImGui 1.86 (held or not),
// so a press that comes and goes between two frames (a quick tap or click on
// a busy machine) is kept as "held" for one frame: `pressed` remembers it
// until the next frame has seen it.
struct Switch {
    bool held = false;
    bool pressed = false;
    void down() { held = pressed = true; }
    bool take() {
        const bool seen = held || pressed;
        pressed = false;
        return seen;
    }
};

struct Input {
    ImVec2 mouse{-FLT_MAX, -FLT_MAX};  // CSS pixels in the canvas; -FLT_MAX: no pointer over it
    Switch buttons[3];                  // ImGui's order: left, right, middle
    Switch keys[kKeys];
    bool ctrl = false, shift = false, alt = false, meta = false;
    // One finger drives the mouse. After it lifts, its position is kept for
    // one frame with the button up (the release lands where the finger was),
    // then the pointer leaves the canvas, so nothing stays hovered.
    long finger = -1;
    int lift_frames = 0;
    bool over_canvas = false;  // the mouse pointer is over the canvas (mouseenter / mouseleave)
    ImGuiMouseCursor cursor = ImGuiMouseCursor_Arrow;
};
Input in;  // one canvas per page

void release_keys() {
    for (Switch& k : in.keys) k.held = false;
    in.ctrl = in.shift = in.alt = in.meta = false;
}

template <class Event>
void read_modifiers(const Event& e) {
    in.ctrl = e.ctrlKey;
    in.shift = e.shiftKey;
    in.alt = e.altKey;
    in.meta = e.metaKey;
}

// DOM button numbers (0 left, 1 middle, 2 right) to ImGui's (0, 2, 1).
int imgui_button(unsigned short dom) { return dom == 0 ? 0 : dom == 1 ? 2 : dom == 2 ? 1 : -1; }

bool any_button_held() { return in.buttons[0].held || in.buttons[1].held || in.buttons[2].held; }

// The canvas's top-left corner in the page's client (viewport) coordinates.
EM_JS(double, canvas_client_left, (const char* selector), {
    const canvas = document.querySelector(UTF8ToString(selector));
    return canvas ? canvas.getBoundingClientRect().left : 0;
});
EM_JS(double, canvas_client_top, (const char* selector), {
    const canvas = document.querySelector(UTF8ToString(selector));
    return canvas ? canvas.getBoundingClientRect().top : 0;
});

const char* g_canvas = "#canvas";

EM_BOOL on_mouse_move(int, const EmscriptenMouseEvent* e, void*) {
    in.over_canvas = true;
    in.lift_frames = 0;  // back over the canvas before a release outside it took the pointer away
    in.mouse = ImVec2(float(e->targetX), float(e->targetY));
    read_modifiers(*e);
    return EM_FALSE;
}

// On the document: while a button pressed on the canvas is held, the pointer
// may leave it and the drag (a point, a pan, an orbit, a slider) follows,
// in canvas coordinates (negative or past its size outside it).
EM_BOOL on_document_mouse_move(int, const EmscriptenMouseEvent* e, void*) {
    if (!any_button_held()) return EM_FALSE;
    in.mouse = ImVec2(float(double(e->clientX) - canvas_client_left(g_canvas)),
                      float(double(e->clientY) - canvas_client_top(g_canvas)));
    read_modifiers(*e);
    return EM_FALSE;
}

EM_BOOL on_mouse_down(int, const EmscriptenMouseEvent* e, void*) {
    const int b = imgui_button(e->button);
    if (b < 0) return EM_FALSE;
    in.mouse = ImVec2(float(e->targetX), float(e->targetY));
    in.buttons[b].down();
    read_modifiers(*e);
    // Keeps the browser from selecting page text; the page script gives the
    // canvas the keyboard focus on pointerdown, which this does not cancel.
    return EM_TRUE;
}

// On the document, so a drag released outside the canvas ends. Released
// there, the pointer is kept for one frame (the release lands where it was),
// then leaves the canvas, as after a finger lifts.
EM_BOOL on_mouse_up(int, const EmscriptenMouseEvent* e, void*) {
    const int b = imgui_button(e->button);
    if (b < 0 || !in.buttons[b].held) return EM_FALSE;
    in.buttons[b].held = false;
    if (!any_button_held() && !in.over_canvas) in.lift_frames = 2;
    return EM_FALSE;
}

EM_BOOL on_mouse_leave(int, const EmscriptenMouseEvent*, void*) {
    in.over_canvas = false;
    if (!any_button_held()) in.mouse = ImVec2(-FLT_MAX, -FLT_MAX);
    return EM_FALSE;
}

EM_BOOL on_mouse_enter(int, const EmscriptenMouseEvent*, void*) {
    in.over_canvas = true;
    return EM_FALSE;
}

// One notch per event, in the event's direction (what imgui_impl_sdl did):
// the zoom step is the same for a mouse wheel and a touchpad.
EM_BOOL on_wheel(int, const EmscriptenWheelEvent* e, void*) {
    ImGuiIO& io = ImGui::GetIO();
    if (e->deltaY != 0) io.MouseWheel += e->deltaY < 0 ? 1.0f : -1.0f;
    if (e->deltaX != 0) io.MouseWheelH += e->deltaX > 0 ? 1.0f : -1.0f;
    return EM_TRUE;  // the page must not scroll under a zoom
}

EM_BOOL on_touch(int type, const EmscriptenTouchEvent* e, void*) {
    for (int i = 0; i < e->numTouches; ++i) {
        const EmscriptenTouchPoint& t = e->touches[i];
        if (!t.isChanged) continue;
        if (type == EMSCRIPTEN_EVENT_TOUCHSTART && in.finger < 0) {
            in.finger = t.identifier;
            in.buttons[0].down();
            in.lift_frames = 0;
        }
        if (t.identifier != in.finger) continue;
        in.mouse = ImVec2(float(t.targetX), float(t.targetY));
        if (type == EMSCRIPTEN_EVENT_TOUCHEND || type == EMSCRIPTEN_EVENT_TOUCHCANCEL) {
            in.buttons[0].held = false;
            in.finger = -1;
            in.lift_frames = 2;
        }
    }
    // No page scroll or pinch zoom over the canvas, and no mouse events
    // synthesised from the touch after it.
    return EM_TRUE;
}

bool navigation_key(unsigned long code) {
    return code == kBackspace || code == kPageUp || code == kPageDown || code == kHome || code == kEnd ||
           (code >= kLeft && code <= kDown);
}

EM_BOOL on_key(int type, const EmscriptenKeyboardEvent* e, void*) {
    // No keyboard trap (WCAG 2.1.2): Tab is never taken, so Tab and
    // Shift+Tab move on to the accessible mirror and the rest of the page.
    if (e->keyCode == kTab) return EM_FALSE;
    read_modifiers(*e);
    if (e->keyCode < kKeys) {
        if (type == EMSCRIPTEN_EVENT_KEYDOWN) in.keys[e->keyCode].down();
        else in.keys[e->keyCode].held = false;
    }
    if (type != EMSCRIPTEN_EVENT_KEYDOWN) return EM_TRUE;
    // A key that types text must keep its default, or no keypress (the text)
    // follows; keys that would scroll or navigate the page, and shortcuts, are
    // the demo's while the canvas has the focus.
    return navigation_key(e->keyCode) || e->ctrlKey || e->metaKey;
}

// The typed text. Control characters (Enter's "\r") are keys, not text.
EM_BOOL on_key_press(int, const EmscriptenKeyboardEvent* e, void*) {
    if (e->charCode >= 32 && e->charCode != 127) ImGui::GetIO().AddInputCharacter(static_cast<unsigned>(e->charCode));
    return EM_TRUE;
}

// Keys released while the focus is elsewhere never reach the canvas.
EM_BOOL on_canvas_blur(int, const EmscriptenFocusEvent*, void*) {
    release_keys();
    return EM_FALSE;
}

EM_BOOL on_window_focus(int type, const EmscriptenFocusEvent*, void*) {
    if (type == EMSCRIPTEN_EVENT_BLUR) release_keys();
    ImGui::GetIO().AddFocusEvent(type == EMSCRIPTEN_EVENT_FOCUS);
    return EM_FALSE;
}

// The CSS cursor for each of ImGui's shapes.
const char* css_cursor(ImGuiMouseCursor c) {
    switch (c) {
        case ImGuiMouseCursor_None: return "none";
        case ImGuiMouseCursor_TextInput: return "text";
        case ImGuiMouseCursor_ResizeAll: return "move";
        case ImGuiMouseCursor_ResizeNS: return "ns-resize";
        case ImGuiMouseCursor_ResizeEW: return "ew-resize";
        case ImGuiMouseCursor_ResizeNESW: return "nesw-resize";
        case ImGuiMouseCursor_ResizeNWSE: return "nwse-resize";
        case ImGuiMouseCursor_Hand: return "pointer";
        case ImGuiMouseCursor_NotAllowed: return "not-allowed";
        default: return "default";
    }
}

EM_JS(void, set_canvas_cursor, (const char* selector, const char* cursor), {
    const canvas = document.querySelector(UTF8ToString(selector));
    if (canvas) canvas.style.cursor = UTF8ToString(cursor);
});

}  // namespace

void html5_input_init(const char* canvas) {
    g_canvas = canvas;
    ImGuiIO& io = ImGui::GetIO();
    io.BackendPlatformName = "splinelab_html5";
    io.BackendFlags |= ImGuiBackendFlags_HasMouseCursors;
    const struct {
        ImGuiKey key;
        int code;
    } map[] = {
        {ImGuiKey_Tab, kTab},         {ImGuiKey_LeftArrow, kLeft},     {ImGuiKey_RightArrow, kRight},
        {ImGuiKey_UpArrow, kUp},      {ImGuiKey_DownArrow, kDown},     {ImGuiKey_PageUp, kPageUp},
        {ImGuiKey_PageDown, kPageDown}, {ImGuiKey_Home, kHome},        {ImGuiKey_End, kEnd},
        {ImGuiKey_Insert, kInsert},   {ImGuiKey_Delete, kDelete},      {ImGuiKey_Backspace, kBackspace},
        {ImGuiKey_Space, kSpace},     {ImGuiKey_Enter, kEnter},        {ImGuiKey_Escape, kEscape},
        {ImGuiKey_KeyPadEnter, kEnter}, {ImGuiKey_A, 'A'},             {ImGuiKey_C, 'C'},
        {ImGuiKey_V, 'V'},            {ImGuiKey_X, 'X'},               {ImGuiKey_Y, 'Y'},
        {ImGuiKey_Z, 'Z'},
    };
    for (const auto& m : map) io.KeyMap[m.key] = m.code;

    emscripten_set_mousemove_callback(canvas, nullptr, EM_FALSE, on_mouse_move);
    emscripten_set_mousedown_callback(canvas, nullptr, EM_FALSE, on_mouse_down);
    emscripten_set_mouseup_callback(EMSCRIPTEN_EVENT_TARGET_DOCUMENT, nullptr, EM_FALSE, on_mouse_up);
    emscripten_set_mousemove_callback(EMSCRIPTEN_EVENT_TARGET_DOCUMENT, nullptr, EM_FALSE, on_document_mouse_move);
    emscripten_set_mouseleave_callback(canvas, nullptr, EM_FALSE, on_mouse_leave);
    emscripten_set_mouseenter_callback(canvas, nullptr, EM_FALSE, on_mouse_enter);
    emscripten_set_wheel_callback(canvas, nullptr, EM_FALSE, on_wheel);
    emscripten_set_touchstart_callback(canvas, nullptr, EM_FALSE, on_touch);
    emscripten_set_touchmove_callback(canvas, nullptr, EM_FALSE, on_touch);
    emscripten_set_touchend_callback(canvas, nullptr, EM_FALSE, on_touch);
    emscripten_set_touchcancel_callback(canvas, nullptr, EM_FALSE, on_touch);
    // Keys go to the canvas only while it has the focus (the page around it
    // keeps its own keyboard).
    emscripten_set_keydown_callback(canvas, nullptr, EM_FALSE, on_key);
    emscripten_set_keyup_callback(canvas, nullptr, EM_FALSE, on_key);
    emscripten_set_keypress_callback(canvas, nullptr, EM_FALSE, on_key_press);
    emscripten_set_blur_callback(canvas, nullptr, EM_FALSE, on_canvas_blur);
    emscripten_set_focus_callback(EMSCRIPTEN_EVENT_TARGET_WINDOW, nullptr, EM_FALSE, on_window_focus);
    emscripten_set_blur_callback(EMSCRIPTEN_EVENT_TARGET_WINDOW, nullptr, EM_FALSE, on_window_focus);
}

void html5_input_new_frame(ImVec2 display_size, float pixel_ratio, float delta_time) {
    ImGuiIO& io = ImGui::GetIO();
    io.DisplaySize = display_size;
    io.DisplayFramebufferScale = ImVec2(pixel_ratio, pixel_ratio);
    io.DeltaTime = delta_time > 0 ? delta_time : 1.0f / 60.0f;
    for (int b = 0; b < 3; ++b) io.MouseDown[b] = in.buttons[b].take();
    for (int k = 0; k < kKeys; ++k) io.KeysDown[k] = in.keys[k].take();
    io.KeyCtrl = in.ctrl;
    io.KeyShift = in.shift;
    io.KeyAlt = in.alt;
    io.KeySuper = in.meta;
    if (in.lift_frames > 0 && !io.MouseDown[0] && --in.lift_frames == 0) in.mouse = ImVec2(-FLT_MAX, -FLT_MAX);
    io.MousePos = in.mouse;

    const ImGuiMouseCursor cursor = io.MouseDrawCursor ? ImGuiMouseCursor_None : ImGui::GetMouseCursor();
    if (cursor != in.cursor) {
        in.cursor = cursor;
        set_canvas_cursor(g_canvas, css_cursor(cursor));
    }
}

}  // namespace splinelab::web
