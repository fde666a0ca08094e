// Side-panel widgets and canvas helpers shared by the B-spline and NURBS
// demos: the knot editor (a knot line with draggable, stackable knots), the
// basis-function plot drawn on the same parameter axis, knot vectors for the
// three knot modes, and span-by-span screen-adaptive sampling.
#pragma once

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "math/knots.hpp"
#include "state/curve_scene.hpp"
#include "ui/canvas.hpp"
#include "ui/point_editor.hpp"
#include "ui/result_table.hpp"

namespace splinelab::ui {

// [SECTION] knot vectors

// The knots the scene's mode gives for its points (closed: the periodic
// uniform knots of the wrapped points), or the reason there are none.
Result<KnotVector> scene_knots(const state::BSplineScene<glm::dvec2>& scene);

// Whether `knots` can be the scene's custom knots, with the message loading
// them from a state document would give: within the parameter bound,
// distinct neighbours at least kMinParameterGap apart, a valid vector.
Result<void> check_knots(const std::vector<double>& knots, int degree, std::size_t control_count);

// Boehm insertion of u: one more control point (and weight), the same curve.
// A NURBS scene inserts in homogeneous coordinates (w P, w), where it is a
// plain B-spline. The result has custom knots; closed scenes are refused.
Result<state::BSplineScene<glm::dvec2>> insert_scene_knot(const state::BSplineScene<glm::dvec2>& scene, double u);

// Knots for n points of degree p that keep what they can of `old` (a valid
// vector of degree old_p): the same domain, the interior knots (multiplicity
// capped at p), clamped ends; interior knots are added in the middle of the
// longest span or removed from the densest place until the count fits.
// Empty when n < p + 1.
std::vector<double> adapt_custom_knots(const std::vector<double>& old, int old_p, int p, std::size_t n);

// The parameter window the basis plot and the knot line show: every knot for
// small curves, about 32 spans around u for long ones.
struct KnotWindow {
    double x0 = 0.0, x1 = 1.0;
};
KnotWindow knot_window(const KnotVector& knots, double u);

// "P0", "P1", ...; a point drawn on top of an earlier one (within 3 pixels of
// its predecessor or of P0, as where a closed-looking curve ends) is named
// with it, "P0 = P8", and gets "" itself, so labels never overprint.
std::vector<std::string> point_names(const View2D& view, const std::vector<glm::dvec2>& points);

// A point's label to its upper right, or lower left near the canvas's right
// edge so it stays readable. radius_px: the drawn point's radius.
void point_label(Canvas& canvas, glm::dvec2 at, const std::string& text, ImU32 color, float radius_px);

// [SECTION] basis plot

struct BasisPlotSpec {
    std::string title;
    const KnotVector* knots = nullptr;
    KnotWindow window;
    double u = 0.0;
    int hovered = -1;                     // control point whose function is drawn thickest
    std::size_t wrap = 0;                 // closed curves: function i belongs to point i % wrap
    const std::vector<double>* weights = nullptr;  // set: rational basis R_i (drawn on the domain only)
};

// All N_(i,p) (or R_(i,p)) visible in the window, the p+1 non-zero ones at u
// drawn bold, the others faded.
void basis_plot(const BasisPlotSpec& spec, const Theme& theme, float ui_scale, float height);

// The values of the p+1 non-zero functions at u (rational with `weights`;
// closed curves: function i named after point i % wrap).
ResultTable basis_table(const KnotVector& knots, double u, const std::vector<double>* weights, std::size_t wrap);
// The knots in `window`: the knot editor's accessible equivalent.
ResultTable knot_table(const KnotVector& knots, const KnotWindow& window, int selected);

// [SECTION] knot editor

class KnotEditor {
public:
    // Draws the knot line (same x axis as basis_plot with the same window) and
    // lets the user drag knots; a knot stays between its neighbours and the
    // vector stays valid. Returns true when `knots` changed.
    bool update(std::vector<double>& knots, int degree, std::size_t control_count, double u,
                const KnotWindow& window, bool editable, const Theme& theme, float ui_scale);

    int selected() const { return selected_; }
    void select(int index) { selected_ = index; editor_.select(index); }

    // Count-preserving multiplicity changes of the selected knot's value:
    // raising pulls the nearest other knot onto it, lowering moves one copy
    // halfway to the next distinct knot. Return "" or why not.
    std::string raise_multiplicity(std::vector<double>& knots, int degree, std::size_t control_count);
    std::string lower_multiplicity(std::vector<double>& knots, int degree, std::size_t control_count);
    // Moves the selected knot by delta, never past nor onto its neighbour (a
    // stacked copy peels off as in a drag, and becomes the selection): "" or why not.
    std::string nudge(std::vector<double>& knots, double delta, int degree, std::size_t control_count);
    // Gives the selected knot the value v (check_knots decides): "" or why not.
    std::string set_value(std::vector<double>& knots, double v, int degree, std::size_t control_count);

private:
    PointEditor editor_;
    View2D view_;
    int selected_ = -1;
    int drag_target_ = -1;  // the knot a drag moves (peeled off its stack)
};

// [SECTION] sampling

struct SpanSamples {
    std::size_t span;    // knot span index i (t_i <= u < t_(i+1))
    std::size_t piece;   // index among the non-empty spans of the domain
    std::vector<glm::dvec2> points;
};

// Samples span by span: a span whose p+1 control points are all off screen is
// skipped (the span lies in their convex hull), the others get samples in
// proportion to their control polygon's length on screen. `eval` must be O(1)
// or O(log n) (PiecewisePolynomial), never O(n).
std::vector<SpanSamples> sample_spans(const View2D& view, const KnotVector& knots,
                                      const std::vector<glm::dvec2>& control,
                                      const std::function<glm::dvec2(double)>& eval);

// Draws the samples as few polylines (contiguous spans joined).
void draw_span_samples(Canvas& canvas, const std::vector<SpanSamples>& spans, ImU32 color, float thickness);

}  // namespace splinelab::ui
