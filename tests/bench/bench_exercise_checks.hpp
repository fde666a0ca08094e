// [SECTION] 6: grading an exercise, as the Check button and `splinelab check`
// do on every press (and the panel's live ticks on every edit): the locks,
// the scene read through core/state, every goal's check. Lecture-size
// scenes; the budget is 1 ms natively per full check.
#pragma once

#include <string>
#include <vector>

#include "bench_harness.hpp"
#include "exercise/exercise.hpp"
#include "exercise/grading.hpp"
#include "exercise/variant.hpp"

namespace splinelab::bench {

struct GradedScene {
    const char* id;
    const char* title;
    const char* exercise;  // the document; its solution is what is graded
};

inline const std::vector<GradedScene>& graded_scenes() {
    static const std::vector<GradedScene> scenes = {
        {"bezier-3-goals", "6 grade bezier, 4 points, 3 goals", R"({
            "format": "splinelab-exercise", "version": 1, "id": "bench-bezier", "demo": "bezier",
            "title": "Bench", "prompt": "Bench",
            "start": {"points": [[0, 0], [2, -1], [4, 1], [6, 0]]}, "editable": ["points[1]"],
            "goals": [
              {"id": "tangent", "check": "tangent", "u": 0, "equals": [3, 6], "tolerance": 0.15},
              {"id": "point", "check": "point_at", "u": 0.5, "target": [2.625, 1.125], "tolerance": 0.05},
              {"id": "through", "check": "passes_through", "target": [4, 0.9], "tolerance": 0.5}],
            "solution": {"points": [[0, 0], [1, 2], [4, 1], [6, 0]]}})"},
        {"bspline-10-5-goals", "6 grade bspline, 10 points, 5 goals", R"({
            "format": "splinelab-exercise", "version": 1, "id": "bench-bspline", "demo": "bspline",
            "title": "Bench", "prompt": "Bench",
            "start": {"degree": 3, "knots": [0, 0, 0, 0, 1, 2, 3, 4, 5, 6, 7, 7, 7, 7],
                      "points": [[0, 0], [1, 2], [2, -1], [3, 2], [4, 0], [5, 2], [6, -1], [7, 2], [8, 0], [9, 1]]},
            "editable": ["knots"],
            "goals": [
              {"id": "c1", "check": "continuity", "joint": "all", "at_least": "C1"},
              {"id": "clamped", "check": "knots", "property": "clamped"},
              {"id": "double", "check": "knots", "property": "multiplicity", "knot": 3, "equals": 2},
              {"id": "box", "check": "inside", "min": [-1, -2], "max": [10, 3]},
              {"id": "loops", "check": "no_self_loop"}],
            "solution": {"knots": [0, 0, 0, 0, 1, 2, 3, 3, 4, 5, 6, 6, 6, 6]}})"},
        {"skinning-area", "6 grade skinning, area over the clip", R"({
            "format": "splinelab-exercise", "version": 1, "id": "bench-skinning", "demo": "skinning",
            "title": "Bench", "prompt": "Bench",
            "start": {"lengths": [3, 3], "method": "linear",
                      "keys": [{"time": 0, "angles": [0, 0]}, {"time": 2, "angles": [0, 120]}, {"time": 4, "angles": [0, 0]}]},
            "editable": ["method"],
            "goals": [{"id": "area", "check": "area_kept", "share": 0.9}],
            "solution": {"method": "dual-quaternion"}})"},
        {"camera-up", "6 grade camera-path, up vector", R"({
            "format": "splinelab-exercise", "version": 1, "id": "bench-camera", "demo": "camera-path",
            "title": "Bench", "prompt": "Bench",
            "start": {"points": [[-5, -2, 0.5], [-3, -2, 0.5], [-1, -2, 0.5], [1, 0, 1], [3, 2, 0.5], [5, 0, 0.5]],
                      "orientation": "frenet"},
            "editable": ["orientation"],
            "goals": [{"id": "up", "check": "camera_up", "max_step": 20}],
            "solution": {"orientation": "rotation-minimizing"}})"},
    };
    return scenes;
}

// One grading of the solution document per repetition; the checksum is the score.
template <class Run>
void bench_exercise_grading(int reps, Run&& run) {
    for (const GradedScene& scene : graded_scenes()) {
        auto exercise = exercise::read_exercise(scene.exercise);
        if (!exercise) {
            std::fprintf(stderr, "bench: %s: %s\n", scene.id, exercise.error().c_str());
            std::exit(1);
        }
        auto variant = exercise::make_variant(exercise.value(), 0);
        if (!variant) {
            std::fprintf(stderr, "bench: %s: %s\n", scene.id, variant.error().c_str());
            std::exit(1);
        }
        double score = 0.0;
        CaseResult r{std::string("exercise_grade/") + scene.id, scene.title, 1, {}, 0.0, {"best_ms", 1.0, false}};
        r.timing = measure(reps * 4, [] {}, [&] {
            const auto report = exercise::grade(variant.value(), variant->solution, {});
            if (!report) {
                std::fprintf(stderr, "bench: %s: %s\n", scene.id, report.error().c_str());
                std::exit(1);
            }
            score = report->score;
        });
        r.checksum = score;
        run(std::move(r));
    }
}

}  // namespace splinelab::bench
