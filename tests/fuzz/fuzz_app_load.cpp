// libFuzzer target: the app's load path, headless. One ImGui context and one
// ui::App live for the whole run, as in a page that receives link after link
// and message after message: every input goes through set_state_json (the
// function behind URL state, file import and postMessage), then three frames
// are built (the demo rebuilds, lays out and draws into ImGui's draw lists).
// A crash, a sanitizer report or a hang is a finding; a refused document
// leaves the previous scene, which the next frames keep drawing.
#include <cstdint>
#include <string>

#include <imgui.h>

#include "app.hpp"

namespace {

class HeadlessApp {
public:
    HeadlessApp() {
        ImGui::CreateContext();
        ImGuiIO& io = ImGui::GetIO();
        io.DisplaySize = ImVec2(1024.0f, 720.0f);
        io.DeltaTime = 1.0f / 60.0f;
        io.IniFilename = nullptr;  // no imgui.ini written by a fuzzer
        app_ = new splinelab::ui::App(splinelab::ui::AppOptions{});
        frames(2);
    }
    void load(const std::string& text) {
        app_->set_state_json(text);
        frames(3);
    }

private:
    void frames(int n) {
        for (int i = 0; i < n; ++i) {
            if (app_->prepare_frame(1.0f)) {
                unsigned char* pixels = nullptr;
                int w = 0, h = 0;
                ImGui::GetIO().Fonts->GetTexDataAsRGBA32(&pixels, &w, &h);  // what a backend would upload
            }
            ImGui::NewFrame();
            app_->frame(1.0 / 60.0);
            ImGui::Render();
            app_->take_requests();
        }
    }
    // Never destroyed: libFuzzer exits without unwinding, and a leak report
    // of the one app would hide the real ones.
    splinelab::ui::App* app_;
};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    static HeadlessApp* app = new HeadlessApp();
    app->load(std::string(reinterpret_cast<const char*>(data), size));
    return 0;
}
