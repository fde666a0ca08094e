// The exercise commands of the splinelab CLI (docs/exercise-format.md,
// "Answers and splinelab check"), on documents already read into memory:
//   check EXERCISE ANSWER [--seed N]   grade a handed-in scene
//   check --validate EXERCISE [--seed N]
//   exercise EXERCISE [--seed N]       the variant's starting scene
// An Error is a bad document or usage; its message starts with the name of
// the file at fault, and main.cpp prints it as one line with exit code 2.
#pragma once

#include <cstdint>
#include <cstdio>
#include <optional>
#include <string>

#include "math/result.hpp"

namespace splinelab::cli {

struct NamedText {
    std::string name;  // for messages: the path, or "<stdin>"
    std::string text;
};

// --validate without --seed: this many seeds, from 0, for an exercise with "vary".
inline constexpr std::uint64_t kValidateSeeds = 100;

// Prints the grade as JSON; 0 when every goal and question passes, 1 when
// one fails, including a changed locked value (then nothing is measured).
Result<int> run_check(const NamedText& exercise, const NamedText& answer, std::optional<std::uint64_t> seed,
                      std::FILE* out);
// The exercise's solution passes, its start fails, each mistake fails the
// goals it names, for the seed given or else every seed checked. Prints a
// one-object JSON summary; an invalid exercise is an Error naming the seed.
Result<bool> run_validate(const NamedText& exercise, std::optional<std::uint64_t> seed, std::FILE* out);
// The variant's starting state document (default seed 0), every default
// written out: what the student starts from, and what `check` compares the
// locked values with.
Result<bool> run_exercise(const NamedText& exercise, std::optional<std::uint64_t> seed, std::FILE* out);

}  // namespace splinelab::cli
