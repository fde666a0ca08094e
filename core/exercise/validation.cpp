// What makes an exercise sound (`splinelab check --validate` and the tests
// of every shipped exercise): its solution passes, its start does not, and
// each typical mistake fails the goals it names.
#include <algorithm>

#include "grading.hpp"
#include "scene_model.hpp"

namespace splinelab::exercise {
namespace {

std::string seed_words(const Variant& v) { return " (seed " + std::to_string(v.seed) + ")"; }

// The answers a student reading the solution scene would give: the measured
// numbers, and for a choice the index of the option that has the value
// (grading without answers measures both).
Result<Answers> solution_answers(const Variant& variant) {
    auto probe = grade(variant, variant.solution, {});
    if (!probe) return make_error(probe.code(), "the solution" + seed_words(variant) + ": " + probe.error(), "solution");
    Answers answers;
    for (std::size_t i = 0; i < probe->questions.size(); ++i) {
        const ItemResult& item = probe->questions[i];
        const bool measured = variant.exercise.questions[i].kind == QuestionKind::number ? !item.measured_text.empty()
                                                                                          : item.measured >= 0.0;
        if (!measured)
            return make_error(ErrorCode::invalid, "question \"" + item.id + "\" on the solution" + seed_words(variant) + ": " + item.feedback,
                              "questions[" + std::to_string(i) + "]");
        answers.emplace_back(item.id, item.measured);
    }
    return answers;
}

// The first item of a report that fails, as words.
std::string first_failure(const GradeReport& report) {
    for (const auto* items : {&report.goals, &report.questions})
        for (const auto& item : *items)
            if (!item.pass) return "\"" + item.id + "\": " + item.feedback;
    return "";
}

}  // namespace

Result<void> validate_variant(const Variant& variant) {
    const Exercise& ex = variant.exercise;
    SPLINELAB_TRY(answers, solution_answers(variant));
    auto solved = grade(variant, variant.solution, answers);
    if (!solved) return make_error(solved.code(), "the solution" + seed_words(variant) + ": " + solved.error(), "solution");
    for (const auto* items : {&solved->goals, &solved->questions})
        for (const auto& item : *items)
            if (!item.pass)
                return make_error(ErrorCode::invalid, "the solution" + seed_words(variant) + " fails \"" + item.id + "\": " + item.feedback,
                                  "solution");

    auto started = grade(variant, variant.start, {});
    if (!started) return make_error(started.code(), "the start" + seed_words(variant) + ": " + started.error(), "start");
    if (started->passed)
        return make_error(ErrorCode::invalid, "the start" + seed_words(variant) + " already passes: a student would pass without a change",
                          "start");
    // Unanswered questions always fail, so with goals the start must fail one
    // of them: else the task asks for no change of the scene at all.
    const bool a_goal_fails = std::any_of(started->goals.begin(), started->goals.end(), [](const ItemResult& g) { return !g.pass; });
    if (!started->goals.empty() && !a_goal_fails)
        return make_error(ErrorCode::invalid,
                          "the start" + seed_words(variant) + " already passes every goal: only the questions are left to answer",
                          "start");

    for (std::size_t m = 0; m < ex.mistakes.size(); ++m) {
        const Mistake& mistake = ex.mistakes[m];
        const std::string name = "mistake " + std::to_string(m) + (mistake.note.empty() ? "" : " (" + mistake.note + ")");
        const std::string field = "mistakes[" + std::to_string(m) + "]";
        auto report = grade(variant, merge_fields(variant.start, mistake.state), answers);
        if (!report) return make_error(report.code(), name + seed_words(variant) + ": " + report.error(), field);
        for (const auto& id : mistake.fails)
            for (const auto& item : report->goals)
                if (item.id == id && item.pass)
                    return make_error(ErrorCode::invalid, name + seed_words(variant) + " passes goal \"" + id + "\", which it should fail" +
                                          (first_failure(report.value()).empty() ? "" : "; it fails " + first_failure(report.value())),
                                      field);
    }
    return {};
}

}  // namespace splinelab::exercise
