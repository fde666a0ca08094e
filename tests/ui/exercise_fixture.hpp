// A small exercise written for the UI tests, and helpers to drive it: the
// tangent at the start of a cubic Bezier curve is 3(P1 - P0), so with
// P0 = (0, 0) the goal p'(0) = (3, 6) is met by P1 = (1, 2) and nothing else.
#pragma once

#include <string>

#include <glm/glm.hpp>

#include "state/json_fields.hpp"
#include "ui_harness.hpp"

namespace splinelab::test {

inline state::Json tangent_exercise() {
    return state::Json::parse(R"json({
      "format": "splinelab-exercise", "version": 1, "id": "ui-test-tangent", "demo": "bezier",
      "title": "The tangent at the start",
      "prompt": "Move $P_1$ so that $p'(0) = (3, 6)$: the tangent is $3(P_1 - P_0)$.",
      "start": {"points": [[0, 0], [2, -1], [4, 1], [6, 0]]},
      "editable": ["points[1]"],
      "goals": [{"id": "tangent", "label": "p′(0) = (3, 6)", "check": "tangent", "u": 0,
                 "equals": [3, 6], "tolerance": 0.15, "points": 2,
                 "fail": "Put P₁ a third of the tangent away from P₀."}],
      "hints": [{"after": 1, "text": "Divide the tangent by 3."},
                {"after": 2, "text": "P₁ = (1, 2)."}],
      "solution": {"points": [[0, 0], [1, 2], [4, 1], [6, 0]]},
      "show_solution_after": 2,
      "attempts": 3,
      "live": true
    })json");
}

// The same exercise with changed fields (e.g. no solution shown, no limit).
inline std::string tangent_exercise_with(const state::Json& changes) {
    state::Json e = tangent_exercise();
    for (const auto& [key, value] : changes.items()) {
        if (value.is_null()) e.erase(key);
        else e[key] = value;
    }
    return e.dump();
}

// Where a world point is on the screen, from two handles whose world
// positions are known (the view is uniform, y up).
inline glm::dvec2 screen_of(UiHarness& ui, glm::dvec2 world) {
    const auto h = ui.handles();
    const state::Json s = ui.state();
    const glm::dvec2 w0 = point(s, 0), w3 = point(s, 3);
    const double ppu = (h[3].x - h[0].x) / (w3.x - w0.x);
    return h[0] + glm::dvec2(world.x - w0.x, -(world.y - w0.y)) * ppu;
}

inline state::Json exercise_of(UiHarness& ui) { return state::Json::parse(ui.app().exercise_json()); }

// Runs an exercise command and a frame; "" when it worked.
inline std::string command(UiHarness& ui, const state::Json& c) {
    const std::string error = ui.app().exercise_command(c.dump()).error();
    ui.frames(1);
    return error;
}

}  // namespace splinelab::test
