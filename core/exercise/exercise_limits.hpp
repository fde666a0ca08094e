// Every numeric bound of the exercise format, in one place
// (docs/exercise-format.md, "Limits", holds the same table;
// tests/unit/test_exercise_doc.cpp keeps the two in step). An exercise comes
// from a link, a file or a host's message, so each count is bounded: reading
// one, and checking a scene against it on every edit, must stay cheap.
#pragma once

#include <cstddef>
#include <cstdint>

#include "seeded_random.hpp"
#include "state/limits.hpp"

namespace splinelab::exercise::limits {

// A document is refused before parsing above this size. Its start scene is a
// lecture-size state document, far below the state format's 1 MiB; a
// fragment link must stay short enough to share.
inline constexpr std::size_t kMaxExerciseBytes = std::size_t(256) << 10;
// Arrays inside objects inside arrays: the format nests at most 7 deep (a
// surface net in a mistake's state); deeper input is refused before any
// field is read, like a state document.
inline constexpr int kMaxExerciseNesting = 32;
// Every text (title, prompt, label, pass, fail, hints, options, notes), in
// characters: a paragraph. The panel shows all of them at once.
inline constexpr std::size_t kMaxTextLength = 2000;
// Ids of the exercise, its goals and its questions, in characters of
// `a-z 0-9 -`: a file name, a URL parameter and a key in results.
inline constexpr std::size_t kMaxIdLength = 64;
// Goals, questions, hints, variables and mistakes: each goal is checked on
// every edit when the exercise is live, each mistake by --validate.
inline constexpr std::size_t kMaxGoals = 32;
inline constexpr std::size_t kMaxQuestions = 16;
inline constexpr std::size_t kMaxHints = 16;
inline constexpr std::size_t kMaxVariables = 16;
inline constexpr std::size_t kMaxMistakes = 16;
// The options of a choice question: a list the student reads in full.
inline constexpr std::size_t kMinOptions = 2;
inline constexpr std::size_t kMaxOptions = 16;
// The points of one goal or question: the total stays a small sum that an
// LMS gradebook (SCORM's score.raw) holds exactly.
inline constexpr double kMaxItemPoints = 100.0;
// Checks allowed, the failed checks before a hint or the solution.
inline constexpr int kMaxAttempts = 100;
// Paths in "editable": one per handle a student may move, at most.
inline constexpr std::size_t kMaxEditablePaths = 64;
// A path's index ("points[99999]"): within the state format's point limit.
inline constexpr std::size_t kMaxPathIndex = state::limits::kMaxPoints;
// A variable's bounds and step, in absolute value: the state format's
// coordinate limit, so a value used as a coordinate is always readable.
inline constexpr double kMaxVariableValue = state::limits::kMaxCoordinate;
// The values of a stepped variable, (max - min) / step + 1: the draw picks
// one of them by scaling 53 random bits, which stays uniform far beyond this.
inline constexpr double kMaxVariableSteps = 1e9;
// A tolerance of a number question, absolute.
inline constexpr double kMaxTolerance = 1e6;
// An expression after its "=", in characters, and how deeply its
// parentheses, calls and unary signs nest: the parser recurses once per level.
inline constexpr std::size_t kMaxExpressionLength = 200;
inline constexpr int kMaxExpressionDepth = 32;
// Seeds are integers below 2^53, so that a page's JavaScript holds them exactly.
inline constexpr std::uint64_t kMaxSeed = exercise::kMaxSeed;

}  // namespace splinelab::exercise::limits
