// An open exercise as a value: the exercise, the variant its seed draws,
// what the student did (checks, hints, the solution, answers) and the
// results. The App owns one while an exercise is open and keeps the scene;
// this keeps the rules (docs/exercise-format.md): attempts run out, hints
// come after failed checks, the solution only where the exercise allows it,
// and the locks hold against the start as the app saved it.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "exercise/grading.hpp"
#include "math/result.hpp"
#include "state/json_fields.hpp"

namespace splinelab::ui {

// A seed as a link, the command line or a host gives it: decimal digits
// below 2^53 are that number, any other text (a learner id) is hashed with
// exercise::seed_from_text, and "" is 0.
std::uint64_t seed_from_option(const std::string& text);

class ExerciseSession {
public:
    // Reads the document (errors name the field) and draws the variant of `seed`.
    static Result<ExerciseSession> open(const std::string& exercise_json, std::uint64_t seed);

    const exercise::Exercise& exercise() const { return variant_.exercise; }  // resolved for this seed
    const exercise::Variant& variant() const { return variant_; }
    const std::string& id() const { return source_.id; }
    const std::string& demo() const { return source_.demo; }
    std::uint64_t seed() const { return variant_.seed; }
    int attempt() const { return attempt_; }  // checks made
    int failed() const { return failed_; }    // checks that did not pass
    int hints_shown() const { return hints_shown_; }
    bool solution_shown() const { return solution_shown_; }
    bool can_vary() const { return !source_.vary.empty(); }
    const std::optional<exercise::GradeReport>& report() const { return report_; }  // the last check's
    const std::optional<exercise::GradeReport>& live() const { return live_; }
    std::optional<double> answer_of(const std::string& question) const;
    double max_score() const;

    // Why Check cannot be pressed now, "" when it can: the attempts are used
    // up, or the solution was shown (checking it would score the answer given).
    std::string check_blocked() const;
    bool hint_available() const;      // a hint that the failed checks have unlocked is not shown yet
    bool solution_available() const;  // allowed by show_solution_after, and not shown yet

    // The locks are measured from the start as the app saved it once loaded
    // (the same writer as every later document), not from the document as written.
    const state::Json& baseline() const { return baseline_; }
    void set_baseline(state::Json document) { baseline_ = std::move(document); }
    Result<void> check_locks(const state::Json& document) const;

    // One attempt: grades `document` with the answers given. A document that
    // is refused (a lock, another demo) or a blocked check is an error and
    // uses no attempt.
    Result<exercise::GradeReport> check(const state::Json& document);
    // Grades without counting, for the live ticks (only if the exercise asks
    // for them). True when a tick changed.
    bool update_live(const state::Json& document);
    // The next unlocked hint's text, shown from now on.
    Result<std::string> hint();
    // The solution's document, shown from now on; an error where not allowed.
    Result<state::Json> solution();
    // A new variant: the checks, hints, answers and results start over.
    Result<void> new_variant(std::uint64_t seed);
    // After a change of language: the exercise's texts and the last check's
    // feedback in the new one. The variant's values, the scores, attempts,
    // hints and answers stay as they are.
    void relocalize();
    // The seed "New variant" draws next: from this one, so a retry is reproducible.
    std::uint64_t next_seed() const;
    // A question's answer: a number, or a choice's option index; nullopt clears it.
    Result<void> answer(const std::string& question, std::optional<double> value);

    // "Check 2 of 3: 2 of 3 points." (in the active language) and, when it failed, the feedback of
    // each goal or question that failed; "" before the first check.
    std::string summary() const;

    // {"exercise", "seed", "attempt", "failed", "hints", "solution_shown",
    //  "answers": {id: value}, "report": report_json or null, "state": `state`}
    state::Json progress_json(const state::Json& state) const;
    // This session as `progress` left it (of the same exercise, any seed),
    // and the state document it saved; the baseline still has to be set.
    Result<std::pair<ExerciseSession, state::Json>> resumed(const state::Json& progress) const;

    // What the panel and the accessible mirror show (App::exercise_json).
    state::Json to_json() const;

private:
    // check_blocked() as an Error, which the panel and the notice translate.
    std::optional<Error> blocked() const;

    exercise::Exercise source_;  // as written: a new variant is drawn from it
    exercise::Variant variant_;
    state::Json baseline_;
    int attempt_ = 0, failed_ = 0, hints_shown_ = 0;
    bool solution_shown_ = false;
    exercise::Answers answers_;
    std::optional<exercise::GradeReport> report_, live_;
    std::optional<state::Json> checked_;  // what the last Check graded, for relocalize
};

}  // namespace splinelab::ui
