// The knot editor widget and what shares its parameter axis: the knot line
// with draggable, stackable knots and its keyboard edits (select, move in
// steps, change the multiplicity, set a value), the basis functions plotted
// over the same window, and the basis values at u and the knot vector as
// result tables, which are the widget's accessible equivalent. It edits a
// plain knot vector; a demo binds it to its scene (demos/bspline_common.hpp).
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "math/knots.hpp"
#include "math/result.hpp"
#include "point_editor.hpp"
#include "result_table.hpp"
#include "theme.hpp"

namespace splinelab::ui {

// [SECTION] knot vectors

// Whether `knots` can be a scene's custom knots, with the message loading
// them from a state document would give: within the parameter bound,
// distinct neighbours at least kMinParameterGap apart, a valid vector.
Result<void> check_knots(const std::vector<double>& knots, int degree, std::size_t control_count);

// The parameter window the basis plot and the knot line show: every knot for
// small curves, about 32 spans around u for long ones.
struct KnotWindow {
    double x0 = 0.0, x1 = 1.0;
};
KnotWindow knot_window(const KnotVector& knots, double u);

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

}  // namespace splinelab::ui
