// [SECTION] exercises: the App's half. The session (exercise_session.hpp)
// keeps the rules; here the exercise meets the scene. The locks hold on
// every route by one comparison: each frame, and before a host's document or
// a control's value is taken, the scene is compared with the start by
// exercise::check_locks, and an edit that changed a locked value is undone.
#include <algorithm>
#include <cmath>

#include <imgui.h>

#include "app.hpp"
#include "exercise/exercise.hpp"
#include "exercise_panel.hpp"
#include "i18n/error_text.hpp"
#include "i18n/translate.hpp"
#include "math/number_parse.hpp"
#include "math_text.hpp"
#include "state/scene_document.hpp"

namespace splinelab::ui {

using i18n::format;
using i18n::tr;
using i18n::trn;
using state::Json;

namespace {

Json parsed(const std::string& text) { return Json::parse(text, nullptr, false); }

// "P0 is fixed in this exercise." as the notice says it: one full stop.
std::string without_full_stop(std::string text) {
    while (!text.empty() && (text.back() == '.' || text.back() == ' ')) text.pop_back();
    return text;
}

// An Error's text as the UI shows it inside a sentence of its own.
std::string reason_of(const Error& e) { return without_full_stop(i18n::error_text(e)); }

}  // namespace

std::string App::document_json(const Demo& demo, const DemoInfo& info, const Overlays& overlays) {
    Json fields = demo.save();
    if (!info.overlays.empty()) fields["overlays"] = write_overlays(info.overlays, overlays);
    return state::make_scene_document(info.id, std::move(fields)).dump();
}

Result<Json> App::saved_form(const std::string& text) const {
    auto doc = state::parse_scene_document(text);
    if (!doc) return doc.failure();
    const DemoInfo* info = DemoRegistry::instance().find(doc->demo);
    if (!info) return make_error(ErrorCode::unknown_demo, "demo", N_("this build has no demo \"{demo}\""), {{"demo", doc->demo}});
    auto overlays = read_overlays(doc->body, info->overlays, Overlays(info->overlays));
    if (!overlays) return overlays.failure();
    std::unique_ptr<Demo> demo = info->make();
    if (Result<void> loaded = demo->load(doc->body); !loaded) return loaded.failure();
    return parsed(document_json(*demo, *info, *overlays));
}

Result<void> App::exercise_allows(const std::string& document) const {
    if (!exercise_ || document == exercise_accepted_) return {};
    Result<void> allowed = exercise_->check_locks(parsed(document));
    if (allowed) return {};
    // Without its full stop, in English (the message) and as shown: the
    // translated text is its own template then, since a shortened template
    // would no longer be the catalog's key.
    const Error& e = allowed.failure();
    return make_error_shown(e.code, e.field, without_full_stop(e.message), reason_of(e), {});
}

void App::guard_exercise_locks() {
    if (!exercise_ || !demo_) return;
    std::string now = state_json();
    if (now == exercise_accepted_) return;
    if (Result<void> allowed = exercise_allows(now); !allowed) {
        // A mouse drag would go on moving the point: end it, as Escape does.
        if (edits_.dragging) {
            edits_.queue.push_front({HandleEdit::Kind::cancel_drag, -1, {}});
            drag_cancelled_by_lock_ = true;
        }
        const int keep = selected_;
        restore(exercise_accepted_);
        if (keep >= 0) select_handle(keep);  // the keyboard keeps its point
        const std::string notice = i18n::error_text(allowed.failure()) + ".";
        // A panel slider held on a locked value is refused every frame: said once
        // (a canvas drag of a fixed point ends at its first refusal).
        const bool held = !edits_.dragging && ImGui::IsAnyItemActive() && visible_notice() == notice;
        show_notice(notice);
        notices_said_.push_back(notice);  // said now, instead of the edit's words; not again as a notice
        announcer_.release_held();
        if (!held) announcer_.replace(notice, clock_);
        return;
    }
    exercise_accepted_ = std::move(now);
    const auto before = exercise_->live();
    if (!exercise_->update_live(parsed(exercise_accepted_)) || !before) return;
    // A live tick that turned: said after the edit's own words.
    for (std::size_t i = 0; i < exercise_->live()->goals.size() && i < before->goals.size(); ++i) {
        const exercise::ItemResult& g = exercise_->live()->goals[i];
        if (g.pass != before->goals[i].pass)
            // TRANSLATORS: said when a goal's live tick turns; {goal} is the goal's label.
            announcer_.add(format(g.pass ? tr("Goal met: {goal}.") : tr("Goal no longer met: {goal}."), {{"goal", math_text(g.label)}}),
                           clock_);
    }
}

// [SECTION] opening and closing

void App::exercise_scene_taken() {
    history_.reset(state_json());  // undo stops here
    exercise_accepted_ = state_json();
    exercise_->update_live(parsed(exercise_accepted_));
    ++exercise_revision_;
}

Result<void> App::start_exercise(ExerciseSession session) {
    Result<Json> baseline = saved_form(session.variant().start.dump());
    // TRANSLATORS: {message} says what is wrong with the exercise's start scene.
    if (!baseline) return within_error(baseline.failure(), baseline.failure().field, N_("its start: {message}"), {});
    session.set_baseline(*baseline);
    std::optional<ExerciseSession> previous = std::move(exercise_);
    exercise_ = std::move(session);
    if (Result<void> loaded = set_state_json(exercise_->variant().start.dump()); !loaded) {
        exercise_ = std::move(previous);
        return loaded;
    }
    exercise_scene_taken();
    embed_controls_open_ = true;  // an embed shows the task at once
    return {};
}

Result<void> App::open_exercise(const std::string& exercise_json, std::uint64_t seed) {
    Result<ExerciseSession> session = ExerciseSession::open(exercise_json, seed);
    Result<void> started = session ? start_exercise(std::move(session).value()) : Result<void>(session.failure());
    if (!started) {
        show_notice(format(tr("Could not open the exercise: {reason}."), {{"reason", reason_of(started.failure())}}));
        return started;
    }
    // TRANSLATORS: said when an exercise opens: its {title}, then its task ({prompt}, one or more sentences).
    announcer_.say(format(tr("Exercise: {title}. {prompt}"),
                          {{"title", math_text(exercise_->exercise().title)}, {"prompt", math_text(exercise_->exercise().prompt)}}),
                   clock_);
    return {};
}

void App::close_exercise() {
    if (!exercise_) return;
    exercise_.reset();
    exercise_accepted_.clear();
    ++exercise_revision_;
    ++revision_;
}

std::string App::exercise_json() const { return exercise_ ? exercise_->to_json().dump() : "null"; }

std::string App::exercise_progress() const {
    return exercise_ ? exercise_->progress_json(parsed(state_json())).dump() : "null";
}

Result<void> App::resume_exercise(const std::string& progress_json) {
    const auto fail = [this](const Error& e) -> Result<void> {
        show_notice(format(tr("Could not resume the exercise: {reason}."), {{"reason", reason_of(e)}}));
        return e;
    };
    if (!exercise_) return fail(make_error(ErrorCode::invalid, N_("no exercise is open")));
    const Json progress = parsed(progress_json);
    auto resumed = exercise_->resumed(progress);
    if (!resumed) return fail(resumed.failure());
    auto [session, state] = std::move(resumed).value();
    // Every check before anything changes: a refused progress leaves the
    // student's scene and session as they were.
    Result<Json> baseline = saved_form(session.variant().start.dump());
    if (!baseline) return fail(baseline.failure());
    session.set_baseline(*baseline);
    Result<Json> saved = saved_form(state.dump());
    if (!saved) return fail(saved.failure());
    if (Result<void> allowed = session.check_locks(*saved); !allowed) return fail(allowed.failure());
    std::optional<ExerciseSession> previous = std::move(exercise_);
    exercise_ = std::move(session);
    if (Result<void> loaded = set_state_json(saved->dump()); !loaded) {
        exercise_ = std::move(previous);
        return loaded;
    }
    exercise_scene_taken();
    const int checks = exercise_->attempt();
    // TRANSLATORS: {count} is the number of checks the student had made before.
    announcer_.say(format(trn("Exercise resumed: {title}, {count} check made.", "Exercise resumed: {title}, {count} checks made.",
                              static_cast<unsigned long long>(checks)),
                          {{"title", math_text(exercise_->exercise().title)}, {"count", checks}}),
                   clock_);
    return {};
}

Result<void> App::import_document(const std::string& text, std::uint64_t seed) {
    const Json doc = parsed(text);
    if (doc.is_object() && doc.contains("format") && doc["format"] == exercise::kExerciseFormat)
        return open_exercise(text, seed);
    return set_state_json(text);
}

// [SECTION] commands: the panel's buttons, the keys, the mirror and the host

Result<void> App::exercise_command(const std::string& command_json) {
    const Json command = parsed(command_json);
    Result<void> done = run_exercise_action(command);
    if (!done) {
        const std::string said = reason_of(done.failure()) + ".";
        show_notice(said);
        announcer_.say(said, clock_);
    }
    return done;
}

Result<void> App::run_exercise_action(const Json& command) {
    if (!command.is_object() || !command.contains("action") || !command["action"].is_string())
        return make_error(ErrorCode::parse, N_("an exercise command is an object with \"action\""), "action");
    if (!exercise_) return make_error(ErrorCode::invalid, N_("No exercise is open"));
    const std::string action = command["action"].get<std::string>();
    const auto say = [this](const std::string& text) { announcer_.say(text, clock_); };
    if (action == "check") {
        Result<exercise::GradeReport> graded = exercise_->check(parsed(state_json()));
        if (!graded) return graded.failure();
        ++exercise_revision_;
        say(exercise_->summary());
    } else if (action == "hint") {
        Result<std::string> hint = exercise_->hint();
        if (!hint) return hint.failure();
        // TRANSLATORS: {index} numbers the hints from 1, {text} is the hint.
        say(format(tr("Hint {index}: {text}"), {{"index", exercise_->hints_shown()}, {"text", *hint}}));
    } else if (action == "solution") {
        Result<Json> solution = exercise_->solution();
        if (!solution) return solution.failure();
        if (Result<void> step = set_state_json(solution->dump()); !step) return step;
        say(tr("The solution is shown in the scene."));
    } else if (action == "reset") {
        if (Result<void> step = set_state_json(exercise_->variant().start.dump()); !step) return step;
        ++exercise_revision_;
        say(tr("The exercise is back at its start."));
    } else if (action == "new-variant") {
        std::uint64_t seed = exercise_->next_seed();
        if (command.contains("seed")) {
            const Json& s = command["seed"];
            if (s.is_number_unsigned()) seed = s.get<std::uint64_t>();
            else if (s.is_string()) seed = seed_from_option(s.get<std::string>());
            else return make_error(ErrorCode::wrong_type, N_("a seed is a whole number or a text"), "seed");
        }
        ExerciseSession next = *exercise_;
        if (Result<void> step = next.new_variant(seed); !step) return step;
        if (Result<void> step = start_exercise(std::move(next)); !step) return step;
        // TRANSLATORS: {prompt} is the new variant's task.
        say(format(tr("A new variant: {prompt}"), {{"prompt", math_text(exercise_->exercise().prompt)}}));
    } else if (action == "answer") {
        if (!command.contains("id") || !command["id"].is_string())
            return make_error(ErrorCode::wrong_type, N_("an answer needs the question's \"id\""), "id");
        const Json value = command.value("value", Json(nullptr));
        std::optional<double> number;
        if (value.is_number()) number = value.get<double>();
        else if (value.is_string()) {
            number = parse_decimal_text(value.get<std::string>());
            if (!number) return make_error(ErrorCode::wrong_type, N_("an answer must be a number"), "value");
        } else if (!value.is_null()) return make_error(ErrorCode::wrong_type, N_("an answer must be a number"), "value");
        if (Result<void> step = exercise_->answer(command["id"].get<std::string>(), number); !step) return step;
    } else if (action == "close") {
        close_exercise();
        say(tr("The exercise is closed."));
    } else {
        return make_error(ErrorCode::unknown_field, "action", N_("unknown exercise action \"{action}\""),
                          {{"action", action.substr(0, 40)}});
    }
    return {};
}

// [SECTION] the panel, the keys and the locked points

void App::draw_exercise_locks(Canvas& canvas) const {
    // A square around each point that is fixed, where a handle is plainly a
    // state point (its name is P<k> and it sits at points[k]); other handles
    // get no mark, and the locks hold for them all the same.
    const Json& points = exercise_->baseline().value("points", Json());
    const auto& editable = exercise_->exercise().editable;
    if (!points.is_array() || std::find(editable.begin(), editable.end(), "points") != editable.end()) return;
    const std::vector<glm::dvec2> handles = demo_->handles(overlays_);
    const float r = canvas.handle_radius() * 1.6f;
    for (std::size_t i = 0; i < handles.size() && i < points.size(); ++i) {
        const std::string path = "points[" + std::to_string(i) + "]";
        const bool free = std::any_of(editable.begin(), editable.end(), [&](const std::string& e) {
            return e == path || e.rfind(path + "[", 0) == 0;
        });
        const Json& p = points[i];
        if (free || demo_->handle_name(i, overlays_) != "P" + std::to_string(i) || !p.is_array() || p.size() < 2 ||
            !p[0].is_number() || !p[1].is_number() || glm::dvec2(p[0].get<double>(), p[1].get<double>()) != handles[i])
            continue;
        const ImVec2 c = canvas.screen(handles[i]);
        canvas.draw_list()->AddRect({c.x - r, c.y - r}, {c.x + r, c.y + r}, theme_.muted_text, 0.0f, 0,
                                    1.5f * ui_scale_);
    }
}

// [SECTION] the panel and the keys

void App::exercise_section() {
    // The ID stays the English one: the header keeps its open state when the language changes.
    const std::string header = std::string(i18n::trc("panel section", "Exercise")) + "###Exercise";
    if (!ImGui::CollapsingHeader(header.c_str(), ImGuiTreeNodeFlags_DefaultOpen)) return;
    if (std::optional<Json> command = exercise_panel(*exercise_, theme_)) exercise_command(command->dump());
}

void App::add_exercise_keys(KeyMap& keys) {
    keys.add(kCheckKey, N_("check the exercise"), "exercise", [this] { exercise_command(R"({"action": "check"})"); });
    if (!exercise_->exercise().hints.empty())
        keys.add(kHintKey, N_("show the next hint"), "exercise", [this] { exercise_command(R"({"action": "hint"})"); });
}

}  // namespace splinelab::ui
