// Spline Lab desktop app: an SDL2 window with an OpenGL 3 context, running the
// shared UI layer. `--screenshot out.png` renders a few frames without user
// interaction, writes the PNG and exits (works under Xvfb with Mesa);
// `--hear out.wav` writes the curve's audio trace and exits, with no window.
#include <cstdio>
#include <fstream>
#include <sstream>

#include <SDL.h>
#include <SDL_opengl.h>
#include <imgui.h>
#include <imgui_impl_opengl3.h>
#include <imgui_impl_sdl.h>

#include "audio_out.hpp"
#include "command_line.hpp"
#include "locale_files.hpp"
#include "png_writer.hpp"
#include "wav_writer.hpp"
#include "i18n/translate.hpp"
#include "ui/app.hpp"

namespace {

bool write_file(const std::string& path, const std::string& bytes) {
    std::ofstream out(path, std::ios::binary);
    out << bytes;
    return bool(out);
}

// What the shared shell asks of the platform, served the desktop way: files go
// to the working folder, PNGs are read back from the framebuffer.
void serve_requests(splinelab::ui::App& app, SDL_Window* window, float pixel_ratio, int framebuffer_height,
                    splinelab::native::AudioOut& audio) {
    using namespace splinelab;
    ui::PlatformRequests r = app.take_requests();
    for (const auto& f : r.files)
        app.show_notice(i18n::format(write_file(f.filename, f.bytes) ? i18n::tr("Saved {file}") : i18n::tr("Could not write {file}"),
                                     {{"file", f.filename}}));
    if (r.toggle_fullscreen) {
        const bool full = (SDL_GetWindowFlags(window) & SDL_WINDOW_FULLSCREEN_DESKTOP) != 0;
        SDL_SetWindowFullscreen(window, full ? 0 : SDL_WINDOW_FULLSCREEN_DESKTOP);
    }
    if (const std::string failed = audio.play(r.audio); !failed.empty()) app.show_notice(failed);
    if (r.import_state) app.show_notice(i18n::tr("Drop a state .json file onto the window to import it."));
    if (r.import_exercise) app.show_notice(i18n::tr("Drop an exercise .json file onto the window to open it."));
    if (r.capture_png) {
        const bool ok = native::write_framebuffer_region_png(
            r.png_filename, int(r.canvas_x * pixel_ratio), int(r.canvas_y * pixel_ratio), int(r.canvas_w * pixel_ratio),
            int(r.canvas_h * pixel_ratio), framebuffer_height);
        app.show_notice(i18n::format(ok ? i18n::tr("Saved {file}") : i18n::tr("Could not write {file}"), {{"file", r.png_filename}}));
    }
}

bool read_file(const std::string& path, std::string& out) {
    std::ifstream in(path, std::ios::binary);
    if (!in) return false;
    std::ostringstream ss;
    ss << in.rdbuf();
    out = ss.str();
    return true;
}

// The sound the "y" key plays, as a WAV file: the App needs an ImGui
// context, not a window.
int write_audio_trace(const splinelab::ui::AppOptions& options, const std::string& path) {
    ImGui::CreateContext();
    int status = 0;
    {
        splinelab::ui::App app(options);
        const splinelab::ui::AudioClip clip = app.hear_curve();
        if (clip.stereo.empty()) {
            std::fprintf(stderr, "splinelab-app: demo %s has no curve to play in this scene\n", app.demo_id().c_str());
            status = 1;
        } else if (!splinelab::native::write_stereo_wav(path, clip.stereo, clip.sample_rate)) {
            std::fprintf(stderr, "splinelab-app: cannot write %s\n", path.c_str());
            status = 1;
        } else {
            std::printf("wrote %s (%.2f s at %d Hz, demo %s)\n", path.c_str(),
                        double(clip.stereo.size() / 2) / clip.sample_rate, clip.sample_rate, app.demo_id().c_str());
        }
    }
    ImGui::DestroyContext();
    return status;
}

}  // namespace

int main(int argc, char** argv) {
    using namespace splinelab;
    native::CommandLine cl = native::parse_command_line(argc, argv);
    if (cl.help || !cl.error.empty()) {
        if (!cl.error.empty()) std::fprintf(stderr, "splinelab-app: %s\n", cl.error.c_str());
        std::fputs(native::usage(), cl.help ? stdout : stderr);
        return cl.help ? 0 : 2;
    }
    if (cl.list_demos) {
        for (const auto* d : ui::DemoRegistry::instance().list()) std::printf("%s\n", d->id.c_str());
        return 0;
    }
    if (!cl.state_file.empty()) {
        std::string text;
        if (!read_file(cl.state_file, text)) {
            std::fprintf(stderr, "splinelab-app: cannot read %s\n", cl.state_file.c_str());
            return 2;
        }
        cl.options.emplace_back("state", text);
    }
    std::string exercise;
    if (!cl.exercise_file.empty() && !read_file(cl.exercise_file, exercise)) {
        std::fprintf(stderr, "splinelab-app: cannot read %s\n", cl.exercise_file.c_str());
        return 2;
    }
    std::vector<std::string> warnings;
    const ui::AppOptions options = ui::parse_app_options(cl.options, warnings);
    for (const auto& w : warnings) std::fprintf(stderr, "splinelab-app: warning: %s\n", w.c_str());
    if (!cl.hear.empty()) return write_audio_trace(options, cl.hear);

    if (SDL_Init(SDL_INIT_VIDEO | SDL_INIT_TIMER) != 0) {
        std::fprintf(stderr, "splinelab-app: SDL_Init failed: %s\n", SDL_GetError());
        return 1;
    }
    SDL_GL_SetAttribute(SDL_GL_CONTEXT_PROFILE_MASK, SDL_GL_CONTEXT_PROFILE_CORE);
    SDL_GL_SetAttribute(SDL_GL_CONTEXT_MAJOR_VERSION, 3);
    SDL_GL_SetAttribute(SDL_GL_CONTEXT_MINOR_VERSION, 2);
    SDL_GL_SetAttribute(SDL_GL_CONTEXT_FLAGS, SDL_GL_CONTEXT_FORWARD_COMPATIBLE_FLAG);
    SDL_GL_SetAttribute(SDL_GL_DOUBLEBUFFER, 1);
    // The product's name, in every language.  i18n: not shown
    SDL_Window* window = SDL_CreateWindow("Spline Lab", SDL_WINDOWPOS_CENTERED, SDL_WINDOWPOS_CENTERED, cl.width,
                                          cl.height, SDL_WINDOW_OPENGL | SDL_WINDOW_RESIZABLE | SDL_WINDOW_ALLOW_HIGHDPI);
    SDL_GLContext gl = window ? SDL_GL_CreateContext(window) : nullptr;
    if (!gl) {
        std::fprintf(stderr, "splinelab-app: cannot create an OpenGL 3.2 window: %s\n", SDL_GetError());
        return 1;
    }
    SDL_GL_MakeCurrent(window, gl);
    SDL_GL_SetSwapInterval(cl.screenshot.empty() ? 1 : 0);

    IMGUI_CHECKVERSION();
    ImGui::CreateContext();
    ImGui_ImplSDL2_InitForOpenGL(window, gl);
    ImGui_ImplOpenGL3_Init("#version 150");
    {
        ui::App app(options);
        const std::string folder = native::locale_folder();
        if (Result<void> lang = native::load_locale(app, native::chosen_locale(cl.lang, folder), folder); !lang) {
            std::fprintf(stderr, "splinelab-app: %s\n", lang.error().c_str());  // i18n: not shown
            if (!cl.lang.empty()) return 2;
        }
        if (!exercise.empty())
            if (Result<void> opened = app.open_exercise(exercise, ui::seed_from_option(cl.seed)); !opened) {
                std::fprintf(stderr, "splinelab-app: %s: %s\n", cl.exercise_file.c_str(), opened.error().c_str());
                return 2;
            }
        native::AudioOut audio;
        bool running = true;
        long frames_drawn = 0;
        bool screenshot_failed = false;
        Uint64 last = SDL_GetPerformanceCounter();
        while (running) {
            SDL_Event ev;
            while (SDL_PollEvent(&ev)) {
                ImGui_ImplSDL2_ProcessEvent(&ev);
                if (ev.type == SDL_QUIT) running = false;
                if (ev.type == SDL_DROPFILE) {
                    std::string text;
                    if (read_file(ev.drop.file, text)) app.import_document(text);  // a state or an exercise
                    SDL_free(ev.drop.file);
                }
            }
            int ww = 0, wh = 0, fw = 0, fh = 0;
            SDL_GetWindowSize(window, &ww, &wh);
            SDL_GL_GetDrawableSize(window, &fw, &fh);
            // The first ImGui_ImplOpenGL3_NewFrame makes the font texture with its
            // other device objects; making it here too would upload it twice.
            if (app.prepare_frame(ww > 0 ? float(fw) / float(ww) : 1.0f) && frames_drawn > 0) {
                ImGui_ImplOpenGL3_DestroyFontsTexture();
                ImGui_ImplOpenGL3_CreateFontsTexture();
            }
            const Uint64 now = SDL_GetPerformanceCounter();
            const double dt = double(now - last) / double(SDL_GetPerformanceFrequency());
            last = now;

            ImGui_ImplOpenGL3_NewFrame();
            ImGui_ImplSDL2_NewFrame();
            ImGui::NewFrame();
            app.frame(cl.screenshot.empty() ? dt : 1.0 / 60.0);
            ImGui::Render();
            glViewport(0, 0, fw, fh);
            const ImVec4 clear = app.clear_colour();
            glClearColor(clear.x, clear.y, clear.z, clear.w);
            glClear(GL_COLOR_BUFFER_BIT);
            ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
            ++frames_drawn;
            serve_requests(app, window, ww > 0 ? float(fw) / float(ww) : 1.0f, fh, audio);

            if (!cl.screenshot.empty() && frames_drawn >= cl.frames) {
                const bool ok = native::write_framebuffer_png(cl.screenshot, fw, fh);
                if (!ok) std::fprintf(stderr, "splinelab-app: cannot write %s\n", cl.screenshot.c_str());
                else std::printf("wrote %s (%dx%d, demo %s)\n", cl.screenshot.c_str(), fw, fh, app.demo_id().c_str());
                running = false;
                screenshot_failed = !ok;
            }
            SDL_GL_SwapWindow(window);
        }
        if (screenshot_failed) return 1;
    }
    ImGui_ImplOpenGL3_Shutdown();
    ImGui_ImplSDL2_Shutdown();
    ImGui::DestroyContext();
    SDL_GL_DeleteContext(gl);
    SDL_DestroyWindow(window);
    SDL_Quit();
    return 0;
}
