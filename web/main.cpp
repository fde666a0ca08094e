// Spline Lab in the browser: WebGL 2 and the DOM's events through Emscripten's
// html5 API (canvas_surface, html5_input), running the shared UI layer. The
// page's JS (web/site/splinelab-page.js) creates the module and calls main
// with key=value options taken from the URL.
#include <cstdint>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include <GLES3/gl3.h>
#include <emscripten.h>
#include <emscripten/html5.h>
#include <imgui.h>

#include "i18n/catalog.hpp"
#include "i18n/error_text.hpp"
#include "i18n/translate.hpp"
#include "ui/accessibility_model.hpp"
#include "ui/app.hpp"
#include "ui/draw_fingerprint.hpp"
#include "ui/exercise_session.hpp"
#include "canvas_surface.hpp"
#include "html5_input.hpp"
#include "webgl2_renderer.hpp"

namespace {

constexpr const char* kCanvas = "#canvas";
constexpr const char* kStage = "#stage";  // the canvas fills it (web/site/style.css)
// What an export answers before main made the app: the page calls none of
// them before then.
constexpr const char* kNotStarted = "not started";  // i18n: not shown

struct WebApp {
    std::unique_ptr<splinelab::ui::App> app;
    splinelab::web::WebGL2Renderer renderer;
    double last_time = 0.0;
    unsigned frames = 0;
    // CPU time of the frame's own work (update, tessellation, ImGui), over the
    // last 120 frames: the budget the browser tests and BENCHMARKS.md report.
    double frame_ms[120] = {};
    // The last submitted frame's draw data; an equal frame is not submitted
    // again (the canvas keeps showing it), see ui/draw_fingerprint.hpp.
    std::uint64_t shown = 0;
    bool redraw = true;
    // A language chosen before main created the app (splinelab_set_locale).
    std::string pending_catalog;
    std::vector<unsigned char> pending_font;
    bool locale_pending = false;
};
WebApp g;  // the one instance behind emscripten's C main loop and the JS exports

// Shows a readable message in the page instead of a blank canvas.
EM_JS(void, show_page_error, (const char* message), {
    if (globalThis.splinelabPage) globalThis.splinelabPage.fail(UTF8ToString(message));
});

// Browser side of the shell's requests: downloads, full screen, file import
// and PNG capture are done by the page script (web/site/splinelab-page.js),
// opening an exercise file by web/site/exercise-page.js.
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
EM_JS(void, page_import_exercise, (), {
    if (globalThis.SplineLabExercises) globalThis.SplineLabExercises.openFile();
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
    if (r.import_exercise) page_import_exercise();
    if (r.capture_png) {
        const int x = int(r.canvas_x * pixel_ratio), y = int(r.canvas_y * pixel_ratio);
        const int w = int(r.canvas_w * pixel_ratio), h = int(r.canvas_h * pixel_ratio);
        if (w <= 0 || h <= 0) return;
        std::vector<unsigned char> pixels(std::size_t(w) * std::size_t(h) * 4);
        glReadPixels(x, framebuffer_height - y - h, w, h, GL_RGBA, GL_UNSIGNED_BYTE, pixels.data());
        page_save_png(r.png_filename.c_str(), pixels.data(), w, h);  // rows bottom-up; the page flips them
    }
}

void frame() {
    const splinelab::web::CanvasSize size = splinelab::web::follow_container(kCanvas, kStage);
    const float ratio = size.pixel_ratio();
    if (g.app->prepare_frame(ratio)) {  // the fonts were built for this scale: on the first frame too
        g.renderer.upload_font_atlas();
        g.redraw = true;
    }
    const double now = emscripten_get_now() / 1000.0;
    const double dt = g.last_time > 0 ? now - g.last_time : 1.0 / 60.0;
    g.last_time = now;

    splinelab::web::html5_input_new_frame(ImVec2(float(size.css_width), float(size.css_height)), ratio, float(dt));
    const double work_start = emscripten_get_now();
    ImGui::NewFrame();
    g.app->frame(dt > 0.25 ? 0.25 : dt);
    ImGui::Render();
    g.frame_ms[g.frames % 120] = emscripten_get_now() - work_start;
    splinelab::ui::PlatformRequests requests = g.app->take_requests();
    const std::uint64_t print = splinelab::ui::draw_fingerprint(*ImGui::GetDrawData());
    // A PNG capture reads this frame's pixels back, so it must be drawn.
    if (g.redraw || print != g.shown || requests.capture_png) {
        glViewport(0, 0, size.pixel_width, size.pixel_height);
        const ImVec4 clear = g.app->clear_colour();
        glClearColor(clear.x, clear.y, clear.z, clear.w);
        glClear(GL_COLOR_BUFFER_BIT);
        g.renderer.render(*ImGui::GetDrawData(), size.pixel_width, size.pixel_height);
        g.shown = print;
        g.redraw = false;
    }
    serve_requests(requests, ratio, size.pixel_height);
    ++g.frames;
    // Asked only now, when the first frames are queued: the answer waits for
    // the GPU process (web/webgl2_renderer.hpp).
    if (g.frames == 3) {
        const std::string failure = g.renderer.link_failure();
        if (!failure.empty()) {
            const std::string text = splinelab::i18n::format(
                // TRANSLATORS: {reason} is the browser's own (English) message about the failed shader.
                splinelab::i18n::tr("Spline Lab cannot draw in this browser: {reason}"), {{"reason", failure}});
            show_page_error(text.c_str());
        }
    }
}

std::string& reply_buffer() {
    static std::string buffer;  // valid until the next exported call
    return buffer;
}

// An export's answer for display: "" when it worked, else the error in the
// page's language (the host and the page show it as it comes).
const char* reply_error(const splinelab::Result<void>& result) {
    reply_buffer() = result ? std::string() : splinelab::i18n::error_text(result.failure());
    return reply_buffer().c_str();
}

}  // namespace

// ---- functions the page, the embed API and the browser tests call
extern "C" {
EMSCRIPTEN_KEEPALIVE const char* splinelab_get_state() {
    reply_buffer() = g.app ? g.app->state_json() : "{}";
    return reply_buffer().c_str();
}
EMSCRIPTEN_KEEPALIVE const char* splinelab_set_state(const char* json) {
    if (!g.app) return reply_buffer() = kNotStarted, reply_buffer().c_str();
    return reply_error(g.app->set_state_json(json ? json : ""));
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
// A page's own message (a bad exercise link), shown like the module's notices.
EMSCRIPTEN_KEEPALIVE const char* splinelab_show_notice(const char* text) {
    if (g.app && text) g.app->show_notice(text);
    reply_buffer().clear();
    return reply_buffer().c_str();
}
// The accessible mirror (web/site/a11y-mirror.js): the scene as data, its
// commands, and the newest announcement for the live region.
EMSCRIPTEN_KEEPALIVE const char* splinelab_a11y() {
    reply_buffer() = g.app ? splinelab::ui::accessibility_json(*g.app) : "{}";
    return reply_buffer().c_str();
}
EMSCRIPTEN_KEEPALIVE const char* splinelab_a11y_command(const char* json) {
    reply_buffer() = g.app ? splinelab::ui::run_accessibility_command(*g.app, json ? json : "") : kNotStarted;
    return reply_buffer().c_str();
}
EMSCRIPTEN_KEEPALIVE const char* splinelab_take_announcement() {
    reply_buffer() = g.app ? g.app->take_announcement() : "";
    return reply_buffer().c_str();
}
// Exercises (web/site/exercise-page.js): each returns "" or the error message,
// except the two readers, which return JSON ("null" without an exercise).
EMSCRIPTEN_KEEPALIVE const char* splinelab_open_exercise(const char* json, const char* seed_text) {
    if (!g.app) return reply_buffer() = kNotStarted, reply_buffer().c_str();
    return reply_error(g.app->open_exercise(json ? json : "", splinelab::ui::seed_from_option(seed_text ? seed_text : "")));
}
EMSCRIPTEN_KEEPALIVE const char* splinelab_exercise() {
    reply_buffer() = g.app && g.app->has_exercise() ? g.app->exercise_json() : "null";
    return reply_buffer().c_str();
}
EMSCRIPTEN_KEEPALIVE unsigned splinelab_exercise_revision() { return g.app ? g.app->exercise_revision() : 0; }
EMSCRIPTEN_KEEPALIVE const char* splinelab_exercise_progress() {
    reply_buffer() = g.app && g.app->has_exercise() ? g.app->exercise_progress() : "null";
    return reply_buffer().c_str();
}
EMSCRIPTEN_KEEPALIVE const char* splinelab_resume_exercise(const char* json) {
    if (!g.app) return reply_buffer() = kNotStarted, reply_buffer().c_str();
    return reply_error(g.app->resume_exercise(json ? json : ""));
}
EMSCRIPTEN_KEEPALIVE const char* splinelab_exercise_command(const char* json) {
    if (!g.app) return reply_buffer() = kNotStarted, reply_buffer().c_str();
    return reply_error(g.app->exercise_command(json ? json : ""));
}
// The page's language (web/site/i18n.js): a catalog as the build makes it
// ("" for English) and the locale's font, its bytes in the module's heap
// (none: the built-in font). Returns "" or why the catalog was refused, in
// which case the language stays as it was.
EMSCRIPTEN_KEEPALIVE const char* splinelab_set_locale(const char* catalog_json, const unsigned char* font, int font_len) {
    std::vector<unsigned char> bytes;
    if (font && font_len > 0) bytes.assign(font, font + font_len);
    if (!g.app) {
        // Before main (the page fetched the catalog while the module loaded):
        // checked now, applied by main before the first frame and notice.
        const std::string json = catalog_json ? catalog_json : "";
        if (!json.empty()) {
            const splinelab::Result<splinelab::i18n::Catalog> catalog = splinelab::i18n::Catalog::parse(json);
            if (!catalog) return reply_error(catalog.failure());
        }
        g.pending_catalog = json;
        g.pending_font = std::move(bytes);
        g.locale_pending = true;
        reply_buffer().clear();
        return reply_buffer().c_str();
    }
    return reply_error(g.app->set_locale(catalog_json ? catalog_json : "", std::move(bytes)));
}
EMSCRIPTEN_KEEPALIVE unsigned splinelab_state_revision() { return g.app ? g.app->state_revision() : 0; }
EMSCRIPTEN_KEEPALIVE unsigned splinelab_mirror_revision() { return g.app ? g.app->mirror_revision() : 0; }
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

    if (!web::create_webgl2_context(kCanvas)) {
        show_page_error(i18n::tr("This browser could not create a WebGL 2 context, which Spline Lab needs to draw."));
        return 1;
    }
    ImGui::CreateContext();
    web::html5_input_init(kCanvas);
    g.renderer.init();
    g.app = std::make_unique<ui::App>(options);
    if (g.locale_pending) {
        // Checked when it came, so it cannot fail here.
        (void)g.app->set_locale(g.pending_catalog, std::move(g.pending_font));
        g.pending_catalog.clear();
        g.locale_pending = false;
    }
    for (const auto& w : warnings)
        // TRANSLATORS: {warning} says which option of the page's address was not understood.
        g.app->show_notice(i18n::format(i18n::tr("Link option ignored: {warning}"), {{"warning", w}}));
    emscripten_set_main_loop(frame, 0, false);
    return 0;
}
