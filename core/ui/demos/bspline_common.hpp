// The scene edits, state checks and parameter sweep the B-spline and NURBS
// demos share: degree and knot-mode changes that keep custom knots valid,
// the multiplicity buttons, a timed canvas notice, and the u slider.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "bspline_knot_editor.hpp"
#include "state/curve_scene.hpp"
#include "ui/canvas.hpp"

namespace splinelab::ui {

using KnotScene = state::BSplineScene<glm::dvec2>;

// [SECTION] scene edits (each returns the notice to show, or "")

// Custom knots follow a change of the point count or degree (n + p + 1
// knots); when they cannot, the curve falls back to open-uniform knots.
std::string refit_custom_knots(KnotScene& scene, int old_degree);

// Sets the degree (clamped to 1..max_degree) and refits custom knots.
std::string set_scene_degree(KnotScene& scene, int p, int max_degree);

// Switches the knot mode; Custom starts from the knots in use.
std::string set_scene_knot_mode(KnotScene& scene, state::KnotMode mode);

// "Raise multiplicity" / "Lower" for the knot selected in `editor`: nullopt
// when neither was pressed, "" when `knots` changed, otherwise why not.
std::optional<std::string> multiplicity_buttons(KnotEditor& editor, std::vector<double>& knots, int degree,
                                                std::size_t control_count);

// [SECTION] state checks (each returns the error, or "")

std::string check_demo_degree(const KnotScene& scene, int max_degree);
std::string check_custom_knots(const KnotScene& scene);

// The message for an open curve with fewer than p + 1 points.
std::string too_few_points_message(int degree, std::size_t n);

// [SECTION] canvas

// A message over the canvas that fades after a few seconds.
class TimedNotice {
public:
    void show(std::string text) {  // "" keeps the current notice
        if (text.empty()) return;
        text_ = std::move(text);
        time_left_ = 5.0;
    }
    void advance(double dt) { time_left_ -= dt; }
    void draw(Canvas& canvas) const {
        if (time_left_ > 0 && !text_.empty()) canvas.notice(text_);
    }

private:
    std::string text_;
    double time_left_ = 0.0;
};

// The point C(u), labelled with u.
void draw_point_at_u(Canvas& canvas, glm::dvec2 c, double u);

// [SECTION] parameter sweep

// A position t in 0..1 along the domain [a, b], with a u slider and Play.
struct ParameterSweep {
    double t = 0.0;
    bool playing = false;

    void advance(double dt) {
        if (!playing) return;
        t += dt * 0.08;
        if (t > 1.0) t -= 1.0;
    }
    double u(double a, double b) const;
    void controls(double a, double b);  // the slider, then Play/Pause on the same line
};

}  // namespace splinelab::ui
