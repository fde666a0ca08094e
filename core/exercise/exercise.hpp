// An exercise document (docs/exercise-format.md): a task set on one demo, as
// a value read from untrusted JSON. The reader checks every field against
// its bound (limits.hpp) and names the field in its error, like the state
// readers; it also builds the start scene and runs every goal on it once, so
// a check that does not fit the demo is refused when the exercise is read,
// not when a student presses Check.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "math/result.hpp"
#include "state/json_fields.hpp"

namespace splinelab::exercise {

using state::Json;

inline constexpr int kExerciseVersion = 1;
inline constexpr const char* kExerciseFormat = "splinelab-exercise";

// A variable drawn from the seed: min + k * step within [min, max] (step 0: any value).
struct Variable {
    std::string name;
    double min = 0.0, max = 0.0, step = 0.0;
};

// One check of the scene. `check` holds the kind and its fields as written,
// numbers possibly as "= expression" strings until a variant resolves them.
struct Goal {
    std::string id;
    std::string label;  // may contain {name}; empty: made from the check
    Json check;         // {"check": kind, ...fields}
    double points = 1.0;
    std::string pass_text, fail_text;
};

enum class QuestionKind { number, choice };

struct ChoiceOption {
    std::string text;
    Json value;
};

struct Question {
    std::string id;
    QuestionKind kind = QuestionKind::number;
    std::string prompt;
    std::vector<ChoiceOption> options;  // choice only
    Json answer;                        // {"measure": kind, ...fields}: computed from the scene
    double tolerance = 1e-6;            // number only, absolute
    double points = 1.0;
    std::string pass_text, fail_text;
};

struct Hint {
    int after = 1;  // shown once this many checks have failed
    std::string text;
};

// A typical wrong answer: fields merged over the start, and the goals it must fail.
struct Mistake {
    std::string note;
    Json state;
    std::vector<std::string> fails;
};

struct Exercise {
    std::string id, demo, topic, title, prompt;
    std::vector<Variable> vary;
    Json start;                         // state fields of `demo`, without the envelope
    std::vector<std::string> editable;  // paths: "points", "points[1]", "tension"
    std::vector<Goal> goals;
    std::vector<Question> questions;
    std::vector<Hint> hints;
    Json solution;                      // fields merged over `start`
    int show_solution_after = -1;       // failed checks before "Show solution"; -1: never
    int attempts = 0;                   // 0: any number
    double pass_score = -1.0;           // -1: the maximum score
    bool live = false;
    std::vector<Mistake> mistakes;
};

// Refuses documents larger than limits::kMaxExerciseBytes before parsing.
Result<Exercise> read_exercise(const std::string& text);
Result<Exercise> read_exercise_json(const Json& document);

}  // namespace splinelab::exercise
