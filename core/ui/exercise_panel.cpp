#include "exercise_panel.hpp"

#include <cctype>
#include <cstdio>
#include <string>

#include <imgui.h>

#include "exercise/checks.hpp"
#include "i18n/translate.hpp"
#include "math/number_parse.hpp"
#include "math_text.hpp"
#include "widgets.hpp"

namespace splinelab::ui {

using i18n::format;
using i18n::tr;
using i18n::trc;
using state::Json;
namespace ex = exercise;

namespace {

// A text as the panel draws it: its math in Unicode, and each decimal point
// between digits as U+2024 (one dot leader, the same dot), since ImGui's
// wrapping may break a line after a '.', and "9." above "1241" is no number.
std::string panel_text(const std::string& text) {
    const std::string plain = math_text(text);
    std::string out;
    for (std::size_t i = 0; i < plain.size(); ++i) {
        const bool decimal = plain[i] == '.' && i > 0 && i + 1 < plain.size() &&
                             std::isdigit(static_cast<unsigned char>(plain[i - 1])) &&
                             std::isdigit(static_cast<unsigned char>(plain[i + 1]));
        out += decimal ? std::string("․") : std::string(1, plain[i]);
    }
    return out;
}

const ex::ItemResult* item_of(const std::optional<ex::GradeReport>& report, bool goal, const std::string& id) {
    if (!report) return nullptr;
    for (const ex::ItemResult& r : goal ? report->goals : report->questions)
        if (r.id == id) return &r;
    return nullptr;
}

// A score as the panel writes it: "%g", "1.5".
std::string number_of(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%g", v);
    return buf;
}

std::string points_of(double scored, double max) { return number_of(scored) + "/" + number_of(max); }

// A tick, a cross or an open circle (not checked yet), in its colour; the
// text after it wraps with a hanging indent.
void marked_line(const ex::ItemResult* result, const std::string& text, const Theme& theme) {
    const char* mark = !result ? "○" : result->pass ? "✓" : "✗";
    const ImU32 colour = !result ? theme.muted_text : result->pass ? theme.series_color(2) : theme.marker;
    ImGui::TextColored(ImGui::ColorConvertU32ToFloat4(colour), "%s", mark);
    ImGui::SameLine();
    ImGui::TextWrapped("%s", text.c_str());
}

void feedback_line(const ex::ItemResult* result) {
    if (!result || result->feedback.empty()) return;
    ImGui::Indent();  // the feedback in the text colour: it is what the student reads next
    ImGui::TextWrapped("%s", panel_text(result->feedback).c_str());
    ImGui::Unindent();
}

// The goals: live ticks while the student edits where the exercise asks for
// them, else the last check's.
void goals(const ExerciseSession& s, const Theme& theme) {
    const ex::Exercise& e = s.exercise();
    for (const ex::Goal& g : e.goals) {
        const ex::ItemResult* checked = item_of(s.report(), true, g.id);
        const ex::ItemResult* shown = e.live && s.live() ? item_of(s.live(), true, g.id) : checked;
        std::string label = panel_text(checked ? checked->label : g.label);
        if (label.empty()) label = panel_text(ex::default_label(g.check));
        if (checked) label += "  (" + points_of(checked->points, checked->max_points) + ")";
        marked_line(shown, label, theme);
        feedback_line(checked);
    }
}

std::optional<Json> questions(const ExerciseSession& s, const Theme& theme) {
    std::optional<Json> command;
    const auto& qs = s.exercise().questions;
    for (std::size_t i = 0; i < qs.size(); ++i) {
        const ex::Question& q = qs[i];
        const ex::ItemResult* checked = item_of(s.report(), false, q.id);
        ImGui::PushID(static_cast<int>(i));
        ImGui::Spacing();
        marked_line(checked, panel_text(q.prompt), theme);
        const std::optional<double> given = s.answer_of(q.id);
        if (q.kind == ex::QuestionKind::number) {
            // The text is the session's answer; ImGui keeps its own copy while
            // the field is being typed in, so a half-typed "-" is no answer yet.
            char buf[64] = "";
            if (given) std::snprintf(buf, sizeof buf, "%.10g", *given);
            ImGui::SetNextItemWidth(-1.0f);
            if (ImGui::InputTextWithHint("##answer", tr("your answer"), buf, sizeof buf, ImGuiInputTextFlags_CharsScientific)) {
                const std::optional<double> v = parse_decimal_text(buf);
                if (buf[0] == '\0') command = Json{{"action", "answer"}, {"id", q.id}, {"value", nullptr}};
                else if (v) command = Json{{"action", "answer"}, {"id", q.id}, {"value", *v}};
            }
        } else {
            for (std::size_t k = 0; k < q.options.size(); ++k) {
                ImGui::PushID(static_cast<int>(k));
                // An empty radio label and the option as wrapped text: an
                // option may be a sentence, and a radio's own label never wraps.
                if (ImGui::RadioButton("##option", given && *given == double(k)))
                    command = Json{{"action", "answer"}, {"id", q.id}, {"value", k}};
                ImGui::SameLine();
                ImGui::TextWrapped("%s", panel_text(q.options[k].text).c_str());
                ImGui::PopID();
            }
        }
        feedback_line(checked);
        ImGui::PopID();
    }
    return command;
}

// The buttons, each on the row while it fits; a disabled one says why in
// its tooltip.
std::optional<Json> buttons(const ExerciseSession& s) {
    std::optional<Json> command;
    bool first = true;
    const auto button = [&](const std::string& label, const char* action, bool enabled, const std::string& why) {
        if (!first) same_line_if_fits(label.c_str());
        first = false;
        ImGui::BeginDisabled(!enabled);
        if (ImGui::Button(label.c_str())) command = Json{{"action", action}};
        ImGui::EndDisabled();
        if (!enabled && !why.empty() && ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled))
            ImGui::SetTooltip("%s", why.c_str());
    };
    const ex::Exercise& e = s.exercise();
    const std::string blocked = s.check_blocked();
    // TRANSLATORS: the exercise's buttons; the tooltips say why a button cannot be pressed yet.
    button(with_key_hint(trc("exercise button", "Check"), kCheckKey), "check", blocked.empty(), blocked);
    if (!e.hints.empty())
        button(with_key_hint(trc("exercise button", "Hint"), kHintKey), "hint", s.hint_available(),
               s.hints_shown() >= int(e.hints.size()) ? tr("Every hint is shown.") : tr("A hint comes after a failed check."));
    if (e.show_solution_after >= 0)
        button(trc("exercise button", "Show solution"), "solution", s.solution_available(),
               s.solution_shown() ? tr("The solution is shown.") : tr("The solution comes after more failed checks."));
    button(trc("exercise button", "Reset"), "reset", true, "");
    if (s.can_vary()) button(trc("exercise button", "New variant"), "new-variant", true, "");
    return command;
}

void status(const ExerciseSession& s, const Theme& theme) {
    const int allowed = s.exercise().attempts;
    // TRANSLATORS: the checks made so far ({count}), of the {allowed} the exercise allows.
    std::string line = allowed > 0 ? format(tr("Checks: {count} of {allowed}"), {{"count", s.attempt()}, {"allowed", allowed}})
                                   : format(tr("Checks: {count}"), {{"count", s.attempt()}});
    // TRANSLATORS: the last check's score in points, e.g. "Score: 1.5/2".
    if (s.report())
        line += "   " + format(tr("Score: {score}/{max}"), {{"score", number_of(s.report()->score)}, {"max", number_of(s.report()->max_score)}});
    ImGui::TextWrapped("%s", line.c_str());
    if (s.report()) {
        const bool passed = s.report()->passed;
        ImGui::TextColored(ImGui::ColorConvertU32ToFloat4(passed ? theme.series_color(2) : theme.marker), "%s",
                           (passed ? "✓ " + std::string(tr("Passed")) : "✗ " + std::string(tr("Not passed yet"))).c_str());
    }
    if (const std::string blocked = s.check_blocked(); !blocked.empty()) hint_text(blocked.c_str());
    const auto& hints = s.exercise().hints;
    for (int i = 0; i < s.hints_shown() && i < int(hints.size()); ++i)
        ImGui::TextWrapped("%s", format(tr("Hint {index}: {text}"), {{"index", i + 1}, {"text", panel_text(hints[std::size_t(i)].text)}}).c_str());
}

}  // namespace

std::optional<Json> exercise_panel(const ExerciseSession& s, const Theme& theme) {
    ImGui::PushID("exercise");
    ImGui::PushTextWrapPos(0.0f);
    // TRANSLATORS: the heading of the exercise's section; {title} is the exercise's title.
    ImGui::TextWrapped("%s", format(tr("Exercise: {title}"), {{"title", panel_text(s.exercise().title)}}).c_str());
    ImGui::TextWrapped("%s", panel_text(s.exercise().prompt).c_str());
    ImGui::Spacing();
    goals(s, theme);
    std::optional<Json> command = questions(s, theme);
    ImGui::Spacing();
    if (std::optional<Json> pressed = buttons(s)) command = std::move(pressed);
    status(s, theme);
    ImGui::PopTextWrapPos();
    ImGui::PopID();
    ImGui::Separator();
    return command;
}

}  // namespace splinelab::ui
