// A small plot of several functions of one parameter, drawn with ImDrawList
// inside the current ImGui window: basis functions, cardinal functions,
// speed or curvature over the parameter. A marker at the current parameter
// shows each function's value there.
#pragma once

#include <functional>
#include <string>

#include <imgui.h>

#include "theme.hpp"

namespace splinelab::ui {

struct PlotSpec {
    std::string title;
    double x_min = 0.0, x_max = 1.0;
    double y_min = 0.0, y_max = 1.0;
    int function_count = 0;
    int samples = 160;
    double marker = -1.0;        // x of the marker; outside [x_min, x_max] = none
    bool show_marker_values = true;
    int highlight = -1;          // function drawn thicker
};

// A panel-wide rectangle of `height` px reserved at the cursor, filled with
// the theme's background (and outlined in its axis colour when `outline`).
struct PlotArea {
    ImVec2 p0, p1;  // upper left, lower right, in screen pixels
    float width, height;
    ImDrawList* draw_list;
};
PlotArea reserve_plot_area(float height, const Theme& theme, bool outline);

// value(i, x) gives function i at x. Height in pixels (already scaled).
void function_plot(const PlotSpec& spec, const std::function<double(int, double)>& value, const Theme& theme,
                   float ui_scale, float height);

}  // namespace splinelab::ui
