#include "app.hpp"

#include <algorithm>
#include <cmath>

#include <imgui.h>

#include "fonts.hpp"
#include "state/scene_document.hpp"

namespace splinelab::ui {

App::App(const AppOptions& options)
    : theme_(make_theme(options.dark)), ui_scale_(std::clamp(options.ui_scale, 1.0f, 3.0f)), embed_(options.embed) {
    ImGui::GetIO().IniFilename = nullptr;  // no imgui.ini next to the page or binary
    if (!select_demo(options.demo)) {
        const auto all = DemoRegistry::instance().list();
        if (!all.empty()) select_demo(all.front()->id);
        show_notice("Unknown demo \"" + options.demo + "\"; showing " + demo_title_ + " instead.");
    }
    if (!options.state_json.empty()) {
        const std::string err = set_state_json(options.state_json);
        if (!err.empty()) show_notice("The shared state could not be used: " + err + ". Showing the default scene.");
    }
}

bool App::select_demo(const std::string& id) {
    const DemoInfo* info = DemoRegistry::instance().find(id);
    if (!info) return false;
    demo_ = info->make();
    demo_id_ = info->id;
    demo_title_ = info->title;
    fit_pending_ = true;
    return true;
}

bool App::prepare_frame(float pixel_ratio) {
    if (style_dirty_) {
        apply_imgui_style(theme_, ui_scale_);
        style_dirty_ = false;
    }
    const float key = ui_scale_ * std::max(pixel_ratio, 0.5f);
    if (key == font_key_) return false;
    load_ui_font(ui_scale_, std::max(pixel_ratio, 0.5f));
    font_key_ = key;
    return true;
}

void App::set_ui_scale(float scale) {
    ui_scale_ = std::clamp(scale, 1.0f, 3.0f);
    style_dirty_ = true;
}

void App::set_dark(bool dark) {
    theme_ = make_theme(dark);
    style_dirty_ = true;
}

void App::show_notice(const std::string& text, double seconds) {
    notice_ = text;
    notice_time_left_ = seconds;
}

void App::fit_view() { fit_pending_ = true; }

std::string App::state_json() const {
    if (!demo_) return "{}";
    return state::make_scene_document(demo_id_, demo_->save_state()).dump();
}

std::string App::set_state_json(const std::string& text) {
    auto doc = state::parse_scene_document(text);
    if (!doc) {
        show_notice("Could not load the state: " + doc.error());
        return doc.error();
    }
    if (doc->demo != demo_id_ && !select_demo(doc->demo)) {
        const std::string err = "unknown demo \"" + doc->demo + "\"";
        show_notice("Could not load the state: " + err);
        return err;
    }
    const std::string err = demo_->load_state(doc->body);
    if (!err.empty()) show_notice("Could not load the state: " + err);
    else fit_pending_ = true;
    return err;
}

std::string App::handles_json() const {
    state::Json arr = state::Json::array();
    if (demo_)
        for (const auto& h : demo_->handles()) {
            const glm::dvec2 s = view_.to_screen(h);
            arr.push_back({s.x, s.y});
        }
    return arr.dump();
}

void App::frame(double dt) {
    const ImGuiViewport* vp = ImGui::GetMainViewport();
    ImGui::SetNextWindowPos(vp->WorkPos);
    ImGui::SetNextWindowSize(vp->WorkSize);
    ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, {0, 0});
    ImGui::Begin("##splinelab", nullptr,
                 ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoSavedSettings |
                     ImGuiWindowFlags_NoBringToFrontOnFocus | ImGuiWindowFlags_NoScrollWithMouse);
    ImGui::PopStyleVar();
    if (demo_) demo_->advance(dt);
    if (panel_open_ && !embed_) side_panel();
    canvas_area();
    ImGui::End();
    notice_time_left_ -= dt;
}

void App::side_panel() {
    const float width = std::min(330.0f * ui_scale_, ImGui::GetContentRegionAvail().x * 0.5f);
    ImGui::BeginChild("##panel", {width, 0}, true);
    ImGui::TextUnformatted(demo_title_.c_str());
    ImGui::Separator();
    if (ImGui::CollapsingHeader("View", ImGuiTreeNodeFlags_DefaultOpen)) {
        float scale = ui_scale_;
        if (ImGui::SliderFloat("UI scale", &scale, 1.0f, 3.0f, "%.2fx")) set_ui_scale(scale);
        bool dark = theme_.dark;
        if (ImGui::Checkbox("Dark theme", &dark)) set_dark(dark);
        ImGui::SameLine();
        if (ImGui::Button("Fit view")) fit_view();
    }
    if (demo_ && ImGui::CollapsingHeader("Demo", ImGuiTreeNodeFlags_DefaultOpen)) {
        View2D& v = view_;
        Canvas canvas(v, theme_, ui_scale_, ImGui::GetWindowDrawList(), false);
        demo_->controls(canvas);
    }
    ImGui::EndChild();
    ImGui::SameLine(0, 0);
}

void App::canvas_area() {
    const ImVec2 origin = ImGui::GetCursorScreenPos();
    ImVec2 size = ImGui::GetContentRegionAvail();
    size.x = std::max(size.x, 1.0f);
    size.y = std::max(size.y, 1.0f);
    // One invisible button over the canvas takes the mouse, so ImGui does not
    // treat canvas drags as window drags.
    ImGui::InvisibleButton("##canvas", size,
                           ImGuiButtonFlags_MouseButtonLeft | ImGuiButtonFlags_MouseButtonRight |
                               ImGuiButtonFlags_MouseButtonMiddle);
    const bool hovered = ImGui::IsItemHovered() || ImGui::IsItemActive();
    view_.set_viewport({origin.x, origin.y}, {size.x, size.y});
    if (fit_pending_ && demo_) {
        const auto h = demo_->handles();
        if (!h.empty()) view_.fit(bounds_of(h), 60.0 * ui_scale_);
        fit_pending_ = false;
    }

    ImDrawList* dl = ImGui::GetWindowDrawList();
    const ImVec2 end{origin.x + size.x, origin.y + size.y};
    dl->PushClipRect(origin, end, true);
    dl->AddRectFilled(origin, end, theme_.background);
    Canvas canvas(view_, theme_, ui_scale_, dl, hovered);
    canvas.grid();
    if (demo_) demo_->draw(canvas);
    if (notice_time_left_ > 0 && !notice_.empty()) canvas.notice(notice_);
    dl->PopClipRect();

    // Toolbar corner: panel toggle. In embed mode the panel never shows.
    if (!embed_) {
        ImGui::SetCursorScreenPos({origin.x + 6 * ui_scale_, origin.y + 6 * ui_scale_});
        if (ImGui::SmallButton(panel_open_ ? "<" : ">")) panel_open_ = !panel_open_;
        if (ImGui::IsItemHovered()) ImGui::SetTooltip(panel_open_ ? "Hide the panel" : "Show the panel");
    }
}

}  // namespace splinelab::ui
