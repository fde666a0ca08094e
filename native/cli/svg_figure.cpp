#include "svg_figure.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "math/bounds.hpp"

namespace splinelab::cli {
namespace {

// Scene -> viewBox: uniform scale (no distortion), centred, y flipped.
struct Fit {
    double scale = 1.0;
    glm::dvec2 scene_center{0.0};
    glm::dvec2 view_center{0.0};
    glm::dvec2 operator()(const glm::dvec2& p) const {
        const glm::dvec2 d = (p - scene_center) * scale;
        return {view_center.x + d.x, view_center.y - d.y};
    }
};

Fit fit_to_view(const Bounds<glm::dvec2>& b, double width, double height, double margin) {
    const glm::dvec2 size = b.max - b.min;
    const double avail_w = std::max(width - 2 * margin, 1.0), avail_h = std::max(height - 2 * margin, 1.0);
    // A degenerate extent (a vertical or horizontal line, a single point)
    // does not constrain the scale.
    double scale = std::numeric_limits<double>::infinity();
    if (size.x > 0) scale = std::min(scale, avail_w / size.x);
    if (size.y > 0) scale = std::min(scale, avail_h / size.y);
    if (!std::isfinite(scale)) scale = 1.0;
    return {scale, 0.5 * (b.min + b.max), {0.5 * width, 0.5 * height}};
}

// Shortest fixed-point text with 2 decimals: "12.5", "-3", "0.25".
std::string number(double v) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.2f", std::abs(v) < 0.005 ? 0.0 : v);
    std::string s = buf;
    while (!s.empty() && s.back() == '0') s.pop_back();
    if (!s.empty() && s.back() == '.') s.pop_back();
    return s;
}

// "x,y x,y ...", written point by point: point(i) for i < count.
template <class Point>
void write_points(std::FILE* out, std::size_t count, Point&& point, const Fit& fit) {
    for (std::size_t i = 0; i < count; ++i) {
        const glm::dvec2 q = fit(point(i));
        std::fputs(((i ? " " : "") + number(q.x) + "," + number(q.y)).c_str(), out);
    }
}

std::string escaped(const std::string& text) {
    std::string out;
    for (char c : text) {
        switch (c) {
            case '&': out += "&amp;"; break;
            case '<': out += "&lt;"; break;
            case '>': out += "&gt;"; break;
            case '"': out += "&quot;"; break;
            default: out += c;
        }
    }
    return out;
}

constexpr const char* kCurveColor = "#1f5fbf";
constexpr const char* kPolygonColor = "#7a7a7a";

}  // namespace

void write_svg(const SvgFigure& f, std::FILE* out) {
    // The bounds of the curve and the polygon together.
    Bounds<glm::dvec2> framed{f.curve.point(0), f.curve.point(0)};
    const auto frame = [&framed](const glm::dvec2& p) {
        framed.min = glm::min(framed.min, p);
        framed.max = glm::max(framed.max, p);
    };
    for (std::size_t i = 1; i < f.curve.count; ++i) frame(f.curve.point(i));
    for (const auto& p : f.polygon) frame(p);
    const double margin = 0.06 * std::min(f.width, f.height) + 4.0;
    const Fit fit = fit_to_view(framed, f.width, f.height, margin);
    const auto put = [out](const std::string& text) { std::fputs(text.c_str(), out); };

    put("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
    put("<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + number(f.width) + "\" height=\"" + number(f.height) +
        "\" viewBox=\"0 0 " + number(f.width) + " " + number(f.height) + "\">\n");
    if (!f.title.empty()) put("  <title>" + escaped(f.title) + "</title>\n");
    if (!f.polygon.empty()) {
        put(std::string("  <") + (f.polygon_closed ? "polygon" : "polyline") + " class=\"control-polygon\" fill=\"none\" stroke=\"" +
            kPolygonColor + "\" stroke-width=\"1.25\" stroke-dasharray=\"6 4\" stroke-linejoin=\"round\" points=\"");
        write_points(out, f.polygon.size(), [&f](std::size_t i) { return f.polygon[i]; }, fit);
        put("\"/>\n");
    }
    put(std::string("  <") + (f.curve_closed ? "polygon" : "polyline") + " class=\"curve\" fill=\"none\" stroke=\"" + kCurveColor +
        "\" stroke-width=\"2.5\" stroke-linejoin=\"round\" stroke-linecap=\"round\" points=\"");
    write_points(out, f.curve.count, f.curve.point, fit);
    put("\"/>\n");
    if (!f.polygon.empty()) {
        put("  <g class=\"control-points\" fill=\"#ffffff\" stroke=\"#404040\" stroke-width=\"1.5\">\n");
        for (const auto& p : f.polygon) {
            const glm::dvec2 q = fit(p);
            put("    <circle cx=\"" + number(q.x) + "\" cy=\"" + number(q.y) + "\" r=\"4\"/>\n");
        }
        put("  </g>\n");
    }
    put("</svg>\n");
}

}  // namespace splinelab::cli
