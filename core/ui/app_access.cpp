// [SECTION] keyboard and screen reader access: the App's half
// (WCAG 2.1.1 keyboard, 4.1.3 status messages).
// Everything the mouse does to the points, the keyboard does too, through
// the demo's own point editor (handle_edit.hpp), so no demo needs code for
// it; every edit, whatever its source, is announced.
#include <algorithm>
#include <cmath>
#include <utility>

#include <imgui.h>

#include "app.hpp"
#include "audio_trace.hpp"
#include "continuity_panel.hpp"
#include "description.hpp"
#include "i18n/catalog.hpp"
#include "i18n/error_text.hpp"
#include "i18n/translate.hpp"
#include "result_table.hpp"
#include "state/limits.hpp"

namespace splinelab::ui {

using i18n::format;
using i18n::tr;
using i18n::trc;
using i18n::trn;

namespace {

constexpr int kAudioSampleRate = 22050;

bool pressed(ImGuiKey key) { return ImGui::IsKeyPressed(ImGui::GetKeyIndex(key)); }

Result<void> check_world(glm::dvec3 world) {
    if (!std::isfinite(world.x) || !std::isfinite(world.y) || !std::isfinite(world.z))
        return make_error(ErrorCode::not_finite, N_("a point's coordinates must be finite numbers"), "points");
    if (glm::any(glm::greaterThan(glm::abs(world), glm::dvec3(state::limits::kMaxCoordinate))))
        return make_error(ErrorCode::out_of_range, N_("a coordinate must lie within ±1e6"), "points");
    return {};
}
Result<void> check_world(glm::dvec2 world) { return check_world(glm::dvec3(world, 0.0)); }

std::string moved_sentence(const std::string& name, const std::string& at) {
    // TRANSLATORS: a point was moved: "P2 moved to (1.50, 2.00)."
    return format(tr("{name} moved to {point}."), {{"name", name}, {"point", at}});
}

// The world axis, x or y, nearest the ground-plane part of v (signed): the
// arrow keys move a 3D point along axes, so each press changes one coordinate.
glm::dvec3 ground_axis(glm::dvec3 v) {
    return std::abs(v.x) >= std::abs(v.y) ? glm::dvec3(v.x < 0 ? -1 : 1, 0, 0) : glm::dvec3(0, v.y < 0 ? -1 : 1, 0);
}

Error no_such_point(std::size_t i) {
    return make_error(ErrorCode::out_of_range, "points", N_("no point {index} in this scene"), {{"index", std::to_string(i)}});
}

using KeyRows = std::vector<std::pair<std::string, std::string>>;

// The canvas's keys in the active language.
KeyRows translated_canvas_keys() {
    // TRANSLATORS: key names in the help overlay: translate the words ("arrows"), keep the
    // names printed on the keys if a keyboard in your language shows them so.
    static const std::pair<const char*, const char*> keys[] = {
        {NC_("key", "arrows"), N_("move the selected point (none selected: pan)")},
        {NC_("key", "Shift+arrows"), N_("move the selected point in fine steps")},
        {NC_("key", "Ctrl+arrows"), N_("pan the view")},
        {NC_("key", "Page Up / Page Down"), N_("zoom in / out")},
        {NC_("key", "3D: arrows, Page Up / Page Down"),
         N_("move the selected point along x or y (the axis nearer the arrow on screen) and along z, by 0.1 (Shift: 0.01)")},
        {NC_("key", "Insert / Enter"), N_("add a point after the selected one")},
        {NC_("key", "Delete / Backspace"), N_("delete the selected point")},
        {NC_("key", "Escape"), N_("cancel a drag, close this help, else go on past the demo (from its accessible view too)")},
        {NC_("key", "Ctrl+Z / Ctrl+Shift+Z"), N_("undo / redo")},
    };
    KeyRows rows;
    for (const auto& [key, what] : keys) rows.emplace_back(trc("key", key), tr(what));
    return rows;
}

}  // namespace

const std::vector<std::pair<std::string, std::string>>& App::canvas_keys() {
    // One list per catalog, kept like the catalogs themselves, so a
    // reference the caller holds stays valid when the language changes.
    static std::vector<std::pair<const i18n::Catalog*, std::unique_ptr<KeyRows>>> lists;
    const i18n::Catalog* catalog = &i18n::active();
    for (const auto& [c, rows] : lists)
        if (c == catalog) return *rows;
    lists.emplace_back(catalog, std::make_unique<KeyRows>(translated_canvas_keys()));
    return *lists.back().second;
}

void App::add_access_keys(KeyMap& keys) {
    keys.add('[', tr("select the previous point"), "canvas", [this] { cycle_selection(-1); });
    keys.add(']', tr("select the next point"), "canvas", [this] { cycle_selection(+1); });
    keys.add('\\', tr("select the next point under the selected one"), "canvas", [this] { cycle_overlapping(); });
    if (demo_ && demo_->parameter_control()) {
        const std::string t = control_label(demo_->parameter_control()->spec);
        // TRANSLATORS: {parameter} is the curve parameter's name, e.g. "t" or "u".
        keys.add('<', format(tr("step {parameter} back"), {{"parameter", t}}), "canvas", [this] { step_parameter(-1); });
        keys.add('>', format(tr("step {parameter} forward"), {{"parameter", t}}), "canvas", [this] { step_parameter(+1); });
    }
    keys.add('y', tr("hear the curve (pitch: height, left-right: x)"), "canvas", [this] {
        requests_.audio = hear_curve();
        announcer_.say(requests_.audio.stereo.empty() ? tr("No curve to play in this configuration.")
                                                      : tr("Playing the curve from its start to its end."),
                       clock_);
    });
}

std::vector<HandleInfo> App::handle_infos() const {
    std::vector<HandleInfo> out;
    if (!demo_) return out;
    const std::vector<glm::dvec2> h = demo_->handles(overlays_);
    const std::optional<ScenePoints> scene = demo_->scene_points();
    for (std::size_t i = 0; i < h.size(); ++i)
        out.push_back({i, demo_->handle_name(i, overlays_), tr(demo_->handle_role(i, overlays_)), h[i],
                       static_cast<int>(i) == selected_,
                       scene && i < scene->points.size() ? std::optional(scene->points[i]) : std::nullopt});
    return out;
}

bool App::select_handle(int i) {
    if (!demo_) return false;
    const int n = static_cast<int>(demo_->handles(overlays_).size());
    if (i < -1 || i >= n) return false;
    selected_ = i;
    edits_.queue.push_back({HandleEdit::Kind::select, i, {}});
    return true;
}

Result<void> App::move_handle(std::size_t i, glm::dvec2 world) {
    if (!demo_ || i >= demo_->handles(overlays_).size()) return no_such_point(i);
    if (Result<void> ok = check_world(world); !ok) return ok;
    if (edits_.queue.empty()) joint_labels_ = current_joint_labels();  // what the announcement compares with
    edits_.queue.push_back({HandleEdit::Kind::move, static_cast<int>(i), world});
    return {};
}

Result<void> App::add_handle(glm::dvec2 world) {
    if (Result<void> ok = check_world(world); !ok) return ok;
    if (edits_.queue.empty()) joint_labels_ = current_joint_labels();
    edits_.queue.push_back({HandleEdit::Kind::add, -1, world});
    return {};
}

Result<void> App::move_scene_point(std::size_t i, glm::dvec3 p) {
    const std::optional<ScenePoints> scene = demo_ ? demo_->scene_points() : std::nullopt;
    if (!scene || i >= scene->points.size()) return no_such_point(i);
    if (Result<void> ok = check_world(p); !ok) return ok;
    joint_labels_ = current_joint_labels();
    if (Result<void> ok = demo_->move_scene_point(i, p); !ok) return ok;
    history_pending_ = true;
    const std::string name = demo_->handle_name(i, overlays_);
    announce(moved_sentence(name, spoken_point(p)), false, "point " + name);
    return {};
}

Result<void> App::delete_handle(std::size_t i) {
    if (!demo_ || i >= demo_->handles(overlays_).size()) return no_such_point(i);
    if (edits_.queue.empty()) joint_labels_ = current_joint_labels();
    edits_.queue.push_back({HandleEdit::Kind::remove, static_cast<int>(i), {}});
    return {};
}

std::string App::describe() const {
    if (!demo_) return {};
    // Rebuilt after an edit or twice a second (drags do not bump the revision).
    if (description_revision_ != revision_ || clock_ - description_time_ >= 0.5 ||
        description_catalog_ != &i18n::active()) {
        description_catalog_ = &i18n::active();
        // TRANSLATORS: the start of the scene's description: the demo's title, then sentences about the scene.
        description_ = format(tr("{title}. {description}"),
                              {{"title", tr(demo_title_)}, {"description", demo_->describe(overlays_, demo_id_)}});
        description_revision_ = revision_;
        description_time_ = clock_;
    }
    return description_;
}

unsigned App::mirror_revision() {
    // Everything accessibility_json shows but the points' positions, which
    // change only with the state or while dragged (the mirror follows a
    // drag on its own); the description and tables are cached or cheap.
    std::string print = std::to_string(revision_) + ' ' + std::to_string(selected_) + '\n' + describe();
    if (demo_) {
        for (const Control& c : demo_->controls()) print += control_json(c).dump();
        for (const ResultTable& t : demo_->tables()) print += result_table_json(t).dump();
    }
    if (exercise_) print += exercise_json();
    if (print != mirror_fingerprint_) {
        mirror_fingerprint_ = std::move(print);
        ++mirror_revision_;
    }
    return mirror_revision_;
}

AudioClip App::hear_curve() const {
    AudioClip clip;
    if (!demo_) return clip;
    const auto curve = demo_->traced_curve();
    if (!curve) return clip;
    clip.sample_rate = kAudioSampleRate;
    clip.stereo = render_audio_trace(make_audio_trace(*curve), kAudioSampleRate);
    return clip;
}

// [SECTION] keys

void App::keyboard_commands() {
    if (!demo_) return;
    const ImGuiIO& io = ImGui::GetIO();
    if (pressed(ImGuiKey_Escape)) escape_pressed();
    const glm::dvec2 dirs[4] = {{-1, 0}, {1, 0}, {0, 1}, {0, -1}};
    const ImGuiKey arrows[4] = {ImGuiKey_LeftArrow, ImGuiKey_RightArrow, ImGuiKey_UpArrow, ImGuiKey_DownArrow};
    for (int k = 0; k < 4; ++k) {
        if (!pressed(arrows[k])) continue;
        const glm::dvec2 d = dirs[k];
        if (io.KeyCtrl || selected_ < 0) view_.pan_pixels(glm::dvec2(-d.x, d.y) * double((io.KeyShift ? 8 : 40) * ui_scale_));
        else if (!step_scene_point(glm::dvec3(d, 0.0), io.KeyShift)) move_selected(d, io.KeyShift);
    }
    const glm::dvec2 centre{canvas_rect_[0] + 0.5 * canvas_rect_[2], canvas_rect_[1] + 0.5 * canvas_rect_[3]};
    // In a 3D scene Page Up and Down move the selected point along z; else they zoom.
    if (pressed(ImGuiKey_PageUp) && !step_scene_point({0, 0, 1}, io.KeyShift)) view_.zoom_at(centre, 1.25);
    if (pressed(ImGuiKey_PageDown) && !step_scene_point({0, 0, -1}, io.KeyShift)) view_.zoom_at(centre, 1.0 / 1.25);
    if (pressed(ImGuiKey_Delete) || pressed(ImGuiKey_Backspace)) {
        if (selected_ >= 0) delete_handle(std::size_t(selected_));
        else announcer_.say(tr("No point selected: press ] to select one."), clock_);
    }
    if (pressed(ImGuiKey_Insert) || pressed(ImGuiKey_Enter) || pressed(ImGuiKey_KeyPadEnter)) {
        // After the selected point: on the edge to the next one (the editor
        // inserts on the nearest edge), or beyond the last.
        const std::vector<glm::dvec2> h = demo_->handles(overlays_);
        if (h.empty()) {
            add_handle(view_.to_world(centre));
        } else {
            const std::size_t i = selected_ >= 0 ? std::size_t(selected_) : h.size() - 1;
            const std::string role = demo_->handle_role(i, overlays_);
            const bool next_same = i + 1 < h.size() && demo_->handle_role(i + 1, overlays_) == role;
            const bool prev_same = i > 0 && demo_->handle_role(i - 1, overlays_) == role;
            const glm::dvec2 step = 60.0 * ui_scale_ / view_.pixels_per_unit() * glm::dvec2(1, 0);
            add_handle(next_same   ? 0.5 * (h[i] + h[i + 1])
                       : prev_same ? h[i] + (h[i] - h[i - 1])
                                   : h[i] + step);
        }
    }
}

void App::move_selected(glm::dvec2 direction, bool fine) {
    const std::vector<glm::dvec2> h = demo_->handles(overlays_);
    if (selected_ < 0 || std::size_t(selected_) >= h.size()) return;
    const Canvas probe(view_, theme_, ui_scale_, nullptr, false);
    const double snap = probe.grid_step() / 4.0;
    // A normal step is one snap cell; a fine one a tenth of it, unless snapping
    // is on, which no step may leave.
    glm::dvec2 target = h[std::size_t(selected_)] + direction * (fine && !snap_ ? snap / 10.0 : snap);
    if (snap_) target = glm::round(target / snap) * snap;
    move_handle(std::size_t(selected_), target);
}

bool App::step_scene_point(glm::dvec3 keys, bool fine) {
    const std::optional<ScenePoints> scene = demo_->scene_points();
    if (!scene || selected_ < 0 || std::size_t(selected_) >= scene->points.size()) return false;
    // The arrows along the ground axes nearest the view's right and ahead, so
    // → moves the point rightwards as seen; Page Up and Down along z.
    const glm::dvec3 along = keys.x * ground_axis(scene->view.right()) + keys.y * ground_axis(scene->view.forward()) +
                             glm::dvec3(0, 0, keys.z);
    const auto i = std::size_t(selected_);
    const Result<void> moved = move_scene_point(i, scene->points[i] + (fine ? 0.01 : 0.1) * along);
    if (!moved) announcer_.say(format(tr("Not changed: {reason}."), {{"reason", i18n::error_text(moved.failure())}}), clock_);
    return true;
}

void App::cycle_selection(int direction) {
    const auto infos = handle_infos();
    const int n = static_cast<int>(infos.size());
    if (n == 0) {
        announcer_.say(tr("No points in this scene."), clock_);
        return;
    }
    // -1 (nothing selected: the arrows pan) is part of the cycle.
    const int next = (selected_ + 1 + direction + (n + 1)) % (n + 1) - 1;
    select_handle(next);
    if (next < 0) {
        announcer_.say(tr("No point selected; the arrow keys pan the view."), clock_);
        return;
    }
    const HandleInfo& h = infos[std::size_t(next)];
    // TRANSLATORS: the point the keyboard selected: "P2, control point, at (1.50, 2.00). 3 of 5."
    announcer_.say(format(tr("{name}, {role}, at {point}. {index} of {count}."),
                          {{"name", h.name},
                           {"role", h.role},
                           {"point", h.scene ? spoken_point(*h.scene) : spoken_point(h.world)},
                           {"index", next + 1},
                           {"count", n}}),
                   clock_);
}

void App::cycle_overlapping() {
    const std::vector<glm::dvec2> h = demo_ ? demo_->handles(overlays_) : std::vector<glm::dvec2>{};
    if (selected_ < 0 || std::size_t(selected_) >= h.size()) return cycle_selection(+1);
    const Canvas probe(view_, theme_, ui_scale_, nullptr, false);
    const glm::dvec2 at = view_.to_screen(h[std::size_t(selected_)]);
    std::vector<int> under;
    for (std::size_t i = 0; i < h.size(); ++i)
        if (glm::length(view_.to_screen(h[i]) - at) <= probe.pick_radius()) under.push_back(static_cast<int>(i));
    const auto self = std::find(under.begin(), under.end(), selected_);
    const std::size_t k = std::size_t(self - under.begin());
    if (under.size() < 2) {
        announcer_.say(format(tr("No other point under {name}."),
                              {{"name", demo_->handle_name(std::size_t(selected_), overlays_)}}),
                       clock_);
        return;
    }
    const int next = under[(k + 1) % under.size()];
    select_handle(next);
    announcer_.say(format(tr("{name}, {role}, under the previous point."),
                          {{"name", demo_->handle_name(std::size_t(next), overlays_)},
                           {"role", tr(demo_->handle_role(std::size_t(next), overlays_))}}),
                   clock_);
}

void App::step_parameter(int direction) {
    Control* t = demo_ ? demo_->parameter_control() : nullptr;
    if (!t) return;
    const ControlRange r = t->current_range();
    const double step = (t->spec.step > 0 ? t->spec.step : (r.max - r.min) / 100.0) *
                        (ImGui::GetIO().KeyShift ? 0.1 : 1.0);
    set_control(t->spec.name, std::clamp(t->get() + direction * step, r.min, r.max));  // announced as "t = 0.42."
}

void App::escape_pressed() {
    if (edits_.dragging) {
        edits_.queue.push_front({HandleEdit::Kind::cancel_drag, -1, {}});
        return;
    }
    if (show_help_) {
        show_help_ = false;
        return;
    }
    requests_.release_focus = true;
}

// [SECTION] after the demo drew: follow, record and announce its edits

void App::after_canvas_edits() {
    if (!demo_) return;
    flush_held_announcement();
    HandleEditChannel& ch = edits_;
    if (!ch.served) {
        ch.selected_at.reset();  // no editor ran: no point to ring
        if (!ch.queue.empty()) announcer_.say(tr("The points cannot be edited in this view."), clock_);
        ch.queue.clear();
        return;
    }
    ch.served = false;
    if (ch.selected != editor_selected_) selected_ = editor_selected_ = ch.selected;
    if (ch.applied_edit && ch.last.kind == HandleEdit::Kind::cancel_drag) {
        restore(history_.current());
        announcer_.release_held();
        dragged_handle_ = -1;
        if (!std::exchange(drag_cancelled_by_lock_, false)) announcer_.say(tr("Drag cancelled."), clock_);
        ch.dragging = false;
        return;
    }
    if (ch.applied_edit && ch.last.kind != HandleEdit::Kind::select) {
        history_pending_ = true;
        if (ch.refused) {
            const char* what = ch.last.kind == HandleEdit::Kind::add ? tr("This demo cannot add a point here.")
                               : ch.last.kind == HandleEdit::Kind::remove
                                   ? tr("That point cannot be deleted: the scene needs it.")
                                   : tr("That point cannot be moved now.");
            announcer_.say(what, clock_);
        }
    }
    const EditEvents& ev = ch.events;
    // A mouse drag starts with a grab that moves nothing: the joints then are
    // what its announcements compare with.
    if (ch.dragging && !ev.moved && dragged_handle_ < 0) joint_labels_ = current_joint_labels();
    if (!ev.changed() && !(ev.drag_finished && dragged_handle_ >= 0)) return;
    const PointPlaces h = demo_->point_places(overlays_);
    const auto name = [&](int i) { return demo_->handle_name(std::size_t(i), overlays_); };
    if (ev.added >= 0 && std::size_t(ev.added) < h.size()) {
        // Subjects of their own: an edit's words are said before the next
        // sentence, not dropped by it (only a selection remark gives way).
        announce(format(tr("Added {name} at {point}."), {{"name", name(ev.added)}, {"point", h.spoken(std::size_t(ev.added))}}),
                 false, "added " + name(ev.added));
    } else if (ev.deleted >= 0) {
        announce(format(trn("Deleted a point; {count} point left.", "Deleted a point; {count} points left.", h.size()),
                        {{"count", h.size()}}),
                 false, "deleted");
        if (h.size() > 0) select_handle(std::min(ev.deleted, static_cast<int>(h.size()) - 1));
    } else if (ev.moved && ch.active >= 0 && std::size_t(ch.active) < h.size()) {
        announce(moved_sentence(name(ch.active), h.spoken(std::size_t(ch.active))), ch.dragging, "point " + name(ch.active));
        if (ch.dragging) dragged_handle_ = ch.active;
    }
    // The drag's last word: where the point ended up.
    if (ev.drag_finished && dragged_handle_ >= 0) {
        announcer_.release_held();
        if (std::size_t(dragged_handle_) < h.size())
            announce(moved_sentence(name(dragged_handle_), h.spoken(std::size_t(dragged_handle_))), false,
                     "point " + name(dragged_handle_));
        dragged_handle_ = -1;
    }
}

std::vector<std::string> App::current_joint_labels() const {
    std::vector<std::string> labels;
    if (demo_)
        if (auto curve = demo_->inspected_curve())
            for (const auto& j : curve->joints()) labels.push_back(continuity_label(j.continuity));
    return labels;
}

void App::announce(const std::string& what, bool dragging, const std::string& subject) {
    if (dragging && !announcer_.due(clock_)) {
        announcer_.hold(what, subject);
        return;
    }
    std::vector<std::string> labels = current_joint_labels();
    const std::string joints = joint_change_sentence(joint_labels_, labels);
    joint_labels_ = std::move(labels);
    announcer_.say(joints.empty() ? what : what + " " + joints, clock_, subject);
}

// [SECTION] control changes, announced like point edits

void App::control_key(Control& control) {
    const std::size_t points = demo_->handles(overlays_).size();
    if (apply_control_key(control)) control_operated(control, points, false);
}

namespace {

// " Now 5 points." after an edit that added or removed points, else "".
std::string point_count_change(std::size_t before, std::size_t after) {
    if (after == before) return {};
    return " " + format(trn("Now {count} point.", "Now {count} points.", after), {{"count", after}});
}

}  // namespace

void App::control_operated(const Control& control, std::size_t points_before, bool continuous) {
    announce(control_change_sentence(control, &control == demo_->parameter_control()) +
                 point_count_change(points_before, demo_->handles(overlays_).size()),
             continuous, "control " + control.spec.name);
}

void App::demo_command(const KeyCommand& command) {
    std::vector<std::pair<std::string, double>> before;
    for (const Control& c : demo_->controls())
        if (c.get) before.emplace_back(c.spec.name, c.get());
    const std::size_t points = demo_->handles(overlays_).size();
    command.run();
    // Looked up again: a command may have replaced what the controls read.
    std::string what;
    for (const Control& c : demo_->controls()) {
        if (!c.get || c.spec.kind == ControlKind::button) continue;
        const auto old = std::find_if(before.begin(), before.end(), [&](const auto& b) { return b.first == c.spec.name; });
        if (old != before.end() && old->second == c.get()) continue;
        what += (what.empty() ? "" : " ") + control_change_sentence(c, &c == demo_->parameter_control());
    }
    // TRANSLATORS: a key command with no visible effect says its label as a sentence: "Split the curve."
    if (what.empty()) what = format(tr("{command}."), {{"command", sentence_start(tr(command.label))}});
    // Held keys repeat: spoken at most once per interval, like a drag.
    announce(what + point_count_change(points, demo_->handles(overlays_).size()), true, std::string("command ") + command.key);
}

void App::speak_new_notices(const std::vector<std::string>& notices) {
    for (const std::string& text : notices)
        if (std::find(notices_said_.begin(), notices_said_.end(), text) == notices_said_.end())
            announcer_.add(text, clock_);
    notices_said_ = notices;
}

void App::flush_held_announcement() {
    // A panel slider's last value, once the drag on it ends (a point drag
    // says its own last word in after_canvas_edits).
    if (!announcer_.has_held() || edits_.dragging || ImGui::IsAnyItemActive()) return;
    const std::string subject = announcer_.held_subject();
    announce(announcer_.release_held(), false, subject);
}

void App::draw_focus_ring(Canvas& canvas) const {
    // The point as the demo's editor reported it this frame: handles() would
    // copy every point (10^5 in a large scene) to read one.
    if (!demo_ || selected_ < 0 || edits_.selected != selected_ || !edits_.selected_at) return;
    const ImVec2 c = canvas.screen(*edits_.selected_at);
    const float r = canvas.handle_radius() * 2.0f, s = ui_scale_;
    // A ring in the focus colour on a ring of the background, so it shows on
    // any curve or fill beneath it.
    canvas.draw_list()->AddCircle(c, r, theme_.background, 32, 5.0f * s);
    canvas.draw_list()->AddCircle(c, r, theme_.focus_ring, 32, 2.5f * s);
}

}  // namespace splinelab::ui
