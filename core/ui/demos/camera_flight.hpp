// The camera-path demo's flight shown: the rules' names, the panel's plot of
// their turn rates and the table of their measurements, and what the camera
// does at u in words.
#pragma once

#include <string>
#include <vector>

#include "i18n/translate.hpp"
#include "state/scenes/camera_flight.hpp"
#include "ui/canvas.hpp"
#include "ui/result_table.hpp"

namespace splinelab::ui::camera {

// English, marked for the catalogs: the orientation choice shows them
// translated, and computed text calls i18n::tr on them.
inline const char* const kModeNames[kOrientationModeCount] = {N_("Frenet"), N_("Rotation-minimizing"), N_("Slerp keys"),
                                                              N_("Squad keys"), N_("Euler angles")};

// The flight and its measurements are values of the scene (state/scenes/camera_flight.hpp).
using state::camera::Flight;
using state::camera::kMeasureSteps;
using state::camera::ModeStats;

// The "rules" table: each rule over the whole flight, in degrees.
ResultTable rules_table(const Flight& flight);
// The turn rate of every rule along the path, the current rule thicker, u marked.
void plot_turn_rates(const Flight& flight, double u, OrientationMode current, const Canvas& canvas);

// What the camera does at u, in words: the rule, where it looks, and why a
// rule misbehaves there (no Frenet frame, gimbal lock).
std::string describe_flight(const Flight& flight, const state::CameraPathScene& scene, double u);

}  // namespace splinelab::ui::camera
