// The page's accessible mirror of the running demo (PhET's parallel DOM idea):
// what a screen reader and a keyboard need, as data made from the same
// declarations as the ImGui panel (points, controls, result tables, keys), and
// the commands the mirror sends back. web/main.cpp exports both; the page
// script (web/site/a11y-mirror.js) turns the data into native HTML elements.
#pragma once

#include <string>

#include "app.hpp"

namespace splinelab::ui {

// {"title", "description", "revision", "dimensions": 2 or 3 (Demo::scene_points),
//  "points": [{"index", "name", "role", "x", "y", "z" (3D only), "value", "selected"}] (a 3D
//            scene's points in its own coordinates, else the handles), "point_count",
//  "controls": [control_json...],
//  "tables": [{"id", "caption", "columns", "rows"}] (the demo's tables and the
//            continuity joints), "keys": [{"key", "label"}],
//  "exercise": App::exercise_json() (ExerciseSession::to_json), or null when none is open}
// Long lists are cut at kMirrorMaxRows entries ("point_count" stays the full count).
std::string accessibility_json(App& app);

// One command from the mirror, as JSON:
//   {"cmd": "select", "index": i}
//   {"cmd": "move", "index": i, "x": number or text, "y": number or text, "z" (3D: required)}
//     (a text may use the hyphen or U+2212 for minus)
//   {"cmd": "nudge", "index": i, "dx": -1..1, "dy": -1..1, "dz" (3D): -1..1, "fine": bool}:
//     steps of 0.1 (fine: 0.01) along x, y and z
//   {"cmd": "add", "x", "y"}   {"cmd": "delete", "index": i}
//   {"cmd": "control", "name": "...", "value": number}
//   {"cmd": "exercise", "action": ..., "id"?, "value"?, "seed"?}: App::exercise_command
//     ("check", "hint", "solution", "reset", "new-variant", "answer", "close")
// Returns "" when it worked, else the message (the app also shows it as its
// notice, and the scene is unchanged).
std::string run_accessibility_command(App& app, const std::string& json);

inline constexpr std::size_t kMirrorMaxRows = 200;

}  // namespace splinelab::ui
