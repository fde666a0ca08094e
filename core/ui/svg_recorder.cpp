#include "svg_recorder.hpp"

#include <cstdio>

#include "math/number_text.hpp"

namespace splinelab::ui {
namespace {

std::string rgb(ImU32 c) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "#%02x%02x%02x", (c >> IM_COL32_R_SHIFT) & 0xFF, (c >> IM_COL32_G_SHIFT) & 0xFF,
                  (c >> IM_COL32_B_SHIFT) & 0xFF);
    return buf;
}

std::string alpha(ImU32 c) { return number_text(double((c >> IM_COL32_A_SHIFT) & 0xFF) / 255.0); }
std::string num(float v) { return number_text(double(v)); }

std::string escape_xml(const std::string& s) {
    std::string out;
    for (char ch : s) {
        switch (ch) {
            case '&': out += "&amp;"; break;
            case '<': out += "&lt;"; break;
            case '>': out += "&gt;"; break;
            case '"': out += "&quot;"; break;
            default: out += ch;
        }
    }
    return out;
}

}  // namespace

std::string SvgRecorder::point_list(const std::vector<ImVec2>& pts) const {
    std::string s;
    char buf[48];
    for (const auto& p : pts) {
        std::snprintf(buf, sizeof buf, "%.2f,%.2f ", double(p.x - origin_.x), double(p.y - origin_.y));
        s += buf;
    }
    return s;
}

void SvgRecorder::polyline(const std::vector<ImVec2>& pts, ImU32 color, float width, bool closed, float dash) {
    if (pts.size() < 2) return;
    body_ += std::string("<") + (closed ? "polygon" : "polyline") + " points=\"" + point_list(pts) +
             "\" fill=\"none\" stroke=\"" + rgb(color) + "\" stroke-opacity=\"" + alpha(color) + "\" stroke-width=\"" +
             num(width) + "\" stroke-linejoin=\"round\" stroke-linecap=\"round\"";
    if (dash > 0) body_ += " stroke-dasharray=\"" + num(dash) + ' ' + num(dash) + '"';
    body_ += "/>\n";
}

void SvgRecorder::polygon_fill(const std::vector<ImVec2>& pts, ImU32 fill) {
    if (pts.size() < 3) return;
    body_ += "<polygon points=\"" + point_list(pts) + "\" fill=\"" + rgb(fill) + "\" fill-opacity=\"" + alpha(fill) +  // i18n: not shown (SVG markup)
             "\" stroke=\"none\"/>\n";
}

void SvgRecorder::circle(ImVec2 c, float r, ImU32 fill, ImU32 stroke, float stroke_width) {
    body_ += "<circle cx=\"" + num(c.x - origin_.x) + "\" cy=\"" + num(c.y - origin_.y) + "\" r=\"" + num(r) +  // i18n: not shown (SVG markup)
             "\" fill=\"" + rgb(fill) + "\" fill-opacity=\"" + alpha(fill) + "\" stroke=\"" + rgb(stroke) +
             "\" stroke-width=\"" + num(stroke_width) + "\"/>\n";
}

void SvgRecorder::line(ImVec2 a, ImVec2 b, ImU32 color, float width) { polyline({a, b}, color, width, false); }

void SvgRecorder::triangle(ImVec2 a, ImVec2 b, ImVec2 c, ImU32 fill) { polygon_fill({a, b, c}, fill); }

void SvgRecorder::text(ImVec2 top_left, float font_size, ImU32 color, const std::string& text) {
    body_ += "<text x=\"" + num(top_left.x - origin_.x) + "\" y=\"" + num(top_left.y - origin_.y + font_size * 0.8f) +
             "\" font-family=\"DejaVu Sans, sans-serif\" font-size=\"" + num(font_size) + "\" fill=\"" + rgb(color) +  // i18n: not shown (SVG markup)
             "\">" + escape_xml(text) + "</text>\n";
}

std::string SvgRecorder::finish() const {
    return "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" +  // i18n: not shown (SVG markup)
           num(size_.x) + "\" height=\"" + num(size_.y) + "\" viewBox=\"0 0 " + num(size_.x) + ' ' + num(size_.y) +
           "\">\n" + body_ + "</svg>\n";
}

}  // namespace splinelab::ui
