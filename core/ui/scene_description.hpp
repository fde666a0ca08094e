// Interactive description, the demo's own idea, for every demo that does not
// say it itself (Demo::describe_scene): a few sentences computed from the
// state document the demo saves, read back through core/state (so they say
// what the CLI would say of the same scene), and from the math built from
// it: the degree and knots of a B-spline, the tension and knot spacing of a
// cardinal spline, a subdivision's point counts, the particle's speed. Only
// the Demo interface is used, so no demo file carries description code.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "demo.hpp"

namespace splinelab::ui {

// The sentences for a demo registered as `demo_id`; "" for an id without a
// describer, or a scene the math cannot build (the canvas then explains).
std::string family_description(const std::string& demo_id, const Demo& demo, const Overlays& overlays);

// [SECTION] the describers, one per state format (curve_description.cpp for
// the curve families, scene_description.cpp for the others). Each returns ""
// when the demo's saved fields do not read as its format.
std::string describe_curve_family(const std::string& demo_id, const Demo& demo);
// A demo with a state format of its own registers its describer from its
// file, so only its page module carries it (and the math it reads).
using SceneDescriber = std::string (*)(const Demo&);
struct DescriberRegistration {
    DescriberRegistration(const char* demo_id, SceneDescriber describe);
};
std::string describe_animation(const Demo& demo);
std::string describe_compare(const Demo& demo);
std::string describe_forward_differencing(const Demo& demo);
std::string describe_surface(const Demo& demo);

// [SECTION] wording shared by the describers
// "Cubic" for 3, "degree 8" beyond the named ones (lower case: "quadratic").
std::string degree_word(int degree);
// "C2", "C1", "C0", "C−1 (a break)" for a B-spline's continuity p − k at a
// knot of multiplicity k.
std::string knot_continuity(int degree, int multiplicity);
// The parameter value of the demo's t/u control, if it declares one.
bool parameter_value(const Demo& demo, double* value);

}  // namespace splinelab::ui
