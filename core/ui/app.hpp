// The application shell shared by web and native: side panel, canvas, demo
// switching, UI scale and theme, state import/export. The platform code owns
// the window, GL and the ImGui backends, and calls, once per frame:
//   if (app.prepare_frame(pixel_ratio)) { re-upload the font texture }
//   ImGui backends NewFrame; ImGui::NewFrame(); app.frame(dt); ImGui::Render(); draw.
#pragma once

#include <memory>
#include <string>

#include "app_options.hpp"
#include "demo.hpp"
#include "theme.hpp"
#include "view.hpp"

namespace splinelab::ui {

class App {
public:
    // Call after ImGui::CreateContext(). Unknown demos fall back to the first
    // registered one, with a notice.
    explicit App(const AppOptions& options);

    // Returns true when the font atlas was rebuilt and must be uploaded again.
    bool prepare_frame(float pixel_ratio);
    void frame(double dt);

    const std::string& demo_id() const { return demo_id_; }
    bool select_demo(const std::string& id);

    // The full state document of the current demo.
    std::string state_json() const;
    // Loads a full state document; returns "" or the error (shown as a notice).
    // The current state is kept on error.
    std::string set_state_json(const std::string& text);
    // The draggable points in screen pixels (ImGui coordinates): [[x,y],...].
    std::string handles_json() const;

    void set_ui_scale(float scale);
    float ui_scale() const { return ui_scale_; }
    void set_dark(bool dark);
    void show_notice(const std::string& text, double seconds = 6.0);
    void fit_view();

private:
    void side_panel();
    void canvas_area();

    std::unique_ptr<Demo> demo_;
    std::string demo_id_;
    std::string demo_title_;
    View2D view_;
    Theme theme_;
    float ui_scale_ = 1.0f;
    bool embed_ = false;
    bool panel_open_ = true;
    bool style_dirty_ = true;
    bool fit_pending_ = true;
    float font_key_ = 0.0f;  // ui_scale * pixel_ratio the atlas was built for
    std::string notice_;
    double notice_time_left_ = 0.0;
};

}  // namespace splinelab::ui
