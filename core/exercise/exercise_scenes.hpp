// The reader's last step: the exercise's scenes and checks must fit its
// demo. With every variable at its `min`, the start is read as a state
// document of the demo, every goal's check and every question's measure runs
// on it, and the solution and each mistake are read over it. A check that
// does not fit is refused when the exercise is read, not when a student
// presses Check.
#pragma once

#include "exercise.hpp"

namespace splinelab::exercise {

Result<void> check_scenes(const Exercise& exercise);

}  // namespace splinelab::exercise
