#include "exercise_session.hpp"

#include <algorithm>
#include <cmath>

#include "description.hpp"
#include "exercise/checks.hpp"
#include "exercise/seeded_random.hpp"
#include "i18n/error_text.hpp"
#include "i18n/translate.hpp"
#include "math_text.hpp"

namespace splinelab::ui {

using i18n::format;
using i18n::trc;
using state::Json;
namespace ex = exercise;

namespace {

// Points as a sentence says them: "2", "1.5", never "2.00".
std::string points_text(double v) {
    std::string s = spoken_number(v, 2);
    while (s.find('.') != std::string::npos && (s.back() == '0' || s.back() == '.')) s.pop_back();
    return s;
}

std::string as_sentence(std::string text) {
    while (!text.empty() && text.back() == ' ') text.pop_back();
    if (!text.empty() && text.back() != '.' && text.back() != '!' && text.back() != '?') text += '.';
    return text;
}

const ex::ItemResult* find_item(const std::optional<ex::GradeReport>& report, bool goal, const std::string& id) {
    if (!report) return nullptr;
    const auto& items = goal ? report->goals : report->questions;
    const auto it = std::find_if(items.begin(), items.end(), [&](const ex::ItemResult& r) { return r.id == id; });
    return it == items.end() ? nullptr : &*it;
}

Json pass_or_null(const ex::ItemResult* item) { return item ? Json(item->pass) : Json(nullptr); }

}  // namespace

std::uint64_t seed_from_option(const std::string& text) {
    if (text.empty()) return 0;
    // At most 16 digits: no overflow before the bound is compared.
    const bool digits = text.size() <= 16 && std::all_of(text.begin(), text.end(), [](char c) { return c >= '0' && c <= '9'; });
    std::uint64_t v = 0;
    for (char c : text) v = v * 10 + static_cast<std::uint64_t>(c - '0');
    return digits && v <= ex::kMaxSeed ? v : ex::seed_from_text(text);
}

// [SECTION] opening, variants, the rules

Result<ExerciseSession> ExerciseSession::open(const std::string& exercise_json, std::uint64_t seed) {
    Result<ex::Exercise> read = ex::read_exercise(exercise_json);
    if (!read) return read.failure();
    ExerciseSession s;
    s.source_ = std::move(read).value();
    if (Result<void> drawn = s.new_variant(seed); !drawn) return drawn.failure();
    return s;
}

Result<void> ExerciseSession::new_variant(std::uint64_t seed) {
    Result<ex::Variant> v = ex::make_variant(source_, std::min(seed, ex::kMaxSeed));
    if (!v) return v.failure();
    variant_ = std::move(v).value();
    attempt_ = failed_ = hints_shown_ = 0;
    solution_shown_ = false;
    answers_.clear();
    report_.reset();
    live_.reset();
    baseline_ = variant_.start;  // until the app has loaded and saved it
    return {};
}

std::uint64_t ExerciseSession::next_seed() const {
    ex::SeededRandom random(variant_.seed ^ 0x9E3779B97F4A7C15ull);
    return random.next() & ex::kMaxSeed;
}

double ExerciseSession::max_score() const {
    double max = 0.0;
    for (const ex::Goal& g : exercise().goals) max += g.points;
    for (const ex::Question& q : exercise().questions) max += q.points;
    return max;
}

std::optional<double> ExerciseSession::answer_of(const std::string& question) const {
    for (const auto& [id, value] : answers_)
        if (id == question) return value;
    return std::nullopt;
}

std::optional<Error> ExerciseSession::blocked() const {
    const int allowed = exercise().attempts;
    // TRANSLATORS: {count} is the number of checks the exercise allows (at least 1).
    if (allowed > 0 && attempt_ >= allowed)
        return make_error(ErrorCode::invalid, "", N_("No checks left: all {count} are used."),
                          {{"count", std::to_string(allowed)}});
    if (solution_shown_) return make_error(ErrorCode::invalid, N_("The solution was shown, so there is nothing left to check."));
    return std::nullopt;
}

std::string ExerciseSession::check_blocked() const {
    const std::optional<Error> why = blocked();
    return why ? i18n::error_text(*why) : std::string();
}

bool ExerciseSession::hint_available() const {
    const auto& hints = exercise().hints;
    return hints_shown_ < static_cast<int>(hints.size()) && hints[std::size_t(hints_shown_)].after <= failed_;
}

bool ExerciseSession::solution_available() const {
    const int after = exercise().show_solution_after;
    return after >= 0 && failed_ >= after && !solution_shown_;
}

Result<void> ExerciseSession::check_locks(const Json& document) const {
    return ex::check_locks(exercise(), baseline_, document);
}

// [SECTION] what the student does

Result<ex::GradeReport> ExerciseSession::check(const Json& document) {
    if (std::optional<Error> why = blocked()) return *why;
    Result<ex::GradeReport> graded = ex::grade(variant_, document, answers_);
    if (!graded) return graded;
    ++attempt_;
    if (!graded->passed) ++failed_;
    report_ = *graded;
    live_ = *graded;
    checked_ = document;
    return graded;
}

void ExerciseSession::relocalize() {
    if (Result<ex::Variant> v = ex::relocalized(source_, variant_)) variant_ = std::move(v).value();
    // Grading is deterministic, so grading the same scene again only changes
    // the language of its feedback.
    if (checked_ && report_)
        if (Result<ex::GradeReport> graded = ex::grade(variant_, *checked_, answers_)) report_ = std::move(graded).value();
}

bool ExerciseSession::update_live(const Json& document) {
    if (!exercise().live) return false;
    Result<ex::GradeReport> graded = ex::grade(variant_, document, answers_);
    if (!graded) return false;
    const auto ticks = [](const std::optional<ex::GradeReport>& r) {
        std::vector<bool> out;
        if (r)
            for (const auto& g : r->goals) out.push_back(g.pass);
        return out;
    };
    const bool changed = ticks(live_) != ticks(std::optional<ex::GradeReport>(*graded));
    live_ = std::move(graded).value();
    return changed;
}

Result<std::string> ExerciseSession::hint() {
    const auto& hints = exercise().hints;
    if (hints_shown_ >= static_cast<int>(hints.size()))
        return make_error(ErrorCode::invalid, hints.empty() ? N_("This exercise has no hints.") : N_("Every hint is shown already."));
    const ex::Hint& next = hints[std::size_t(hints_shown_)];
    // An Error's template has one form: the English singular and plural are
    // two templates (a language with more forms words them to fit).
    if (next.after > failed_)
        return make_error(ErrorCode::invalid, "",
                          next.after == 1 ? N_("The next hint comes after {count} failed check.")
                                          : N_("The next hint comes after {count} failed checks."),
                          {{"count", std::to_string(next.after)}});
    ++hints_shown_;
    return math_text(next.text);
}

Result<Json> ExerciseSession::solution() {
    const int after = exercise().show_solution_after;
    if (after < 0) return make_error(ErrorCode::invalid, N_("This exercise does not show its solution."));
    if (failed_ < after)
        return make_error(ErrorCode::invalid, "",
                          after == 1 ? N_("The solution is shown after {count} failed check.")
                                     : N_("The solution is shown after {count} failed checks."),
                          {{"count", std::to_string(after)}});
    solution_shown_ = true;
    return variant_.solution;
}

Result<void> ExerciseSession::answer(const std::string& question, std::optional<double> value) {
    const auto& qs = exercise().questions;
    const auto q = std::find_if(qs.begin(), qs.end(), [&](const ex::Question& x) { return x.id == question; });
    if (q == qs.end())
        return make_error(ErrorCode::unknown_field, "id", N_("no question \"{id}\" in this exercise"), {{"id", question.substr(0, 64)}});
    answers_.erase(std::remove_if(answers_.begin(), answers_.end(), [&](const auto& a) { return a.first == question; }),
                   answers_.end());
    if (!value) return {};
    if (!std::isfinite(*value)) return make_error(ErrorCode::not_finite, N_("an answer must be a finite number"), "value");
    if (q->kind == ex::QuestionKind::choice &&
        (*value < 0 || *value >= double(q->options.size()) || std::floor(*value) != *value))
        return make_error(ErrorCode::out_of_range, "value", N_("a choice is answered by an option's index from 0 to {max}"),
                          {{"max", std::to_string(q->options.size() - 1)}});
    answers_.emplace_back(question, *value);
    return {};
}

std::string ExerciseSession::summary() const {
    if (!report_) return {};
    const int allowed = exercise().attempts;
    // TRANSLATORS: after the student pressed Check: check number {attempt} (of {allowed} allowed), the
    // score in points ({score} and {max} may be fractions, "1.5").
    std::string out = format(allowed > 0 ? trc("exercise score", "Check {attempt} of {allowed}: {score} of {max} points.")
                                         : trc("exercise score", "Check {attempt}: {score} of {max} points."),
                             {{"attempt", attempt_},
                              {"allowed", allowed},
                              {"score", points_text(report_->score)},
                              {"max", points_text(report_->max_score)}});
    if (report_->passed) return out + " " + trc("exercise result", "Passed.");
    for (const auto* items : {&report_->goals, &report_->questions})
        for (const ex::ItemResult& item : *items)
            if (!item.pass && !item.feedback.empty()) out += " " + as_sentence(item.feedback);
    return out;
}

// [SECTION] the panel's data

Json ExerciseSession::to_json() const {
    const ex::Exercise& e = exercise();
    Json goals = Json::array();
    for (const ex::Goal& g : e.goals) {
        const ex::ItemResult* checked = find_item(report_, true, g.id);
        const ex::ItemResult* live = e.live ? find_item(live_, true, g.id) : nullptr;
        const std::string label = checked ? checked->label : g.label.empty() ? ex::default_label(g.check) : g.label;
        goals.push_back({{"id", g.id},
                         {"label", math_text(label)},
                         {"pass", pass_or_null(checked)},
                         {"points", checked ? checked->points : 0.0},
                         {"max", g.points},
                         {"measured", checked ? Json(checked->measured) : Json(nullptr)},
                         {"measured_text", checked ? checked->measured_text : ""},
                         {"feedback", checked ? math_text(checked->feedback) : ""},
                         {"live_pass", pass_or_null(live)}});
    }
    Json questions = Json::array();
    for (const ex::Question& q : e.questions) {
        const ex::ItemResult* checked = find_item(report_, false, q.id);
        Json options = Json::array();
        for (const ex::ChoiceOption& o : q.options) options.push_back(math_text(o.text));
        const std::optional<double> given = answer_of(q.id);
        questions.push_back({{"id", q.id},
                             {"prompt", math_text(q.prompt)},
                             {"kind", q.kind == ex::QuestionKind::choice ? "choice" : "number"},
                             {"options", options},
                             {"answer", given ? Json(*given) : Json(nullptr)},
                             {"pass", pass_or_null(checked)},
                             {"points", checked ? checked->points : 0.0},
                             {"max", q.points},
                             {"feedback", checked ? math_text(checked->feedback) : ""}});
    }
    Json hints = Json::array();
    for (int i = 0; i < hints_shown_ && i < static_cast<int>(e.hints.size()); ++i)
        hints.push_back(math_text(e.hints[std::size_t(i)].text));
    const std::string blocked = check_blocked();
    return {{"id", source_.id},
            {"demo", source_.demo},
            {"title", math_text(e.title)},
            {"prompt", math_text(e.prompt)},
            {"prompt_source", e.prompt},
            {"seed", variant_.seed},
            {"attempt", attempt_},
            {"attempts", e.attempts},
            {"attempts_left", e.attempts > 0 ? Json(std::max(0, e.attempts - attempt_)) : Json(nullptr)},
            {"failed", failed_},
            {"score", report_ ? report_->score : 0.0},
            {"max", report_ ? report_->max_score : max_score()},
            {"passed", report_ && report_->passed},
            {"checked", report_.has_value()},
            {"summary", summary()},
            {"goals", goals},
            {"questions", questions},
            {"hints", hints},
            {"hint_available", hint_available()},
            {"solution_available", solution_available()},
            {"solution_shown", solution_shown_},
            {"can_check", blocked.empty()},
            {"check_blocked", blocked},
            {"can_vary", can_vary()},
            {"live", e.live}};
}

}  // namespace splinelab::ui
