// A standalone SVG figure of a curve for slides: the curve as one polyline,
// optionally the control polygon (dashed) and its points, fitted into the
// viewBox with a margin, with y pointing up as in the lecture's plots.
// Written to the file element by element: the figure's text is never held
// whole (a polygon of 10^6 points is tens of MB of SVG).
#pragma once

#include <cstdio>
#include <string>
#include <vector>

#include <glm/glm.hpp>

namespace splinelab::cli {

struct SvgFigure {
    double width = 800;   // pixels, also the viewBox size
    double height = 600;
    std::vector<glm::dvec2> curve;  // sampled curve, in scene coordinates
    bool curve_closed = false;
    std::vector<glm::dvec2> polygon;  // control points; empty: not drawn
    bool polygon_closed = false;
    std::string title;  // <title>, for accessibility and file browsers
};

// Precondition: curve is not empty.
void write_svg(const SvgFigure& figure, std::FILE* out);

}  // namespace splinelab::cli
