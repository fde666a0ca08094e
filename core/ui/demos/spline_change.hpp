// Locality made visible: the spline as it was when a drag started, and per
// segment how far the drag has moved it. A local scheme changes a few
// segments; a global one (the natural cubic) changes them all, most near the
// point and a little far away.
#pragma once

#include <vector>

#include "math/hermite.hpp"
#include "ui/demos/interpolating_spline.hpp"

namespace splinelab::ui {

class SplineChange {
public:
    // Samples `spline` as the reference the change is measured from.
    void take_baseline(const HermiteSpline<glm::dvec2>& spline);
    // Per segment, the largest distance between its samples now and at the
    // baseline, mapped to [0, 1] on a log scale (1 = the most changed
    // segment, 0 = unchanged or a ten-thousandth of that). `points` give
    // the figure's size, `pixel` is one pixel in world units.
    void measure(const HermiteSpline<glm::dvec2>& spline, const std::vector<glm::dvec2>& points, double pixel);
    void clear();

    bool has_baseline() const { return !baseline_.empty(); }
    const std::vector<std::vector<glm::dvec2>>& baseline() const { return baseline_; }
    // Empty before a measure.
    const std::vector<float>& change() const { return change_; }
    int changed() const { return changed_; }                  // by more than rounding
    int visibly_changed() const { return visibly_changed_; }  // by more than a pixel

private:
    std::vector<std::vector<glm::dvec2>> baseline_;
    std::vector<float> change_;
    int changed_ = 0;
    int visibly_changed_ = 0;
};

// The spline with each segment shaded and widened by its change, the
// baseline faintly while `dragging`, and "k of n segments changed" in the
// canvas corner; plain when nothing was measured.
// For the panel: how many segments the current or last drag changed.
void change_summary(const SplineChange& change, bool dragging);

void draw_spline_change(Canvas& canvas, const BuiltSpline& built, const SplineChange& change, bool dragging);

}  // namespace splinelab::ui
