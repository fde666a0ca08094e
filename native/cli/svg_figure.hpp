// A standalone SVG figure of a curve for slides: the curve as one polyline,
// optionally the control polygon (dashed) and its points, fitted into the
// viewBox with a margin, with y pointing up as in the lecture's plots.
// Written to the file element by element: the figure's text is never held
// whole (a polygon of 10^6 points is tens of MB of SVG).
#pragma once

#include <cstdio>
#include <functional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

namespace splinelab::cli {

// Points made on demand: point(i) for i < count. A figure reads its curve
// twice (for the frame, then for the text), so that a curve of 10^6 pieces
// is never held as its millions of samples.
struct PointSequence {
    std::size_t count = 0;
    std::function<glm::dvec2(std::size_t)> point;
};

struct SvgFigure {
    double width = 800;   // pixels, also the viewBox size
    double height = 600;
    PointSequence curve;  // sampled curve, in scene coordinates
    bool curve_closed = false;
    std::vector<glm::dvec2> polygon;  // control points; empty: not drawn
    bool polygon_closed = false;
    std::string title;  // <title>, for accessibility and file browsers
};

// Precondition: the curve has a point.
void write_svg(const SvgFigure& figure, std::FILE* out);

}  // namespace splinelab::cli
