// The exercise's section of the side panel (and of the embed's Controls
// window): the title and prompt, the goals with their ticks, the questions,
// the buttons and the result of the last check. Every text wraps at the
// panel's edge, so nothing is cut in lecture mode at 2x or 3x.
#pragma once

#include <optional>

#include "exercise_session.hpp"
#include "theme.hpp"

namespace splinelab::ui {

// Keys of the exercise while one is open (checked against every demo's keys
// by tests/ui/test_exercise_keys_ui.cpp).
inline constexpr char kCheckKey = '!';
inline constexpr char kHintKey = '#';

// Draws the section for `session`; what the student pressed or typed, as a
// command for App::exercise_command ({"action": "check"}, {"action":
// "answer", "id", "value"}...), or nothing.
std::optional<state::Json> exercise_panel(const ExerciseSession& session, const Theme& theme);

}  // namespace splinelab::ui
