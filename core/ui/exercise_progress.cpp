// An open exercise's progress, saved and resumed (a page's localStorage, a
// SCORM package's suspend_data): the counts, the answers, the last result and
// the scene. It comes back from storage the student or an LMS controls, so
// it is read like any untrusted document.
#include <cmath>

#include "exercise/seeded_random.hpp"
#include "exercise_session.hpp"
#include "i18n/translate.hpp"

namespace splinelab::ui {

using state::Json;
namespace ex = exercise;

namespace {

// A report that progress_json wrote, read back: progress comes from a page's
// storage or an LMS, so it is checked like any document.
Result<ex::GradeReport> read_report(const Json& j) {
    const auto bad = [](const std::string& field) {
        return make_error(ErrorCode::wrong_type, "report." + field, N_("the saved result's \"{field}\" is not what was saved"),
                          {{"field", field}});
    };
    if (!j.is_object()) return bad("report");
    ex::GradeReport r;
    for (const char* key : {"score", "max"})
        if (!j.contains(key) || !j[key].is_number() || !std::isfinite(j[key].get<double>())) return bad(key);
    if (!j.contains("passed") || !j["passed"].is_boolean()) return bad("passed");
    r.score = j["score"].get<double>();
    r.max_score = j["max"].get<double>();
    r.passed = j["passed"].get<bool>();
    for (const char* list : {"goals", "questions"}) {
        if (!j.contains(list) || !j[list].is_array() || j[list].size() > 1000) return bad(list);
        for (const Json& item : j[list]) {
            if (!item.is_object()) return bad(list);
            ex::ItemResult out;
            for (const char* key : {"id", "label", "measured_text", "feedback"})
                if (!item.contains(key) || !item[key].is_string()) return bad(std::string(list) + "." + key);
            for (const char* key : {"points", "max"})
                if (!item.contains(key) || !item[key].is_number()) return bad(std::string(list) + "." + key);
            if (!item.contains("pass") || !item["pass"].is_boolean()) return bad(std::string(list) + ".pass");
            out.id = item["id"].get<std::string>();
            out.label = item["label"].get<std::string>();
            out.measured_text = item["measured_text"].get<std::string>();
            out.feedback = item["feedback"].get<std::string>();
            out.points = item["points"].get<double>();
            out.max_points = item["max"].get<double>();
            out.pass = item["pass"].get<bool>();
            if (item.contains("measured") && item["measured"].is_number()) out.measured = item["measured"].get<double>();
            (std::string(list) == "goals" ? r.goals : r.questions).push_back(std::move(out));
        }
    }
    return r;
}

Result<int> read_count(const Json& progress, const char* key, int max) {
    if (!progress.contains(key) || !progress[key].is_number_integer())
        return make_error(ErrorCode::wrong_type, key, N_("the progress needs \"{field}\" as a whole number"), {{"field", key}});
    const long long v = progress[key].get<long long>();
    if (v < 0 || v > max)
        return make_error(ErrorCode::out_of_range, key, N_("the progress's \"{field}\" must be from 0 to {max}"),
                          {{"field", key}, {"max", std::to_string(max)}});
    return static_cast<int>(v);
}

}  // namespace

Json ExerciseSession::progress_json(const Json& state) const {
    Json answers = Json::object();
    for (const auto& [id, value] : answers_) answers[id] = value;
    return {{"exercise", source_.id}, {"seed", variant_.seed},      {"attempt", attempt_},
            {"failed", failed_},      {"hints", hints_shown_},      {"solution_shown", solution_shown_},
            {"answers", answers},     {"report", report_ ? ex::report_json(*report_) : Json(nullptr)},
            {"state", state}};
}

Result<std::pair<ExerciseSession, Json>> ExerciseSession::resumed(const Json& progress) const {
    if (!progress.is_object()) return make_error(ErrorCode::parse, N_("the progress must be a JSON object"));
    if (!progress.contains("exercise") || !progress["exercise"].is_string() ||
        progress["exercise"].get<std::string>() != source_.id)
        return make_error(ErrorCode::invalid, "exercise", N_("the progress is of another exercise than \"{exercise}\""),
                          {{"exercise", source_.id}});
    if (!progress.contains("seed") || !progress["seed"].is_number_unsigned() ||
        progress["seed"].get<std::uint64_t>() > ex::kMaxSeed)
        return make_error(ErrorCode::out_of_range, N_("the progress's \"seed\" must be a whole number below 2^53"), "seed");
    if (!progress.contains("state") || !progress["state"].is_object())
        return make_error(ErrorCode::wrong_type, N_("the progress needs its \"state\" document"), "state");
    ExerciseSession s = *this;
    if (Result<void> drawn = s.new_variant(progress["seed"].get<std::uint64_t>()); !drawn) return drawn.failure();
    const int allowed = s.exercise().attempts;
    auto attempt = read_count(progress, "attempt", allowed > 0 ? allowed : 1000000);
    if (!attempt) return attempt.failure();
    auto failed = read_count(progress, "failed", *attempt);
    if (!failed) return failed.failure();
    auto hints = read_count(progress, "hints", static_cast<int>(s.exercise().hints.size()));
    if (!hints) return hints.failure();
    s.attempt_ = *attempt;
    s.failed_ = *failed;
    s.hints_shown_ = *hints;
    s.solution_shown_ = progress.value("solution_shown", false) == true;
    if (progress.contains("answers")) {
        const Json& answers = progress["answers"];
        if (!answers.is_object()) return make_error(ErrorCode::wrong_type, N_("the progress's \"answers\" must be an object"), "answers");
        for (const auto& [id, value] : answers.items()) {
            if (!value.is_number()) return make_error(ErrorCode::wrong_type, N_("an answer must be a number"), "answers." + id);
            if (Result<void> given = s.answer(id, value.get<double>()); !given) return given.failure();
        }
    }
    if (progress.contains("report") && !progress["report"].is_null()) {
        Result<ex::GradeReport> report = read_report(progress["report"]);
        if (!report) return report.failure();
        s.report_ = std::move(report).value();
    }
    return std::pair<ExerciseSession, Json>(std::move(s), progress["state"]);
}

}  // namespace splinelab::ui
