// The application shell shared by web and native: side panel (or bottom
// panel on narrow screens), canvas, demo switching, presets, undo/redo, UI
// scale and theme, lecture mode (help overlay, step-by-step reveal), the
// continuity inspector, and state/figure import and export. The platform code
// owns the window, GL and the ImGui backends, and calls, once per frame:
//   if (app.prepare_frame(pixel_ratio)) { re-upload the font texture }
//   ImGui backends NewFrame; ImGui::NewFrame(); app.frame(dt); ImGui::Render();
//   clear to app.clear_colour(), draw;
//   then serves app.take_requests() (files, fullscreen, PNG capture, import).
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "announcer.hpp"
#include "app_options.hpp"
#include "demo.hpp"
#include "exercise_session.hpp"
#include "handle_edit.hpp"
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

// Sound for the platform to play: interleaved stereo samples (L, R, L, R...)
// in [-1, 1] at `sample_rate` frames per second.
struct AudioClip {
    int sample_rate = 0;
    std::vector<float> stereo;
};

// A draggable point as the keyboard and the accessible mirror see it.
struct HandleInfo {
    std::size_t index;
    std::string name;  // "P2"
    std::string role;  // "control point"
    glm::dvec2 world;  // where the mouse picks it: a 3D scene's projection
    bool selected;
    std::optional<glm::dvec3> scene;  // a 3D scene's point in its own coordinates (Demo::scene_points)
};

// What the shell asks the platform to do; taken (and cleared) once per frame.
struct PlatformRequests {
    std::vector<FileExport> files;  // download (web) or write to the working folder (native)
    bool toggle_fullscreen = false;
    bool import_state = false;      // open a file picker; deliver the text to set_state_json
    bool import_exercise = false;   // open a file picker; deliver the text to open_exercise
    bool capture_png = false;       // read the canvas rectangle back after rendering
    std::string png_filename;
    // Escape on the canvas with nothing to cancel: move the keyboard focus
    // out of the demo to the page (web); nothing natively.
    bool release_focus = false;
    AudioClip audio;                // the curve as sound ("hear the curve"), empty if none
    float canvas_x = 0, canvas_y = 0, canvas_w = 0, canvas_h = 0;  // ImGui pixels
};

class App {
public:
    // Call after ImGui::CreateContext(). Unknown demos fall back to the first
    // registered one, with a notice.
    explicit App(const AppOptions& options);

    // Returns true when the font atlas was rebuilt and must be uploaded again.
    bool prepare_frame(float pixel_ratio);
    // What the platform clears the framebuffer to before drawing: the window
    // colour, which the full-screen window does not fill itself (frame()).
    ImVec4 clear_colour() const;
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
    // Bumped whenever anything the accessible mirror shows may have changed:
    // the state (state_revision), the selected point, a control's value,
    // range or enabled state, the description and the demo's result tables.
    // Selecting a point or a knot by its key edits no state, yet changes the
    // controls that follow the selection. Compared when asked (the page's
    // mirror polls a few times a second), so a frame pays nothing for it.
    unsigned mirror_revision();

    // The current demo's descriptor, controls and overlay values.
    const DemoInfo& demo_info() const { return *info_; }
    Demo& demo() { return *demo_; }
    const Overlays& overlay_values() const { return overlays_; }
    // The declared controls with their current values ([control_json...]).
    std::string controls_json() const;
    // The current demo's control `name`, or null. Looked up on every call:
    // a load swaps the demo instance, and with it every control.
    Control* control(const std::string& name);
    // Sets a declared control by name, as the panel would (one undo step).
    Result<void> set_control(const std::string& name, double value);
    // Every key of the current demo (shell, overlays, controls, commands), and
    // the keys bound twice.
    KeyMap key_map();

    // [SECTION] keyboard and screen reader access (app_access.cpp)
    // Handles are those of demo().handles(overlays), in that order.
    std::vector<HandleInfo> handle_infos() const;
    int selected_handle() const { return selected_; }
    // Selects handle i (-1: none); false if there is no such handle.
    bool select_handle(int i);
    // Edits through the demo's point editor, as the mouse would make them,
    // applied in the next frame (one per frame, in order): one undo step and
    // an announcement each. Errors (checked now): no such handle, a
    // coordinate that is not finite or beyond the state format's bound.
    Result<void> move_handle(std::size_t i, glm::dvec2 world);
    Result<void> add_handle(glm::dvec2 world);
    Result<void> delete_handle(std::size_t i);
    // Moves point i of a 3D scene to p in the scene's own coordinates
    // (Demo::scene_points), now: one undo step and an announcement. Errors:
    // no such point, a coordinate that is not finite, or the demo's refusal.
    Result<void> move_scene_point(std::size_t i, glm::dvec3 p);
    // The current scene in a few sentences (also in the explanation panel).
    std::string describe() const;
    // The newest announcement since the last call ("" if none): what the last
    // edit did ("P2 moved to (1.50, 2.00). Joint 1 is now C1."), at most about
    // two a second while dragging, and one when the drag ends.
    std::string take_announcement() { return announcer_.take(); }
    // The curve as sound, also put in PlatformRequests::audio by its key.
    AudioClip hear_curve() const;
    // The non-character keys of the canvas (arrows, Delete...) for the help
    // overlay and the docs; the character keys are in key_map().
    static const std::vector<std::pair<std::string, std::string>>& canvas_keys();

    // The language of every text (core/ui/app_locale.cpp): a catalog as the
    // build makes it (core/i18n/catalog.hpp; "" for English, the source) and
    // a font with the locale's glyphs (empty: the built-in font's). The font
    // atlas is rebuilt at the next prepare_frame. A bad catalog changes nothing.
    Result<void> set_locale(std::string_view catalog_json, std::vector<unsigned char> font_ttf);
    std::string locale() const;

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

    // [SECTION] exercises (app_exercise.cpp; docs/exercise-format.md)
    // Opens an exercise on the variant of `seed`: its start replaces the
    // scene (undo starts there) and from then on every edit, whatever its
    // route, that changes a locked value is undone with a notice naming it.
    // On error (a notice too) nothing changes.
    Result<void> open_exercise(const std::string& exercise_json, std::uint64_t seed);
    void close_exercise();
    bool has_exercise() const { return exercise_.has_value(); }
    const ExerciseSession* exercise_session() const { return exercise_ ? &*exercise_ : nullptr; }
    // ExerciseSession::to_json() as text, "null" when none is open.
    std::string exercise_json() const;
    // Bumped on every check (a new result), and on open, reset, a new variant, resume and close.
    unsigned exercise_revision() const { return exercise_revision_; }
    // ExerciseSession::progress_json with the scene now; "null" when none is open.
    std::string exercise_progress() const;
    // Restores a progress of the open exercise (any seed): scene, checks, hints, answers.
    Result<void> resume_exercise(const std::string& progress_json);
    // {"action": "check" | "hint" | "solution" | "reset" | "new-variant" | "answer" | "close",
    //  "id" (answer: the question), "value" (answer: a number, an option's index, or null to clear),
    //  "seed" (new-variant, optional: a number or a text; default the next seed of this one)}
    Result<void> exercise_command(const std::string& command_json);
    // A dropped or opened file: an exercise document ("format": "splinelab-exercise")
    // opens as an exercise on `seed`, anything else loads as a state.
    Result<void> import_document(const std::string& text, std::uint64_t seed = 0);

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
    // app_access.cpp
    void keyboard_commands();
    void add_access_keys(KeyMap& keys);
    void move_selected(glm::dvec2 direction_px, bool fine);
    // A 3D scene's selected point one key step along the view's ground axes
    // (x: right, y: ahead) and z; false in 2D or with nothing selected.
    bool step_scene_point(glm::dvec3 keys, bool fine);
    void cycle_selection(int direction);
    void cycle_overlapping();
    void step_parameter(int direction);
    void escape_pressed();
    void after_canvas_edits();
    void draw_focus_ring(Canvas& canvas) const;
    // `subject`: what the sentence is about, for the announcer (a point's
    // name, a control's); "" for the general remarks.
    void announce(const std::string& what, bool dragging, const std::string& subject = {});
    // A declared control was operated (panel, key or mirror): announce its
    // new value, and the points and joints it changed; while a panel slider
    // is dragged, at most one per interval (flush_held_announcement).
    void control_operated(const Control& control, std::size_t points_before, bool continuous);
    void control_key(Control& control);
    // A demo's own key command, said by what it changed: the declared
    // controls whose value moved, else the command's label.
    void demo_command(const KeyCommand& command);
    // Says each canvas notice of this frame that the last frame did not show.
    void speak_new_notices(const std::vector<std::string>& notices);
    void flush_held_announcement();
    std::vector<std::string> current_joint_labels() const;
    // app_exercise.cpp
    // The document state_json() writes for a demo instance and its overlays.
    static std::string document_json(const Demo& demo, const DemoInfo& info, const Overlays& overlays);
    // What state_json() would be once `text` is loaded, without loading it.
    Result<state::Json> saved_form(const std::string& text) const;
    // Whether the open exercise's locks allow `document` (always without one).
    Result<void> exercise_allows(const std::string& document) const;
    // Once per frame: accepts the scene, or puts the last accepted one back
    // and says which locked value the edit changed.
    void guard_exercise_locks();
    Result<void> start_exercise(ExerciseSession session);
    // The scene of a session just started or resumed: where undo stops and the locks start from.
    void exercise_scene_taken();
    void exercise_section();
    void draw_exercise_locks(Canvas& canvas) const;
    void add_exercise_keys(KeyMap& keys);
    Result<void> run_exercise_action(const state::Json& command);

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
    HandleEditChannel edits_;
    Announcer announcer_;
    int selected_ = -1;
    int editor_selected_ = -1;
    int dragged_handle_ = -1;       // the handle a mouse drag moves, for its final announcement  // the editor's selection last frame, to follow mouse picks
    bool history_pending_ = false;  // a queued edit was applied: record one undo step
    double clock_ = 0.0;            // seconds since start, for rate limits
    std::vector<std::string> joint_labels_;  // the joints' classes at the last announcement
    std::vector<std::string> notices_said_;  // the canvas notices of the last frame
    std::string mirror_fingerprint_;  // what mirror_revision() last saw
    unsigned mirror_revision_ = 0;
    std::optional<ExerciseSession> exercise_;
    std::string exercise_accepted_;  // the last scene the locks allowed
    unsigned exercise_revision_ = 0;
    bool drag_cancelled_by_lock_ = false;  // its notice is the drag's last word, not "Drag cancelled."
    mutable std::string description_;
    mutable unsigned description_revision_ = ~0u;
    mutable double description_time_ = -1.0;
    mutable const void* description_catalog_ = nullptr;  // the language it was made in
};

}  // namespace splinelab::ui
