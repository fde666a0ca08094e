#include "ui_harness.hpp"

#include <doctest/doctest.h>
#include <imgui_internal.h>

#include "ui/canvas.hpp"
#include "ui/theme.hpp"

namespace splinelab::test {

UiHarness::UiHarness(const std::string& demo, glm::dvec2 size, const std::string& state) : size_(size) {
    context_ = ImGui::CreateContext();
    ImGuiIO& io = ImGui::GetIO();
    io.DisplaySize = ImVec2(float(size.x), float(size.y));
    io.DeltaTime = 1.0f / 60.0f;
    io.KeyMap[ImGuiKey_Z] = 'Z';
    io.KeyMap[ImGuiKey_Y] = 'Y';
    io.KeyMap[ImGuiKey_Escape] = 27;
    for (int k = 0; k < ImGuiKey_COUNT; ++k)  // arrows, Delete, Page Up...: any free index
        if (io.KeyMap[k] < 0) io.KeyMap[k] = 300 + k;
    ui::AppOptions options;
    options.demo = demo;
    options.state_json = state;
    app_ = new ui::App(options);
    frames(3);  // layout settles, the view fits the scene
}

UiHarness::~UiHarness() {
    delete app_;
    ImGui::DestroyContext(context_);
}

void UiHarness::frames(int n) {
    for (int i = 0; i < n; ++i) {
        if (app_->prepare_frame(1.0f)) {
            unsigned char* pixels = nullptr;
            int w = 0, h = 0;
            ImGui::GetIO().Fonts->GetTexDataAsRGBA32(&pixels, &w, &h);  // "uploads" the atlas
        }
        ImGui::NewFrame();
        app_->frame(1.0 / 60.0);
        ImGui::Render();
        ImGuiIO& io = ImGui::GetIO();
        io.MouseWheel = 0.0f;
    }
}

void UiHarness::move_to(glm::dvec2 p) {
    ImGui::GetIO().MousePos = ImVec2(float(p.x), float(p.y));
    frames(1);
}

void UiHarness::press(int button) {
    ImGui::GetIO().MouseDown[button] = true;
    frames(1);
}

void UiHarness::release(int button) {
    ImGui::GetIO().MouseDown[button] = false;
    frames(1);
}

void UiHarness::click(glm::dvec2 p, int button) {
    move_to(p);
    press(button);
    release(button);
}

void UiHarness::double_click(glm::dvec2 p) {
    click(p);
    click(p);
    frames(1);
}

void UiHarness::drag(glm::dvec2 from, glm::dvec2 to, int steps) {
    move_to(from);
    press(0);
    for (int k = 1; k <= steps; ++k) move_to(from + (to - from) * (double(k) / steps));
    release(0);
}

void UiHarness::type(const std::string& text) {
    for (char c : text) {
        ImGui::GetIO().AddInputCharacter(static_cast<unsigned>(c));
        frames(1);
    }
    frames(1);
}

void UiHarness::ctrl_key(ImGuiKey key, bool shift) {
    ImGuiIO& io = ImGui::GetIO();
    const int index = io.KeyMap[key];
    io.KeyCtrl = true;
    io.KeyShift = shift;
    io.KeysDown[index] = true;
    frames(1);
    io.KeysDown[index] = false;
    io.KeyCtrl = false;
    io.KeyShift = false;
    frames(1);
}

void UiHarness::key(ImGuiKey key, bool shift) {
    ImGuiIO& io = ImGui::GetIO();
    const int index = io.KeyMap[key];
    io.KeyShift = shift;
    io.KeysDown[index] = true;
    frames(1);
    io.KeysDown[index] = false;
    io.KeyShift = false;
    frames(1);
}

void UiHarness::wheel(glm::dvec2 at, float clicks) {
    move_to(at);
    ImGui::GetIO().MouseWheel = clicks;
    frames(1);
}

std::vector<glm::dvec2> UiHarness::handles() {
    const state::Json arr = state::Json::parse(app_->handles_json());
    std::vector<glm::dvec2> out;
    for (const auto& p : arr) out.emplace_back(p[0].get<double>(), p[1].get<double>());
    return out;
}

state::Json UiHarness::state() { return state::Json::parse(app_->state_json()); }

glm::dvec2 UiHarness::empty_canvas_point(double clearance) {
    const auto hs = handles();
    // Scan the right two thirds of the window (the canvas, beside the panel).
    for (double y = size_.y * 0.15; y < size_.y * 0.9; y += 17)
        for (double x = size_.x * 0.4; x < size_.x * 0.95; x += 23) {
            bool clear = true;
            for (const auto& h : hs) clear = clear && glm::length(h - glm::dvec2(x, y)) > clearance;
            if (clear) return {x, y};
        }
    FAIL("no empty canvas point found");
    return {0, 0};
}

std::string UiHarness::demo_panel_text() {
    ImGui::NewFrame();
    ImGui::Begin("##panel probe");
    ImGui::LogToBuffer();
    ui::View2D view;
    const ui::Theme theme = ui::make_theme(false);
    ui::Canvas canvas(view, theme, 1.0f, ImGui::GetWindowDrawList(), false);
    app_->demo().panel(canvas, app_->overlay_values());
    const std::string text = GImGui->LogBuffer.c_str();
    ImGui::LogFinish();
    ImGui::End();
    ImGui::Render();
    return text;
}

std::vector<std::string> UiHarness::announcements(int frames_to_run) {
    std::vector<std::string> out;
    for (int i = 0; i < frames_to_run; ++i) {
        frames(1);
        if (std::string a = app_->take_announcement(); !a.empty()) out.push_back(a);
    }
    return out;
}

std::string UiHarness::export_svg() {
    app_->take_requests();
    app_->export_svg();
    frames(1);
    const auto requests = app_->take_requests();
    REQUIRE(requests.files.size() == 1);
    return requests.files[0].bytes;
}

// [SECTION] helpers for reading what the app shows

glm::dvec2 vec2(const state::Json& pair) { return {pair[0].get<double>(), pair[1].get<double>()}; }

glm::dvec2 point(const state::Json& state, std::size_t i) { return vec2(state["points"][i]); }

std::size_t count_of(const std::string& text, const std::string& what) {
    std::size_t n = 0;
    for (auto at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
    return n;
}

state::Json scene_doc(const std::string& demo, state::Json fields) {
    fields["version"] = 1;
    fields["demo"] = demo;
    return fields;
}

std::unique_ptr<ui::Demo> make_demo(const std::string& id) {
    const auto* info = ui::DemoRegistry::instance().find(id);
    REQUIRE(info != nullptr);
    return info->make();
}

const ui::DemoInfo& demo_info(const std::string& id) {
    const auto* info = ui::DemoRegistry::instance().find(id);
    REQUIRE(info != nullptr);
    return *info;
}

std::string load(ui::Demo& demo, const state::Json& fields) { return demo.load(fields).error(); }

}  // namespace splinelab::test
