// The vocabulary of checks (docs/exercise-format.md, "The kinds of check"
// and "Questions"): each measures one property of a scene with the math that
// draws the demo, and says in words what is off.
#pragma once

#include <string>
#include <vector>

#include "math/result.hpp"
#include "scene_model.hpp"
#include "state/json_fields.hpp"

namespace splinelab::exercise {

struct CheckResult {
    bool pass = false;
    double measured = 0.0;      // the number the check compared
    std::string measured_text;  // it in words, with its unit: "12.0°", "0.031"
    // What holds or what is off, in whole sentences: "The tangents at joint 1
    // differ in direction by 12°. G1 needs them parallel."
    std::string feedback;
};

// `check`: {"check": kind, ...fields} with plain numbers. An error names the
// field ("joint") when the check is malformed or does not fit the scene's demo.
Result<CheckResult> run_check(const state::Json& check, const SceneModel& scene);

// A question's computed answer: {"measure": kind, ...fields} -> a number, a
// string ("C1") or an array (active points).
Result<state::Json> run_measure(const state::Json& measure, const SceneModel& scene);

// A label for a goal without one: "Joint 1 is at least G1".
std::string default_label(const state::Json& check);

// The kinds, for the docs test and the fuzz dictionary.
const std::vector<std::string>& check_kinds();
const std::vector<std::string>& measure_kinds();

}  // namespace splinelab::exercise
