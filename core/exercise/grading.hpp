// Grading a scene against a variant: the locks, every goal and question,
// the score; and the result as the JSON that the panel's mirror, the
// splinelab:exercise event, SCORM and `splinelab check` all carry.
#pragma once

#include <string>
#include <vector>

#include "variant.hpp"

namespace splinelab::exercise {

// A student's answers to the questions: id -> a number, or a choice's index.
using Answers = std::vector<std::pair<std::string, double>>;

struct ItemResult {
    std::string id;
    std::string label;      // a goal's label or a question's prompt, resolved
    bool pass = false;
    double points = 0.0;    // scored
    double max_points = 0.0;
    double measured = 0.0;
    std::string measured_text;
    std::string feedback;   // the check's words, then the goal's pass or fail text
};

struct GradeReport {
    double score = 0.0;
    double max_score = 0.0;
    bool passed = false;
    std::vector<ItemResult> goals;
    std::vector<ItemResult> questions;
};

// `document`: the full state document to grade. Fails (an error naming the
// field) when it is not a document of the variant's demo, or a locked value
// differs from the start.
Result<GradeReport> grade(const Variant& variant, const Json& document, const Answers& answers);

// Whether `candidate` changes only what the exercise leaves editable
// (Exercise::editable, plus the fields that only present a scene), compared
// with `baseline`. Both are full documents written by the same writer. The
// error says what is fixed, in the demo's words: "P0 is fixed in this exercise."
Result<void> check_locks(const Exercise& exercise, const Json& baseline, const Json& candidate);

// {"score", "max", "passed", "goals": [{"id", "label", "pass", "points", "max", "measured", "measured_text", "feedback"}],
//  "questions": [...]}
Json report_json(const GradeReport& report);

// What `splinelab check --validate` and the shipped exercises' tests
// require: the solution passes everything, the start does not pass, and each
// mistake fails the goals it names. Errors say which.
Result<void> validate_variant(const Variant& variant);

}  // namespace splinelab::exercise
