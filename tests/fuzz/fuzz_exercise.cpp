// libFuzzer target: the exercise reader and everything a read exercise goes
// through when a student opens it (docs/exercise-format.md): the variant of
// two seeds, its validation (the solution, the start and every mistake
// graded) and the grading of its start, with the report written out. An
// exercise comes from a link, a file or a host's message, so any bytes may
// arrive. A crash, a sanitizer report, a hang, a refusal without a message,
// or a score outside 0..max is a finding.
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "exercise/grading.hpp"
#include "exercise/scene_support.hpp"
#include "exercise/seeded_random.hpp"

using namespace splinelab::exercise;

namespace {

void require(bool holds) {
    if (!holds) std::abort();
}

void grade_variant(const Exercise& exercise, std::uint64_t seed) {
    auto variant = make_variant(exercise, seed);
    if (!variant) {
        require(!variant.error().empty());
        return;
    }
    auto valid = validate_variant(variant.value());
    require(valid.ok() || !valid.error().empty());
    auto report = grade(variant.value(), variant->start, {});
    if (!report) {
        require(!report.error().empty());
        return;
    }
    require(std::isfinite(report->score) && report->score >= 0.0 && report->score <= report->max_score + 1e-9);
    (void)report_json(report.value()).dump(-1, ' ', false, Json::error_handler_t::replace);
}

}  // namespace

// An exercise may be for any demo: the target grades them all.
extern "C" int LLVMFuzzerInitialize(int*, char***) {
    use_every_scene_support();
    return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string text(reinterpret_cast<const char*>(data), size);
    auto exercise = read_exercise(text);
    if (!exercise) {
        require(!exercise.error().empty());
        return 0;
    }
    // Seed 0 and one that depends on the input, so stepped and continuous
    // variables both take more than one value over a run.
    grade_variant(exercise.value(), 0);
    grade_variant(exercise.value(), (std::uint64_t(size) * 0x9E3779B97F4A7C15ull) & kMaxSeed);
    return 0;
}
