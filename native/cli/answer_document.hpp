// What a student hands in for `splinelab check` (docs/exercise-format.md,
// "Answers and splinelab check"): either a state document, as the app
// saves and exports it, or an answer document that also carries the
// variant's seed and the answers to the exercise's questions:
//   {"format": "splinelab-answer", "version": 1, "exercise": "ID", "seed": N,
//    "state": {a state document}, "answers": {"question-id": number}}
// Read as untrusted input: every error names the field.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "exercise/grading.hpp"
#include "math/result.hpp"
#include "state/json_fields.hpp"

namespace splinelab::cli {

inline constexpr const char* kAnswerFormat = "splinelab-answer";
inline constexpr int kAnswerVersion = 1;

struct HandedIn {
    bool answer_document = false;        // false: a bare state document
    std::string exercise;                // the exercise id it answers (answer documents)
    std::optional<std::uint64_t> seed;   // the variant it answers (answer documents, optional)
    std::string demo;                    // the state document's demo
    state::Json state;                   // the full state document, envelope included
    exercise::Answers answers;           // question id -> a number, or a choice's index from 0
};

// The envelope of the state is checked here (an object with a string
// "demo"); its fields are read by the grader, against the exercise's demo.
Result<HandedIn> read_handed_in(const std::string& text);

}  // namespace splinelab::cli
