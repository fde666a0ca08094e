// What the demos of Hermite splines (Hermite, Catmull-Rom and the natural
// cubic) share: the built spline with its exact Bezier form, the curve
// drawn segment by segment, and the notice for a configuration that has no
// curve.
#pragma once

#include <array>
#include <functional>
#include <string>
#include <vector>

#include "math/hermite.hpp"
#include "ui/canvas.hpp"

namespace splinelab::ui {

using HermiteSpline2 = HermiteSpline<glm::dvec2>;

// A spline (or why there is none) and each segment's Bezier polygon, which
// sets how densely the segment is sampled.
struct BuiltSpline {
    Result<HermiteSpline2> spline;
    std::vector<std::array<glm::dvec2, 4>> bezier;  // empty without a curve
};
BuiltSpline built_spline(Result<HermiteSpline2> spline);

struct SegmentStyle {
    ImU32 colour;
    float width;  // in unscaled pixels
};
// Every segment of the spline, in `style(i)` (default: the curve colour, 2.5 px).
void draw_spline_segments(Canvas& canvas, const BuiltSpline& built,
                          const std::function<SegmentStyle(std::size_t)>& style = {});

// "N points, M segments" for the panel.
void spline_summary(std::size_t points, const BuiltSpline& built);

// The notice for a spline that could not be built: `coincident` when two
// neighbouring points coincide (by the error's code), else the message in
// the sentence "This configuration has no curve: ..." (`noun` "curve") or
// "... no spline: ..." (`noun` "spline").
std::string no_curve_notice(const Error& error, const std::string& coincident, const char* noun);

// The canvas notice for a curve that could not be built: too few points
// speaks for itself (it says what to do); anything else is put into
// `sentence`, an N_-marked English template with {reason} for the error's
// text ("No Hermite curve: {reason}."), translated here.
std::string build_failure_notice(const Error& error, const char* sentence);

}  // namespace splinelab::ui
