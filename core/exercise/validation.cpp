// What makes an exercise sound (`splinelab check --validate` and the tests
// of every shipped exercise): its solution passes, its start does not, and
// each typical mistake fails the goals it names.
#include <algorithm>

#include "exercise_errors.hpp"
#include "grading.hpp"
#include "scene_model.hpp"

namespace splinelab::exercise {
namespace {

// {seed} of a message: the variant's seed.
MessageArg seed_of(const Variant& v) { return {"seed", std::to_string(v.seed)}; }

// The answers a student reading the solution scene would give: the measured
// numbers, and for a choice the index of the option that has the value
// (grading without answers measures both).
Result<Answers> solution_answers(const Variant& variant) {
    auto probe = grade(variant, variant.solution, {});
    if (!probe)
        return compose_error(probe.code(), "solution", N_("the solution (seed {seed}): {error}"), {seed_of(variant)},
                             {error_arg("error", probe.failure())});
    Answers answers;
    for (std::size_t i = 0; i < probe->questions.size(); ++i) {
        const ItemResult& item = probe->questions[i];
        const bool measured = variant.exercise.questions[i].kind == QuestionKind::number ? !item.measured_text.empty()
                                                                                          : item.measured >= 0.0;
        if (!measured)
            return make_error(ErrorCode::invalid, "questions[" + std::to_string(i) + "]",
                              N_("question \"{id}\" on the solution (seed {seed}): {feedback}"),
                              {{"id", item.id}, seed_of(variant), {"feedback", item.feedback}});
        answers.emplace_back(item.id, item.measured);
    }
    return answers;
}

// The first item of a report that fails, or nullptr.
const ItemResult* first_failure(const GradeReport& report) {
    for (const auto* items : {&report.goals, &report.questions})
        for (const auto& item : *items)
            if (!item.pass) return &item;
    return nullptr;
}

}  // namespace

Result<void> validate_variant(const Variant& variant) {
    const Exercise& ex = variant.exercise;
    SPLINELAB_TRY(answers, solution_answers(variant));
    auto solved = grade(variant, variant.solution, answers);
    if (!solved)
        return compose_error(solved.code(), "solution", N_("the solution (seed {seed}): {error}"), {seed_of(variant)},
                             {error_arg("error", solved.failure())});
    for (const auto* items : {&solved->goals, &solved->questions})
        for (const auto& item : *items)
            if (!item.pass)
                return make_error(ErrorCode::invalid, "solution", N_("the solution (seed {seed}) fails \"{id}\": {feedback}"),
                                  {seed_of(variant), {"id", item.id}, {"feedback", item.feedback}});

    auto started = grade(variant, variant.start, {});
    if (!started)
        return compose_error(started.code(), "start", N_("the start (seed {seed}): {error}"), {seed_of(variant)},
                             {error_arg("error", started.failure())});
    if (started->passed)
        return make_error(ErrorCode::invalid, "start",
                          N_("the start (seed {seed}) already passes: a student would pass without a change"),
                          {seed_of(variant)});
    // Unanswered questions always fail, so with goals the start must fail one
    // of them: else the task asks for no change of the scene at all.
    const bool a_goal_fails = std::any_of(started->goals.begin(), started->goals.end(), [](const ItemResult& g) { return !g.pass; });
    if (!started->goals.empty() && !a_goal_fails)
        return make_error(ErrorCode::invalid, "start",
                          N_("the start (seed {seed}) already passes every goal: only the questions are left to answer"),
                          {seed_of(variant)});

    for (std::size_t m = 0; m < ex.mistakes.size(); ++m) {
        const Mistake& mistake = ex.mistakes[m];
        // The mistake as the messages name it: its number, and its note (an author's words, not translated).
        MessageArgs name = {{"index", std::to_string(m)}, {"note", mistake.note}, seed_of(variant)};
        const bool noted = !mistake.note.empty();
        const std::string field = "mistakes[" + std::to_string(m) + "]";
        auto report = grade(variant, merge_fields(variant.start, mistake.state), answers);
        if (!report)
            return compose_error(report.code(), field,
                                 noted ? N_("mistake {index} ({note}) (seed {seed}): {error}")
                                       : N_("mistake {index} (seed {seed}): {error}"),
                                 name, {error_arg("error", report.failure())});
        for (const auto& id : mistake.fails)
            for (const auto& item : report->goals)
                if (item.id == id && item.pass) {
                    MessageArgs args = name;
                    args.push_back({"id", id});
                    const ItemResult* failure = first_failure(report.value());
                    if (!failure)
                        return make_error(ErrorCode::invalid, field,
                                          noted ? N_("mistake {index} ({note}) (seed {seed}) passes goal \"{id}\", which it should fail")
                                                : N_("mistake {index} (seed {seed}) passes goal \"{id}\", which it should fail"),
                                          std::move(args));
                    args.push_back({"failed", failure->id});
                    args.push_back({"feedback", failure->feedback});
                    return make_error(ErrorCode::invalid, field,
                                      noted ? N_("mistake {index} ({note}) (seed {seed}) passes goal \"{id}\", which it "
                                                 "should fail; it fails \"{failed}\": {feedback}")
                                            : N_("mistake {index} (seed {seed}) passes goal \"{id}\", which it should fail; "
                                                 "it fails \"{failed}\": {feedback}"),
                                      std::move(args));
                }
    }
    return {};
}

}  // namespace splinelab::exercise
