// Spline Lab in the browser: SDL2 + WebGL 2 through Emscripten, running the
// shared UI layer. The page's JS (web/splinelab-page.js) creates the module and
// calls main with key=value options taken from the URL.
#include <algorithm>
#include <cfloat>
#include <cstdint>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include <SDL.h>
#include <GLES3/gl3.h>
#include <emscripten.h>
#include <emscripten/html5.h>
#include <imgui.h>
#include <imgui_impl_opengl3.h>
#include <imgui_impl_sdl.h>

#include "ui/accessibility_model.hpp"
#include "ui/app.hpp"
#include "ui/draw_fingerprint.hpp"
#include "ui/thumbnail.hpp"

namespace {

// Touch input, fed to ImGui as the left mouse button. SDL also synthesises
// mouse events from touches, but the ImGui SDL backend only forwards the mouse
// position while the window has mouse or keyboard focus, which a finger alone
// does not give it on the web.
struct TouchMouse {
    bool down = false;      // a finger is on the screen
    bool pressed = false;   // went down since the last frame (short taps)
    int release_frames = 0; // frames to report the lifted position, then none
    float x = 0, y = 0;     // ImGui pixels
    SDL_FingerID finger = 0;

    void handle(const SDL_Event& ev, int window_w, int window_h) {
        if (ev.type != SDL_FINGERDOWN && ev.type != SDL_FINGERMOTION && ev.type != SDL_FINGERUP) return;
        if (ev.type == SDL_FINGERDOWN && !down) {
            down = pressed = true;
            finger = ev.tfinger.fingerId;
        }
        if (ev.tfinger.fingerId != finger) return;  // one finger drives the mouse
        x = ev.tfinger.x * float(window_w);
        y = ev.tfinger.y * float(window_h);
        if (ev.type == SDL_FINGERUP && down) {
            down = false;
            release_frames = 2;
        }
    }
    // After the backend's NewFrame, before ImGui::NewFrame.
    void apply(ImGuiIO& io) {
        if (down || pressed) {
            io.MousePos = ImVec2(x, y);
            io.MouseDown[0] = true;
            pressed = false;
        } else if (release_frames > 0) {
            io.MousePos = release_frames == 1 ? ImVec2(-FLT_MAX, -FLT_MAX) : ImVec2(x, y);
            io.MouseDown[0] = false;
            --release_frames;
        }
    }
};

// ImGui 1.86 samples each key as held or not once per frame, so a key that
// goes down and up between two frames (a quick tap on a busy machine) would
// never be seen pressed: its key-up is held back to the next frame.
struct KeyTaps {
    std::vector<SDL_Event> held_ups;
    std::vector<SDL_Scancode> down_this_frame;

    void begin_frame() {
        for (SDL_Event& e : held_ups) ImGui_ImplSDL2_ProcessEvent(&e);
        held_ups.clear();
        down_this_frame.clear();
    }
    // True if the event is held back for the next frame.
    bool hold(const SDL_Event& ev) {
        if (ev.type == SDL_KEYDOWN) down_this_frame.push_back(ev.key.keysym.scancode);
        if (ev.type != SDL_KEYUP) return false;
        const bool tapped = std::find(down_this_frame.begin(), down_this_frame.end(), ev.key.keysym.scancode) != down_this_frame.end();
        if (tapped) held_ups.push_back(ev);
        return tapped;
    }
};

struct WebApp {
    SDL_Window* window = nullptr;
    std::unique_ptr<splinelab::ui::App> app;
    double last_time = 0.0;
    int css_width = 0, css_height = 0;
    unsigned frames = 0;
    TouchMouse touch;
    KeyTaps taps;
    // CPU time of the frame's own work (update, tessellation, ImGui), over the
    // last 120 frames: the budget the browser tests and BENCHMARKS.md report.
    double frame_ms[120] = {};
    // The last submitted frame's draw data; an equal frame is not submitted
    // again (the canvas keeps showing it), see ui/draw_fingerprint.hpp.
    std::uint64_t shown = 0;
    bool redraw = true;
};
WebApp g;  // the one instance behind emscripten's C main loop and the JS exports

// Shows a readable message in the page instead of a blank canvas.
EM_JS(void, show_page_error, (const char* message), {
    if (globalThis.splinelabPage) globalThis.splinelabPage.fail(UTF8ToString(message));
});

// Browser side of the shell's requests: downloads, full screen, file import
// and PNG capture are done by the page script (web/site/splinelab-page.js).
EM_JS(void, page_download, (const char* name, const char* mime, const char* bytes, int length), {
    if (globalThis.splinelabPage) globalThis.splinelabPage.download(UTF8ToString(name), UTF8ToString(mime),
                                                                   HEAPU8.slice(bytes, bytes + length));
});
EM_JS(void, page_toggle_fullscreen, (), {
    if (globalThis.splinelabPage) globalThis.splinelabPage.toggleFullscreen();
});
EM_JS(void, page_import_state, (), {
    if (globalThis.splinelabPage) globalThis.splinelabPage.importState();
});
EM_JS(void, page_save_png, (const char* name, const unsigned char* rgba, int w, int h), {
    if (globalThis.splinelabPage) globalThis.splinelabPage.savePng(UTF8ToString(name), HEAPU8.slice(rgba, rgba + w * h * 4), w, h);
});

EM_JS(void, page_release_focus, (), {
    if (globalThis.splinelabPage && globalThis.splinelabPage.releaseFocus) globalThis.splinelabPage.releaseFocus();
});
// "Hear the curve": interleaved stereo samples, played with Web Audio.
EM_JS(void, page_play_audio, (int sample_rate, const float* stereo, int frames), {
    if (globalThis.splinelabPage && globalThis.splinelabPage.playAudio)
        globalThis.splinelabPage.playAudio(sample_rate, HEAPF32.slice(stereo >> 2, (stereo >> 2) + frames * 2));
});

void serve_requests(const splinelab::ui::PlatformRequests& r, float pixel_ratio, int framebuffer_height) {
    if (r.release_focus) page_release_focus();
    if (r.audio.sample_rate > 0 && r.audio.stereo.size() >= 2)
        page_play_audio(r.audio.sample_rate, r.audio.stereo.data(), static_cast<int>(r.audio.stereo.size() / 2));
    for (const auto& f : r.files)
        page_download(f.filename.c_str(), f.mime.c_str(), f.bytes.data(), static_cast<int>(f.bytes.size()));
    if (r.toggle_fullscreen) page_toggle_fullscreen();
    if (r.import_state) page_import_state();
    if (r.capture_png) {
        const int x = int(r.canvas_x * pixel_ratio), y = int(r.canvas_y * pixel_ratio);
        const int w = int(r.canvas_w * pixel_ratio), h = int(r.canvas_h * pixel_ratio);
        if (w <= 0 || h <= 0) return;
        std::vector<unsigned char> pixels(std::size_t(w) * std::size_t(h) * 4);
        glReadPixels(x, framebuffer_height - y - h, w, h, GL_RGBA, GL_UNSIGNED_BYTE, pixels.data());
        page_save_png(r.png_filename.c_str(), pixels.data(), w, h);  // rows bottom-up; the page flips them
    }
}

void follow_container_size() {
    // The canvas fills #stage; SDL sizes the backing store by devicePixelRatio
    // (SDL_WINDOW_ALLOW_HIGHDPI), so lines stay sharp on HiDPI screens.
    double w = 0, h = 0;
    emscripten_get_element_css_size("#stage", &w, &h);
    const int iw = w > 1 ? int(w) : 1, ih = h > 1 ? int(h) : 1;
    if (iw != g.css_width || ih != g.css_height) {
        g.css_width = iw;
        g.css_height = ih;
        SDL_SetWindowSize(g.window, iw, ih);
    }
}

void frame() {
    int ww = 0, wh = 0, fw = 0, fh = 0;
    SDL_GetWindowSize(g.window, &ww, &wh);
    SDL_Event ev;
    g.taps.begin_frame();
    while (SDL_PollEvent(&ev)) {
        if (g.taps.hold(ev)) continue;
        ImGui_ImplSDL2_ProcessEvent(&ev);
        g.touch.handle(ev, ww, wh);
    }
    follow_container_size();
    SDL_GetWindowSize(g.window, &ww, &wh);
    SDL_GL_GetDrawableSize(g.window, &fw, &fh);
    if (g.app->prepare_frame(ww > 0 ? float(fw) / float(ww) : 1.0f)) {
        ImGui_ImplOpenGL3_DestroyFontsTexture();
        ImGui_ImplOpenGL3_CreateFontsTexture();
        g.redraw = true;
    }
    const double now = emscripten_get_now() / 1000.0;
    const double dt = g.last_time > 0 ? now - g.last_time : 1.0 / 60.0;
    g.last_time = now;

    ImGui_ImplOpenGL3_NewFrame();
    ImGui_ImplSDL2_NewFrame();
    g.touch.apply(ImGui::GetIO());
    const double work_start = emscripten_get_now();
    ImGui::NewFrame();
    g.app->frame(dt > 0.25 ? 0.25 : dt);
    ImGui::Render();
    g.frame_ms[g.frames % 120] = emscripten_get_now() - work_start;
    splinelab::ui::PlatformRequests requests = g.app->take_requests();
    const std::uint64_t print = splinelab::ui::draw_fingerprint(*ImGui::GetDrawData());
    // A PNG capture reads this frame's pixels back, so it must be drawn.
    if (g.redraw || print != g.shown || requests.capture_png) {
        glViewport(0, 0, fw, fh);
        glClearColor(0, 0, 0, 1);
        glClear(GL_COLOR_BUFFER_BIT);
        ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
        g.shown = print;
        g.redraw = false;
    }
    serve_requests(requests, ww > 0 ? float(fw) / float(ww) : 1.0f, fh);
    ++g.frames;
}

std::string& reply_buffer() {
    static std::string buffer;  // valid until the next exported call
    return buffer;
}

}  // namespace

// ---- functions the page, the embed API and the browser tests call
extern "C" {
EMSCRIPTEN_KEEPALIVE const char* splinelab_get_state() {
    reply_buffer() = g.app ? g.app->state_json() : "{}";
    return reply_buffer().c_str();
}
EMSCRIPTEN_KEEPALIVE const char* splinelab_set_state(const char* json) {
    reply_buffer() = g.app ? g.app->set_state_json(json ? json : "").error() : "not started";
    return reply_buffer().c_str();
}
EMSCRIPTEN_KEEPALIVE const char* splinelab_handles() {
    reply_buffer() = g.app ? g.app->handles_json() : "[]";
    return reply_buffer().c_str();
}
EMSCRIPTEN_KEEPALIVE unsigned splinelab_frame_count() { return g.frames; }
EMSCRIPTEN_KEEPALIVE double splinelab_frame_ms() {
    const unsigned n = g.frames < 120 ? g.frames : 120;
    double sum = 0;
    for (unsigned i = 0; i < n; ++i) sum += g.frame_ms[i];
    return n ? sum / n : 0.0;
}
EMSCRIPTEN_KEEPALIVE double splinelab_heap_bytes() { return double(__builtin_wasm_memory_size(0)) * 65536.0; }
EMSCRIPTEN_KEEPALIVE const char* splinelab_notice() {
    reply_buffer() = g.app ? g.app->visible_notice() : "";
    return reply_buffer().c_str();
}
// The accessible mirror (web/site/a11y-mirror.js): the scene as data, its
// commands, and the newest announcement for the live region.
EMSCRIPTEN_KEEPALIVE const char* splinelab_a11y() {
    reply_buffer() = g.app ? splinelab::ui::accessibility_json(*g.app) : "{}";
    return reply_buffer().c_str();
}
EMSCRIPTEN_KEEPALIVE const char* splinelab_a11y_command(const char* json) {
    reply_buffer() = g.app ? splinelab::ui::run_accessibility_command(*g.app, json ? json : "") : "not started";
    return reply_buffer().c_str();
}
EMSCRIPTEN_KEEPALIVE const char* splinelab_take_announcement() {
    reply_buffer() = g.app ? g.app->take_announcement() : "";
    return reply_buffer().c_str();
}
EMSCRIPTEN_KEEPALIVE unsigned splinelab_state_revision() { return g.app ? g.app->state_revision() : 0; }
EMSCRIPTEN_KEEPALIVE unsigned splinelab_mirror_revision() { return g.app ? g.app->mirror_revision() : 0; }
// Build time only (scripts/make_site.mjs): the gallery thumbnail of a demo.
EMSCRIPTEN_KEEPALIVE const char* splinelab_thumbnail_svg(const char* id) {
    reply_buffer() = splinelab::ui::render_demo_svg(id ? id : "", 480, 300);
    return reply_buffer().c_str();
}
EMSCRIPTEN_KEEPALIVE const char* splinelab_demos() {
    splinelab::state::Json list = splinelab::state::Json::array();
    for (const auto* d : splinelab::ui::DemoRegistry::instance().list()) {
        list.push_back({{"id", d->id}, {"title", d->title}, {"summary", d->summary},
                        {"explanation", d->explanation}, {"formulas", d->formulas}});
    }
    reply_buffer() = list.dump();
    return reply_buffer().c_str();
}
}

int main(int argc, char** argv) {
    using namespace splinelab;
    ui::KeyValues pairs;
    for (int i = 1; i < argc; ++i) {
        const std::string arg = argv[i];
        const auto eq = arg.find('=');
        pairs.emplace_back(arg.substr(0, eq), eq == std::string::npos ? "" : arg.substr(eq + 1));
    }
    std::vector<std::string> warnings;
    const ui::AppOptions options = ui::parse_app_options(pairs, warnings);

    SDL_SetHint(SDL_HINT_EMSCRIPTEN_KEYBOARD_ELEMENT, "#canvas");
    if (SDL_Init(SDL_INIT_VIDEO | SDL_INIT_TIMER) != 0) {
        show_page_error(SDL_GetError());
        return 1;
    }
    SDL_GL_SetAttribute(SDL_GL_CONTEXT_PROFILE_MASK, SDL_GL_CONTEXT_PROFILE_ES);
    SDL_GL_SetAttribute(SDL_GL_CONTEXT_MAJOR_VERSION, 3);
    SDL_GL_SetAttribute(SDL_GL_CONTEXT_MINOR_VERSION, 0);
    SDL_GL_SetAttribute(SDL_GL_DOUBLEBUFFER, 1);
    g.window = SDL_CreateWindow("Spline Lab", SDL_WINDOWPOS_UNDEFINED, SDL_WINDOWPOS_UNDEFINED, 800, 600,
                                SDL_WINDOW_OPENGL | SDL_WINDOW_RESIZABLE | SDL_WINDOW_ALLOW_HIGHDPI);
    SDL_GLContext gl = g.window ? SDL_GL_CreateContext(g.window) : nullptr;
    if (!gl) {
        show_page_error("This browser could not create a WebGL 2 context, which Spline Lab needs to draw.");
        return 1;
    }
    SDL_GL_MakeCurrent(g.window, gl);

    ImGui::CreateContext();
    ImGui_ImplSDL2_InitForOpenGL(g.window, gl);
    ImGui_ImplOpenGL3_Init("#version 300 es");
    g.app = std::make_unique<ui::App>(options);
    for (const auto& w : warnings) g.app->show_notice("Link option ignored: " + w);
    emscripten_set_main_loop(frame, 0, false);
    return 0;
}
