// libFuzzer target: the app's load path, headless. One ImGui context and one
// ui::App live for the whole run, as in a page that receives link after link
// and message after message: every input goes through set_state_json (the
// function behind URL state, file import and postMessage). An accepted
// document is then drawn for three frames (the demo rebuilds, lays out and
// draws into ImGui's draw lists). A refused one must leave the state exactly
// as it was (docs/state-format.md: "a failed load keeps the previous scene"),
// which is checked, and gets one frame, the one that shows its notice: the
// frames of an unchanged scene would only repeat what the last accepted
// document already covered, at a few milliseconds each.
// A crash, a sanitizer report, a hang or a refused document that changed the
// state is a finding.
#include <cstdint>
#include <cstdio>
#include <cstdlib>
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
        const std::string before = app_->state_json();
        if (app_->set_state_json(text)) {
            frames(3);
            return;
        }
        if (app_->state_json() != before) {
            std::fprintf(stderr, "fuzz_app_load: a refused document changed the state\nbefore: %s\nafter:  %s\n",
                         before.c_str(), app_->state_json().c_str());
            std::abort();
        }
        frames(1);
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
