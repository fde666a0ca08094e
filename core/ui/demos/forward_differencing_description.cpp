// The forward-differencing demo's scene in words: the cubic, the step count and the error of the walk.
// In the demo parts, not the shell: only the page module of its demo links
// it (with the math it reads), through the demo's DescriberRegistration.

#include "i18n/translate.hpp"
#include "math/number_text.hpp"
#include "state/curve_scene.hpp"
#include "state/scenes/forward_differencing.hpp"
#include "ui/description.hpp"
#include "ui/scene_description.hpp"

namespace splinelab::ui {

using i18n::format;
using i18n::trn;

std::string describe_forward_differencing(const Demo& demo) {
    const auto s = state::read_forward_differencing(demo.save());
    if (!s) return {};
    const auto cubic = CubicPowerBasis<glm::dvec2>::from_bezier(s->points);
    auto created = PrecisionForwardDifferencer::create(cubic, std::size_t(s->steps), s->precision);
    if (!created) return {};
    PrecisionForwardDifferencer walk = std::move(created).value();
    while (walk.step_index() < std::size_t(s->step) && !walk.done()) walk.step();
    const bool single = s->precision == Precision::Float;
    const double t = walk.t();
    const glm::dvec2 direct = evaluate_horner(cubic, t, s->precision);
    const double error = glm::length(walk.point() - direct);
    const std::size_t steps = std::size_t(s->steps), additions = 3 * walk.step_index();
    // TRANSLATORS: N is the number of steps and h the step 1/N.
    const char* first = single ? trn("Forward differencing of one cubic Bezier segment in N = {steps} step (h = {h}), "
                                     "adding in single precision.",
                                     "Forward differencing of one cubic Bezier segment in N = {steps} steps (h = {h}), "
                                     "adding in single precision.",
                                     steps)
                               : trn("Forward differencing of one cubic Bezier segment in N = {steps} step (h = {h}), "
                                     "adding in double precision.",
                                     "Forward differencing of one cubic Bezier segment in N = {steps} steps (h = {h}), "
                                     "adding in double precision.",
                                     steps);
    // TRANSLATORS: {count} is the number of additions so far, {walk} and {direct} are points.
    const char* second = trn("Step {step} of {steps}, t = {t}: after {count} addition the walk is at {walk}; "
                             "direct evaluation gives {direct}, an error of {error}.",
                             "Step {step} of {steps}, t = {t}: after {count} additions the walk is at {walk}; "
                             "direct evaluation gives {direct}, an error of {error}.",
                             additions);
    return format(first, {{"steps", steps}, {"h", number_text(1.0 / s->steps)}}) + " " +
           format(second, {{"step", walk.step_index()},
                           {"steps", steps},
                           {"t", spoken_number(t)},
                           {"count", additions},
                           {"walk", spoken_point(walk.point())},
                           {"direct", spoken_point(direct)},
                           {"error", number_text(error)}});
}

}  // namespace splinelab::ui
