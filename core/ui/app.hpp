// The application shell shared by web and native: side panel (or bottom
// panel on narrow screens), canvas, demo switching, presets, undo/redo, UI
// scale and theme, lecture mode (help overlay, step-by-step reveal), the
// continuity inspector, and state/figure import and export. The platform code
// owns the window, GL and the ImGui backends, and calls, once per frame:
//   if (app.prepare_frame(pixel_ratio)) { re-upload the font texture }
//   ImGui backends NewFrame; ImGui::NewFrame(); app.frame(dt); ImGui::Render(); draw;
//   then serves app.take_requests() (files, fullscreen, PNG capture, import).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "app_options.hpp"
#include "demo.hpp"
#include "key_map.hpp"
#include "theme.hpp"
#include "undo_history.hpp"
#include "view.hpp"

namespace splinelab::ui {

struct FileExport {
    std::string filename;  // e.g. "splinelab-bezier.json"
    std::string mime;
    std::string bytes;
};

// What the shell asks the platform to do; taken (and cleared) once per frame.
struct PlatformRequests {
    std::vector<FileExport> files;  // download (web) or write to the working folder (native)
    bool toggle_fullscreen = false;
    bool import_state = false;      // open a file picker; deliver the text to set_state_json
    bool capture_png = false;       // read the canvas rectangle back after rendering
    std::string png_filename;
    float canvas_x = 0, canvas_y = 0, canvas_w = 0, canvas_h = 0;  // ImGui pixels
};

class App {
public:
    // Call after ImGui::CreateContext(). Unknown demos fall back to the first
    // registered one, with a notice.
    explicit App(const AppOptions& options);

    // Returns true when the font atlas was rebuilt and must be uploaded again.
    bool prepare_frame(float pixel_ratio);
    void frame(double dt);
    PlatformRequests take_requests();

    const std::string& demo_id() const { return demo_id_; }
    bool select_demo(const std::string& id);

    // The full state document of the current demo.
    std::string state_json() const;
    // Loads a full state document; on error (also shown as a notice) the
    // current state is kept.
    Result<void> set_state_json(const std::string& text);
    // The draggable points in screen pixels (ImGui coordinates): [[x,y],...].
    std::string handles_json() const;
    // Bumped whenever the state may have changed (edits, undo, loads), so the
    // web page can update the URL and notify an embedding host cheaply.
    unsigned state_revision() const { return revision_; }

    // The current demo's descriptor, controls and overlay values.
    const DemoInfo& demo_info() const { return *info_; }
    Demo& demo() { return *demo_; }
    const Overlays& overlay_values() const { return overlays_; }
    // The declared controls with their current values ([control_json...]).
    std::string controls_json() const;
    // Sets a declared control by name, as the panel would (one undo step).
    Result<void> set_control(const std::string& name, double value);
    // Every key of the current demo (shell, overlays, controls, commands), and
    // the keys bound twice.
    KeyMap key_map();

    void set_ui_scale(float scale);
    float ui_scale() const { return ui_scale_; }
    void set_dark(bool dark);
    void show_notice(const std::string& text, double seconds = 6.0);
    // The notice on screen now, or "".
    std::string visible_notice() const { return notice_time_left_ > 0 ? notice_ : std::string(); }
    void fit_view() { fit_pending_ = true; }
    bool undo();
    bool redo();
    void reset_demo();
    // The next frame's canvas is recorded and offered as an SVG file.
    void export_svg() { record_svg_ = true; }

private:
    void side_panel(float width, float height);
    void canvas_area(float width, float height);
    void embed_toolbar(float x, float y);
    void demo_sections(Canvas& panel_canvas);
    void view_section();
    void lecture_section();
    void export_section();
    void help_window();
    void handle_shortcuts();
    void record_history_if_edit_ended();
    void restore(const std::string& state);
    void adopt(std::unique_ptr<Demo> demo, const DemoInfo& info, Overlays overlays);
    void demo_controls(Canvas& panel_canvas);
    void reveal_step(int direction);
    void request_file(const std::string& ext, const std::string& mime, std::string bytes);

    std::unique_ptr<Demo> demo_;
    const DemoInfo* info_ = nullptr;  // the registry's entry, stable for the program's life
    Overlays overlays_;
    std::string demo_id_;
    std::string demo_title_;
    View2D view_;
    Theme theme_;
    float ui_scale_ = 1.0f;
    bool embed_ = false;
    bool panel_open_ = true;
    bool style_dirty_ = true;
    bool fit_pending_ = true;
    bool show_help_ = false;
    bool embed_controls_open_ = false;
    bool show_joint_marks_ = false;
    bool snap_ = false;
    bool record_svg_ = false;
    int reveal_ = -1;  // -1: off; k: overlays 0..k-1 shown
    float font_key_ = 0.0f;
    std::string notice_;
    double notice_time_left_ = 0.0;
    UndoHistory history_;
    unsigned revision_ = 0;
    PlatformRequests requests_;
    float canvas_rect_[4] = {0, 0, 0, 0};
};

}  // namespace splinelab::ui
