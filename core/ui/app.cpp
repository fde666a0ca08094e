#include "app.hpp"

#include <algorithm>
#include <cmath>

#include <imgui.h>

#include "continuity_panel.hpp"
#include "fonts.hpp"
#include "i18n/error_text.hpp"
#include "i18n/translate.hpp"
#include "state/scene_document.hpp"
#include "widgets.hpp"

namespace splinelab::ui {

using i18n::format;
using i18n::tr;
using i18n::trc;

namespace {

// A header's or window's label: the translated text, with an id of its own
// so its open state survives a change of language.
std::string stable_label(const char* text, const char* id) { return std::string(text) + "###" + id; }

}  // namespace

// [SECTION] construction, demo switching, state

App::App(const AppOptions& options)
    : theme_(make_theme(options.dark)), ui_scale_(std::clamp(options.ui_scale, 1.0f, 3.0f)), embed_(options.embed) {
    ImGui::GetIO().IniFilename = nullptr;  // no imgui.ini next to the page or binary
    if (!select_demo(options.demo)) {
        const auto all = DemoRegistry::instance().list();
        if (!all.empty()) select_demo(all.front()->id);
        show_notice(format(tr("Unknown demo \"{demo}\"; showing {title} instead."),
                           {{"demo", options.demo}, {"title", tr(demo_title_)}}));
    }
    if (!options.notice.empty()) show_notice(options.notice);
    if (options.select >= 0) select_handle(options.select);
    if (!options.state_json.empty()) {
        const Result<void> loaded = set_state_json(options.state_json);
        if (!loaded)
            show_notice(format(tr("The shared state could not be used ({reason}). Showing the default scene."),
                               {{"reason", i18n::error_text(loaded.failure())}}));
        history_.reset(state_json());  // the opened scene is where undo stops
    }
}

void App::adopt(std::unique_ptr<Demo> demo, const DemoInfo& info, Overlays overlays) {
    demo_ = std::move(demo);
    info_ = &info;
    overlays_ = std::move(overlays);
    demo_id_ = info.id;
    demo_title_ = info.title;
    fit_pending_ = true;
    reveal_ = -1;
    ++revision_;
    selected_ = editor_selected_ = dragged_handle_ = -1;
    edits_ = HandleEditChannel{};
    joint_labels_ = current_joint_labels();
}

bool App::select_demo(const std::string& id) {
    const DemoInfo* info = DemoRegistry::instance().find(id);
    if (!info) return false;
    if (exercise_) close_exercise();
    adopt(info->make(), *info, Overlays(info->overlays));
    history_.reset(state_json());
    return true;
}

void App::reset_demo() {
    if (exercise_) exercise_command(R"({"action": "reset"})");  // the exercise's start, not the demo's
    else select_demo(demo_id_);
}

std::string App::state_json() const {
    return demo_ ? document_json(*demo_, *info_, overlays_) : "{}";
}

Result<void> App::set_state_json(const std::string& text) {
    const auto fail = [this](Error error) -> Result<void> {
        show_notice(format(tr("Could not load the state: {reason}."), {{"reason", i18n::error_text(error)}}));
        return error;
    };
    auto doc = state::parse_scene_document(text);
    if (!doc) return fail(doc.failure());
    const DemoInfo* info = DemoRegistry::instance().find(doc->demo);
    if (!info) {
        // A web page's module carries its own demo only (web/CMakeLists.txt),
        // so a scene saved on another page lands here: say which demos this one has.
        std::string here;
        for (const auto* d : DemoRegistry::instance().list()) here += (here.empty() ? "" : ", ") + d->id;
        return fail(make_error(ErrorCode::unknown_demo, "demo", N_("unknown demo \"{demo}\" (the demos here: {demos})"),
                               {{"demo", doc->demo}, {"demos", here}}));
    }
    // Load into a fresh instance and swap it in only on success, so a bad
    // document never leaves a half-loaded scene behind.
    // The demo's state reader first (it checks "overlays" too), so the app
    // names the same problem as the CLI.
    std::unique_ptr<Demo> candidate = info->make();
    if (Result<void> loaded = candidate->load(doc->body); !loaded) return fail(loaded.failure());
    auto overlays = read_overlays(doc->body, info->overlays, Overlays(info->overlays));
    if (!overlays) return fail(overlays.failure());
    const std::string notice = candidate->load_notice();
    if (Result<void> allowed = exercise_allows(document_json(*candidate, *info, *overlays)); !allowed)
        return fail(allowed.failure());
    const bool same_demo = info->id == demo_id_;
    adopt(std::move(candidate), *info, std::move(overlays).value());
    if (same_demo) history_.record(state_json());
    else history_.reset(state_json());
    if (!notice.empty()) show_notice(notice);
    return {};
}

std::string App::handles_json() const {
    state::Json arr = state::Json::array();
    if (demo_)
        for (const auto& h : demo_->handles(overlays_)) {
            const glm::dvec2 s = view_.to_screen(h);
            arr.push_back({s.x, s.y});
        }
    return arr.dump();
}

std::string App::controls_json() const {
    state::Json arr = state::Json::array();
    if (demo_)
        for (const Control& c : demo_->controls()) arr.push_back(control_json(c));
    return arr.dump();
}

Control* App::control(const std::string& name) {
    if (demo_)
        for (Control& c : demo_->controls())
            if (c.spec.name == name) return &c;
    return nullptr;
}

Result<void> App::set_control(const std::string& name, double value) {
    Control* c = control(name);
    if (!c) return make_error(ErrorCode::unknown_field, name, N_("no control \"{name}\" in this demo"), {{"name", name}});
    const std::size_t points = demo_->handles(overlays_).size();
    const std::string before = state_json();
    Result<void> set = set_control_value(*c, value);
    if (set && !(set = exercise_allows(state_json()))) restore(before);  // a locked control
    if (set) control_operated(*c, points, false);
    if (set && history_.record(state_json())) ++revision_;
    return set;
}

void App::restore(const std::string& state) {
    // Overlays and fields both come back; the history keeps its position.
    auto doc = state::parse_scene_document(state);
    if (doc && demo_) {
        if (auto overlays = read_overlays(doc->body, info_->overlays, overlays_)) overlays_ = std::move(overlays).value();
        demo_->load(doc->body);
        joint_labels_ = current_joint_labels();
    }
    ++revision_;
}

bool App::undo() {
    if (!history_.can_undo()) return false;
    restore(history_.undo());
    return true;
}

bool App::redo() {
    if (!history_.can_redo()) return false;
    restore(history_.redo());
    return true;
}

void App::record_history_if_edit_ended() {
    // An edit gesture ends when the last mouse button is released or a key is
    // typed with no button held: one undo step per drag, not per frame.
    const ImGuiIO& io = ImGui::GetIO();
    const bool any_down = io.MouseDown[0] || io.MouseDown[1] || io.MouseDown[2];
    const bool released = io.MouseReleased[0] || io.MouseReleased[1] || io.MouseReleased[2];
    bool typed = io.InputQueueCharacters.Size > 0;
    for (int k = 0; k < IM_ARRAYSIZE(io.KeysDownDuration); ++k) typed = typed || io.KeysDownDuration[k] == 0.0f;
    if (!any_down && (released || typed) && history_.record(state_json())) ++revision_;
}

// [SECTION] settings

bool App::prepare_frame(float pixel_ratio) {
    if (style_dirty_) {
        apply_imgui_style(theme_, ui_scale_);
        style_dirty_ = false;
    }
    const float ratio = std::clamp(pixel_ratio, 0.5f, 4.0f);
    const float key = ui_scale_ * ratio;
    if (key == font_key_) return false;
    load_ui_font(ui_scale_, ratio);
    font_key_ = key;
    return true;
}

ImVec4 App::clear_colour() const {
    ImVec4 colour = ImGui::GetStyle().Colors[ImGuiCol_WindowBg];
    colour.w = 1.0f;  // an opaque canvas
    return colour;
}

void App::set_ui_scale(float scale) {
    ui_scale_ = std::clamp(scale, 1.0f, 3.0f);
    style_dirty_ = true;
    fit_pending_ = true;
}

void App::set_dark(bool dark) {
    theme_ = make_theme(dark);
    style_dirty_ = true;
}

void App::show_notice(const std::string& text, double seconds) {
    notice_ = text;
    notice_time_left_ = seconds;
}

PlatformRequests App::take_requests() {
    PlatformRequests out = std::move(requests_);
    requests_ = PlatformRequests{};
    return out;
}

void App::request_file(const std::string& ext, const std::string& mime, std::string bytes) {
    requests_.files.push_back({"splinelab-" + demo_id_ + "." + ext, mime, std::move(bytes)});
}

void App::reveal_step(int direction) {
    if (!demo_ || info_->overlays.empty()) return;
    const int n = static_cast<int>(info_->overlays.size());
    reveal_ = reveal_ < 0 ? 0 : std::clamp(reveal_ + direction, 0, n);
    for (int i = 0; i < n; ++i) overlays_.set(std::size_t(i), i < reveal_);
    if (reveal_ == n && direction > 0) show_notice(tr("All overlays shown. Press B to step back."), 3.0);
}

// [SECTION] per frame

KeyMap App::key_map() {
    KeyMap keys;
    // The labels are in the active language: the help overlay, the page's
    // key list and the docs' keyboard map (made in English) all read them.
    keys.add('?', tr("this help (Esc closes)"), "shell", [this] { show_help_ = !show_help_; });
    keys.add('f', tr("fit the view"), "shell", [this] { fit_view(); });
    keys.add('g', tr("snap to grid"), "shell", [this] { snap_ = !snap_; });
    keys.add('d', tr("dark / light theme"), "shell", [this] { set_dark(!theme_.dark); });
    keys.add('+', tr("larger UI"), "shell", [this] { set_ui_scale(ui_scale_ + 0.25f); });
    keys.add('=', tr("larger UI"), "shell", [this] { set_ui_scale(ui_scale_ + 0.25f); });
    keys.add('-', tr("smaller UI"), "shell", [this] { set_ui_scale(ui_scale_ - 0.25f); });
    keys.add(' ', tr("step-by-step reveal: next overlay"), "shell", [this] { reveal_step(+1); });
    keys.add('b', tr("step-by-step reveal: back"), "shell", [this] { reveal_step(-1); });
    add_access_keys(keys);
    if (exercise_) add_exercise_keys(keys);
    if (!demo_) return keys;
    for (std::size_t i = 0; i < info_->overlays.size(); ++i) {
        const OverlaySpec& o = info_->overlays[i];
        keys.add(o.shortcut, overlay_name(o), "overlay", [this, i] { overlays_.set(i, !overlays_[i]); });
    }
    // By name, not by address: a key typed after one that loaded a document
    // must reach the new instance's control.
    for (const Control& c : demo_->controls())
        keys.add(c.spec.key, control_label(c.spec), "control", [this, name = c.spec.name] {
            if (Control* now = control(name)) control_key(*now);
        });
    for (const KeyCommand& k : demo_->commands())
        keys.add(k.key, tr(k.label), "demo", [this, k] { demo_command(k); });
    return keys;
}

void App::handle_shortcuts() {
    const ImGuiIO& io = ImGui::GetIO();
    if (io.WantTextInput) return;
    const bool z = ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Z));
    const bool y = ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Y));
    if ((io.KeyCtrl || io.KeySuper) && z) io.KeyShift ? redo() : undo();
    if ((io.KeyCtrl || io.KeySuper) && y) redo();
    keyboard_commands();
    if (io.KeyCtrl || io.KeyAlt || io.KeySuper || io.InputQueueCharacters.Size == 0) return;
    const KeyMap keys = key_map();
    for (int i = 0; i < io.InputQueueCharacters.Size; ++i) {
        const ImWchar c = io.InputQueueCharacters[i];
        if (c < 128) keys.dispatch(static_cast<char>(c));
    }
}

void App::frame(double dt) {
    handle_shortcuts();
    const ImGuiViewport* vp = ImGui::GetMainViewport();
    ImGui::SetNextWindowPos(vp->WorkPos);
    ImGui::SetNextWindowSize(vp->WorkSize);
    ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, {0, 0});
    // No background: it would cover the whole screen under the canvas's own,
    // and with a software GPU each blended full-screen fill is milliseconds of
    // every frame. The platform clears to the window colour instead
    // (clear_colour in app.hpp).
    ImGui::Begin("##splinelab", nullptr,
                 ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoSavedSettings |
                     ImGuiWindowFlags_NoBringToFrontOnFocus | ImGuiWindowFlags_NoScrollWithMouse |
                     ImGuiWindowFlags_NoBackground);
    ImGui::PopStyleVar();
    if (demo_) demo_->advance(dt);

    const float w = vp->WorkSize.x, h = vp->WorkSize.y;
    // Phones in portrait get the panel below the canvas; wide screens beside it.
    const bool narrow = w < 560.0f * std::min(ui_scale_, 1.5f) || (w < 900.0f && h > w * 1.2f);
    if (embed_ || !panel_open_) {
        canvas_area(w, h);
    } else if (narrow) {
        canvas_area(w, std::floor(h * 0.55f));
        side_panel(w, 0);
    } else {
        const float panel = std::min(340.0f * ui_scale_, std::floor(w * 0.45f));
        side_panel(panel, 0);
        ImGui::SameLine(0, 0);
        canvas_area(0, h);
    }
    ImGui::End();
    guard_exercise_locks();  // before an edit that changed a locked value can enter the history
    if (show_help_) help_window();
    record_history_if_edit_ended();
    if (history_pending_ && history_.record(state_json())) ++revision_;
    history_pending_ = false;
    notice_time_left_ -= dt;
    clock_ += dt;
}

// [SECTION] panel

void App::side_panel(float width, float height) {
    ImGui::BeginChild("##panel", {width, height}, true);
    fitting_text(tr(demo_title_.c_str()));
    if (demo_) {
        // An exercise sets its own scene: a preset would replace it.
        static const std::vector<Preset> none;
        const auto& presets = exercise_ ? none : info_->presets;
        if (!presets.empty()) {
            ImGui::SetNextItemWidth(std::max(120.0f * ui_scale_, ImGui::GetContentRegionAvail().x * 0.4f));
            if (ImGui::BeginCombo("##presets", tr("Presets…"))) {
                for (std::size_t i = 0; i < presets.size(); ++i) {
                    const Preset& p = presets[i];
                    if (ImGui::Selectable((tr(p.name) + "##preset" + std::to_string(i)).c_str()))
                        set_state_json(state::make_scene_document(demo_id_, p.fields).dump());
                }
                ImGui::EndCombo();
            }
        }
        // The buttons wrap onto the next line when the panel is narrow (3x on a small screen).
        const auto button = [](const char* label, bool enabled, bool first) {
            if (!first) same_line_if_fits(label);
            ImGui::BeginDisabled(!enabled);
            const bool pressed = fitting_button(label);
            ImGui::EndDisabled();
            return pressed;
        };
        if (button(tr("Reset"), true, presets.empty())) reset_demo();
        if (button(tr("Undo"), history_.can_undo(), false)) undo();
        if (button(tr("Redo"), history_.can_redo(), false)) redo();
    }
    ImGui::Separator();
    if (exercise_) exercise_section();
    if (demo_) {
        Canvas panel_canvas(view_, theme_, ui_scale_, ImGui::GetWindowDrawList(), false);
        demo_sections(panel_canvas);
    }
    lecture_section();
    view_section();
    export_section();
    ImGui::EndChild();
}

void App::demo_sections(Canvas& panel_canvas) {
    if (ImGui::CollapsingHeader(stable_label(tr("Controls"), "controls").c_str(), ImGuiTreeNodeFlags_DefaultOpen)) {
        ImGui::PushID("demo");
        demo_controls(panel_canvas);
        ImGui::PopID();
    }
    if (ImGui::CollapsingHeader(stable_label(tr("Explanation"), "explanation").c_str(), ImGuiTreeNodeFlags_DefaultOpen)) {
        ImGui::PushTextWrapPos(0.0f);
        // The scene now, in words (what a screen reader hears on the page).
        ImGui::TextUnformatted(describe().c_str());
        ImGui::Separator();
        ImGui::TextUnformatted(tr(info_->explanation).c_str());
        ImGui::PopTextWrapPos();
    }
    // The curve is built only while the inspector is open: with thousands of
    // points it is not free.
    if (ImGui::CollapsingHeader(stable_label(tr("Continuity at the joints"), "continuity").c_str())) {
        if (auto curve = demo_->inspected_curve()) {
            fitting_checkbox(tr("Label joints on the canvas"), &show_joint_marks_);
            continuity_table(*curve, theme_);
        } else {
            fitting_text(tr("No curve with joints in this configuration."), true);
        }
    }
}

void App::demo_controls(Canvas& panel_canvas) {
    const auto apply = [this](const std::optional<ControlChange>& change) {
        if (!change) return;
        // Counted only now, not every frame: handles() copies every point.
        const std::size_t points = demo_->handles(overlays_).size();
        if (change->control->set) change->control->set(change->value);
        control_operated(*change->control, points, ImGui::IsAnyItemActive());
    };
    // The controls, with the demo's own widgets where it placed them (the
    // B-spline basis plot and knot line before the knot editor's controls).
    Controls& controls = demo_->controls();
    const LabelColumn column = label_column(controls);
    const std::size_t split = std::min(demo_->panel_position(), controls.size());
    apply(draw_controls(controls, 0, split, column));
    demo_->panel(panel_canvas, overlays_);
    apply(draw_controls(demo_->controls(), split, demo_->controls().size(), column));
    for (const ResultTable& table : demo_->tables()) {
        ImGui::Spacing();
        draw_result_table(table);
    }
    if (!info_->overlays.empty()) {
        ImGui::Spacing();
        fitting_text(tr("Overlays"), true);
        overlay_checkboxes(info_->overlays, overlays_);
    }
}

void App::lecture_section() {
    if (!ImGui::CollapsingHeader(stable_label(tr("Lecture mode"), "lecture").c_str())) return;
    const int n = demo_ ? static_cast<int>(info_->overlays.size()) : 0;
    if (n > 0) {
        if (reveal_ < 0) {
            if (fitting_button(tr("Start step-by-step reveal  [space]"))) reveal_step(+1);
        } else {
            // TRANSLATORS: {shown} overlays of the demo's {count} are on, in the step-by-step reveal.
            const std::string step = format(i18n::trn("Reveal: {shown} of {count} overlay", "Reveal: {shown} of {count} overlays",
                                                      static_cast<unsigned long long>(n)),
                                            {{"shown", reveal_}, {"count", n}});
            fitting_text(step.c_str());
            if (fitting_button(tr("Next [space]"))) reveal_step(+1);
            const char* back = tr("Back [b]");
            same_line_if_fits(back);
            if (fitting_button(back)) reveal_step(-1);
            // TRANSLATORS: a button that ends the step-by-step reveal.
            const char* end = trc("reveal", "End");
            same_line_if_fits(end);
            if (fitting_button(end)) reveal_ = -1;
        }
    }
    if (fitting_button(tr("Full screen"))) requests_.toggle_fullscreen = true;
    const char* shortcuts = tr("Shortcuts  [?]");
    same_line_if_fits(shortcuts);
    if (fitting_button(shortcuts)) show_help_ = true;
}

void App::view_section() {
    // TRANSLATORS: the panel section with the UI scale, the theme and the grid.
    if (!ImGui::CollapsingHeader(stable_label(trc("section", "View"), "view").c_str())) return;
    // The label beside the slider while both fit in the row, above it
    // otherwise; "###" keeps one id either way, so a drag that changes the
    // scale, and with it the label's width, goes on.
    const char* label = tr("UI scale");
    const bool beside = ImGui::CalcItemWidth() + ImGui::GetStyle().ItemInnerSpacing.x + ImGui::CalcTextSize(label).x <=
                        ImGui::GetContentRegionAvail().x;
    if (!beside) {
        fitting_text(label);
        ImGui::SetNextItemWidth(ImGui::GetContentRegionAvail().x);
    }
    float scale = ui_scale_;
    if (ImGui::SliderFloat(((beside ? std::string(label) : std::string()) + "###ui-scale").c_str(), &scale, 1.0f, 3.0f, "%.2fx"))
        set_ui_scale(scale);
    bool dark = theme_.dark;
    if (fitting_checkbox((std::string(tr("Dark theme [d]")) + "##dark").c_str(), &dark)) set_dark(dark);
    fitting_checkbox((std::string(tr("Snap to grid [g]")) + "##snap").c_str(), &snap_);
    if (fitting_button(tr("Fit view [f]"))) fit_view();
}

void App::export_section() {
    if (!ImGui::CollapsingHeader(stable_label(tr("Export / import"), "export").c_str())) return;
    if (fitting_button(tr("State (JSON)"))) request_file("json", "application/json", state_json() + "\n");
    const char* svg = tr("Figure (SVG)");
    same_line_if_fits(svg);
    if (fitting_button(svg)) export_svg();
    const char* png = tr("Image (PNG)");
    same_line_if_fits(png);
    if (fitting_button(png)) {
        requests_.capture_png = true;
        requests_.png_filename = "splinelab-" + demo_id_ + ".png";
    }
    if (fitting_button(tr("Import state…"))) requests_.import_state = true;
    const char* open_exercise = tr("Open exercise…");
    same_line_if_fits(open_exercise);
    if (fitting_button(open_exercise)) requests_.import_exercise = true;
}

// [SECTION] canvas

void App::canvas_area(float width, float height) {
    const ImVec2 origin = ImGui::GetCursorScreenPos();
    ImVec2 size = ImGui::GetContentRegionAvail();
    if (width > 0) size.x = width;
    if (height > 0) size.y = std::min(size.y, height);
    size.x = std::max(size.x, 1.0f);
    size.y = std::max(size.y, 1.0f);
    // One invisible button over the canvas takes the mouse, so ImGui does not
    // treat canvas drags as window drags.
    ImGui::InvisibleButton("##canvas", size,
                           ImGuiButtonFlags_MouseButtonLeft | ImGuiButtonFlags_MouseButtonRight |
                               ImGuiButtonFlags_MouseButtonMiddle);
    const bool hovered = ImGui::IsItemHovered() || ImGui::IsItemActive();
    const ImVec2 after = ImGui::GetCursorScreenPos();
    view_.set_viewport({origin.x, origin.y}, {size.x, size.y});
    canvas_rect_[0] = origin.x;
    canvas_rect_[1] = origin.y;
    canvas_rect_[2] = size.x;
    canvas_rect_[3] = size.y;
    requests_.canvas_x = origin.x;
    requests_.canvas_y = origin.y;
    requests_.canvas_w = size.x;
    requests_.canvas_h = size.y;
    if (fit_pending_ && demo_) {
        const auto h = demo_->handles(overlays_);
        if (!h.empty()) view_.fit(bounds_of(h), 48.0 * ui_scale_);
        fit_pending_ = false;
    }

    ImDrawList* dl = ImGui::GetWindowDrawList();
    const ImVec2 end{origin.x + size.x, origin.y + size.y};
    dl->PushClipRect(origin, end, true);
    dl->AddRectFilled(origin, end, theme_.background);
    Canvas canvas(view_, theme_, ui_scale_, dl, hovered);
    canvas.grid();
    canvas.set_snap(snap_ ? canvas.grid_step() / 4.0 : 0.0);
    SvgRecorder recorder(origin, size);
    if (record_svg_) canvas.set_recorder(&recorder);
    if (demo_) {
        canvas.set_handle_edits(&edits_);
        demo_->draw(canvas, overlays_);
        canvas.set_handle_edits(nullptr);
        after_canvas_edits();
        draw_focus_ring(canvas);
        if (exercise_) draw_exercise_locks(canvas);
        if (show_joint_marks_)
            if (auto curve = demo_->inspected_curve()) continuity_marks(canvas, *curve);
    }
    if (record_svg_) {
        request_file("svg", "image/svg+xml", recorder.finish());
        record_svg_ = false;
        canvas.set_recorder(nullptr);
    }
    if (reveal_ >= 0 && demo_) {
        const OverlaySpecs& overlays = info_->overlays;
        const std::string step =
            reveal_ == 0 ? std::string(tr("Reveal: press space to show the first overlay"))
            : reveal_ <= static_cast<int>(overlays.size())
                // TRANSLATORS: {overlay} is the overlay the step-by-step reveal just switched on.
                ? format(tr("Showing: {overlay}"), {{"overlay", overlay_name(overlays[std::size_t(reveal_ - 1)])}})
                : std::string();
        dl->AddText({origin.x + 40 * ui_scale_, end.y - ImGui::GetFontSize() - 10 * ui_scale_}, theme_.muted_text,
                    step.c_str());
    }
    if (notice_time_left_ > 0 && !notice_.empty()) canvas.notice(notice_);
    speak_new_notices(canvas.notices());
    dl->PopClipRect();

    if (embed_) {
        embed_toolbar(origin.x + 6 * ui_scale_, origin.y + 6 * ui_scale_);
    } else {
        ImGui::SetCursorScreenPos({origin.x + 6 * ui_scale_, origin.y + 6 * ui_scale_});
        if (ImGui::SmallButton(panel_open_ ? "<" : ">")) panel_open_ = !panel_open_;
        if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", panel_open_ ? tr("Hide the panel") : tr("Show the panel"));
    }
    ImGui::SetCursorScreenPos(after);
}

void App::embed_toolbar(float x, float y) {
    // Embedded in a course page: the canvas and one row of essentials; the
    // demo's controls open in a floating window on demand.
    ImGui::SetCursorScreenPos({x, y});
    if (ImGui::SmallButton(tr("Controls"))) embed_controls_open_ = !embed_controls_open_;
    ImGui::SameLine();
    if (ImGui::SmallButton(tr("Reset"))) reset_demo();
    ImGui::SameLine();
    if (ImGui::SmallButton(tr("Undo"))) undo();
    ImGui::SameLine();
    // TRANSLATORS: a small toolbar button: fit the view to the points.
    if (ImGui::SmallButton(trc("view", "Fit"))) fit_view();
    ImGui::SameLine();
    if (ImGui::SmallButton("?")) show_help_ = !show_help_;
    if (embed_controls_open_ && demo_) {
        ImGui::SetNextWindowPos({x, y + ImGui::GetFrameHeightWithSpacing()}, ImGuiCond_Appearing);
        ImGui::SetNextWindowSizeConstraints({160, 80}, {std::max(160.0f, canvas_rect_[2] - 12), std::max(80.0f, canvas_rect_[3] - 40)});
        if (ImGui::Begin(stable_label(tr(demo_title_.c_str()), "embedded-controls").c_str(), &embed_controls_open_,
                         ImGuiWindowFlags_AlwaysAutoResize)) {
            if (exercise_) exercise_section();
            Canvas panel_canvas(view_, theme_, ui_scale_, ImGui::GetWindowDrawList(), false);
            demo_controls(panel_canvas);
        }
        ImGui::End();
    }
}

void App::help_window() {
    const ImGuiViewport* vp = ImGui::GetMainViewport();
    ImGui::SetNextWindowPos({vp->WorkPos.x + vp->WorkSize.x * 0.5f, vp->WorkPos.y + vp->WorkSize.y * 0.5f},
                            ImGuiCond_Always, {0.5f, 0.5f});
    ImGui::SetNextWindowBgAlpha(0.96f);
    if (!ImGui::Begin(stable_label(tr("Keyboard shortcuts"), "keyboard-shortcuts").c_str(), &show_help_,
                      ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoCollapse)) {
        ImGui::End();
        return;
    }
    const auto row = [](const char* key, const char* what) {
        ImGui::TableNextRow();
        ImGui::TableNextColumn();
        ImGui::TextUnformatted(key);
        ImGui::TableNextColumn();
        ImGui::TextUnformatted(what);
    };
    if (ImGui::BeginTable("##keys", 2, ImGuiTableFlags_SizingFixedFit)) {
        // TRANSLATORS: the mouse's gestures in the help overlay, beside what they do.
        row(trc("mouse", "drag"), tr("move a point (drag empty space: pan)"));
        row(trc("mouse", "double-click"), tr("add a point"));
        row(trc("mouse", "right-click"), tr("delete a point"));
        row(trc("mouse", "click again"), tr("pick the next of overlapping points"));
        row(trc("mouse", "wheel"), tr("zoom about the mouse"));
        for (const auto& [key, what] : canvas_keys()) row(key.c_str(), what.c_str());
        const KeyMap keys = key_map();
        for (const KeyBinding& k : keys.bindings()) row(key_name(k.key).c_str(), k.label.c_str());
        ImGui::EndTable();
    }
    ImGui::End();
}

}  // namespace splinelab::ui
