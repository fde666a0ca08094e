// Grading (docs/exercise-format.md, "Results"): the locks first, then every
// goal and question on one scene model, then the score.
#include "grading.hpp"

#include <cmath>

#include "checks.hpp"
#include "i18n/error_text.hpp"
#include "i18n/translate.hpp"
#include "resolve.hpp"
#include "scene_model.hpp"

namespace splinelab::exercise {
namespace {

std::string joined(const std::string& first, const std::string& second) {
    if (first.empty()) return second;
    if (second.empty()) return first;
    return first + " " + second;
}

// A choice's value against the measured one: numbers within rounding (a
// measured knot or length is computed), texts and arrays entry by entry.
bool same_value(const Json& a, const Json& b) {
    if (a.is_number() && b.is_number()) {
        const double x = a.get<double>(), y = b.get<double>();
        return std::abs(x - y) <= 1e-9 * std::max(1.0, std::abs(y));
    }
    if (a.is_array() && b.is_array()) {
        if (a.size() != b.size()) return false;
        for (std::size_t i = 0; i < a.size(); ++i)
            if (!same_value(a[i], b[i])) return false;
        return true;
    }
    return a == b;
}

const double* find_answer(const Answers& answers, const std::string& id) {
    for (const auto& a : answers)
        if (a.first == id) return &a.second;
    return nullptr;
}

ItemResult grade_goal(const Goal& goal, const SceneModel& scene) {
    ItemResult item;
    item.id = goal.id;
    item.label = goal.label;
    item.max_points = goal.points;
    auto result = run_check(goal.check, scene);
    if (!result) {
        // A scene the check cannot measure (a joint the student deleted) fails the goal.
        item.feedback = joined(i18n::error_text(result.failure()), goal.fail_text);
        return item;
    }
    item.pass = result->pass;
    item.points = item.pass ? goal.points : 0.0;
    item.measured = result->measured;
    item.measured_text = result->measured_text;
    item.feedback = joined(result->feedback, item.pass ? goal.pass_text : goal.fail_text);
    return item;
}

// The option whose value the scene has, or -1.
int right_option(const Question& q, const Json& measured) {
    for (std::size_t k = 0; k < q.options.size(); ++k)
        if (same_value(q.options[k].value, measured)) return int(k);
    return -1;
}

ItemResult grade_question(const Question& q, const SceneModel& scene, const Answers& answers) {
    ItemResult item;
    item.id = q.id;
    item.label = q.prompt;
    item.max_points = q.points;
    const auto measured = run_measure(q.answer, scene);
    const double* answer = find_answer(answers, q.id);
    std::string verdict;
    if (!measured) {
        verdict = i18n::error_text(measured.failure());
    } else if (q.kind == QuestionKind::number) {
        if (!measured->is_number()) {
            verdict = i18n::format(i18n::tr("The measure gives {value}, not a number."),
                                   {{"value", state::describe(measured.value())}});
        } else {
            item.measured = measured->get<double>();
            item.measured_text = value_text(item.measured);
            item.pass = answer && std::abs(*answer - item.measured) <= q.tolerance;
            // TRANSLATORS: {answer} is the student's number, {tolerance} how far from the scene's value it may be.
            verdict = !answer     ? i18n::tr("Not answered yet.")
                      : item.pass ? i18n::trc("answer", "Right.")
                                  : i18n::format(i18n::tr("{answer} is not within {tolerance} of the value in the scene."),
                                                 {{"answer", value_text(*answer)}, {"tolerance", value_text(q.tolerance)}});
        }
    } else {
        const int right = right_option(q, measured.value());
        item.measured = right;
        item.measured_text = right >= 0 ? q.options[std::size_t(right)].text : state::describe(measured.value());
        item.pass = right >= 0 && answer && *answer == double(right);
        verdict = right < 0   ? i18n::format(i18n::tr("None of the options is the scene's value {value}."),
                                             {{"value", state::describe(measured.value())}})
                  : !answer   ? i18n::tr("Not answered yet.")
                  : item.pass ? i18n::trc("answer", "Right.")
                              : i18n::tr("Not this option.");
    }
    item.points = item.pass ? q.points : 0.0;
    item.feedback = joined(verdict, item.pass ? q.pass_text : q.fail_text);
    return item;
}

Json item_json(const ItemResult& item) {
    return {{"id", item.id},
            {"label", item.label},
            {"pass", item.pass},
            {"points", item.points},
            {"max", item.max_points},
            {"measured", std::isfinite(item.measured) ? Json(item.measured) : Json()},
            {"measured_text", item.measured_text},
            {"feedback", item.feedback}};
}

}  // namespace

Result<GradeReport> grade(const Variant& variant, const Json& document, const Answers& answers) {
    const Exercise& ex = variant.exercise;
    if (auto locked = check_locks(ex, variant.start, document); !locked) return locked.failure();
    auto scene = SceneModel::load(document);
    if (!scene) return scene.failure();
    GradeReport report;
    for (const auto& goal : ex.goals) report.goals.push_back(grade_goal(goal, scene.value()));
    for (const auto& q : ex.questions) report.questions.push_back(grade_question(q, scene.value(), answers));
    for (const auto* items : {&report.goals, &report.questions})
        for (const auto& item : *items) {
            report.score += item.points;
            report.max_score += item.max_points;
        }
    // Sums of points given as decimals (0.1 + 0.2): compared with rounding room.
    const double needed = ex.pass_score < 0.0 ? report.max_score : ex.pass_score;
    report.passed = report.score >= needed - 1e-9 * std::max(1.0, needed);
    return report;
}

Json report_json(const GradeReport& report) {
    Json goals = Json::array(), questions = Json::array();
    for (const auto& item : report.goals) goals.push_back(item_json(item));
    for (const auto& item : report.questions) questions.push_back(item_json(item));
    return {{"score", report.score},
            {"max", report.max_score},
            {"passed", report.passed},
            {"goals", goals},
            {"questions", questions}};
}

}  // namespace splinelab::exercise
