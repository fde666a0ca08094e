#include "canvas.hpp"

#include <cmath>

#include "math/bounds.hpp"

namespace splinelab::ui {

glm::dvec2 Canvas::mouse_world() const {
    const ImVec2 m = ImGui::GetIO().MousePos;
    return view_.to_world({m.x, m.y});
}

ImVec2 Canvas::screen(glm::dvec2 world) const {
    const glm::dvec2 s = view_.to_screen(world);
    return {static_cast<float>(s.x), static_cast<float>(s.y)};
}

void Canvas::polyline(const std::vector<glm::dvec2>& world, ImU32 color, float thickness, bool closed) {
    if (world.size() < 2) return;
    std::vector<ImVec2> pts;
    pts.reserve(world.size());
    for (const auto& p : world) pts.push_back(screen(p));
    dl_->AddPolyline(pts.data(), static_cast<int>(pts.size()), color, closed ? ImDrawFlags_Closed : ImDrawFlags_None,
                     thickness);
    if (svg_) svg_->polyline(pts, color, thickness, closed);
}

void Canvas::control_polygon(const std::vector<glm::dvec2>& points, bool closed, float width) {
    std::vector<glm::dvec2> poly = points;
    if (closed && poly.size() > 2) poly.push_back(poly.front());
    dashed_polyline(poly, theme_.polygon, width * scale_, 5.0f * scale_);
}

void Canvas::dashed_polyline(const std::vector<glm::dvec2>& world, ImU32 color, float thickness, float dash_px) {
    if (svg_) {
        std::vector<ImVec2> pts;
        for (const auto& p : world) pts.push_back(screen(p));
        svg_->polyline(pts, color, thickness, false, dash_px);
    }
    for (std::size_t i = 0; i + 1 < world.size(); ++i) {
        const ImVec2 a = screen(world[i]), b = screen(world[i + 1]);
        const float len = std::hypot(b.x - a.x, b.y - a.y);
        const int dashes = std::max(1, static_cast<int>(len / (2 * dash_px)));
        for (int k = 0; k < dashes; ++k) {
            const float s0 = float(2 * k) / float(2 * dashes), s1 = float(2 * k + 1) / float(2 * dashes);
            dl_->AddLine({a.x + (b.x - a.x) * s0, a.y + (b.y - a.y) * s0},
                         {a.x + (b.x - a.x) * s1, a.y + (b.y - a.y) * s1}, color, thickness);
        }
    }
}

void Canvas::convex_hull(const std::vector<glm::dvec2>& world) {
    const auto hull = splinelab::convex_hull(world);
    filled_convex(hull, theme_.hull_fill);
    polyline(hull, theme_.hull_edge, 1.0f * ui_scale(), true);
}

void Canvas::filled_convex(const std::vector<glm::dvec2>& world, ImU32 fill) {
    if (world.size() < 3) return;
    std::vector<ImVec2> pts;
    pts.reserve(world.size());
    for (const auto& p : world) pts.push_back(screen(p));
    dl_->AddConvexPolyFilled(pts.data(), static_cast<int>(pts.size()), fill);
    if (svg_) svg_->polygon_fill(pts, fill);
}

void Canvas::point(glm::dvec2 world, float radius, ImU32 fill, ImU32 outline) {
    const ImVec2 c = screen(world);
    dl_->AddCircleFilled(c, radius + 1.5f * scale_, outline, 20);
    dl_->AddCircleFilled(c, radius, fill, 20);
    if (svg_) svg_->circle(c, radius + 0.75f * scale_, fill, outline, 1.5f * scale_);
}

void Canvas::arrow(glm::dvec2 from, glm::dvec2 to, ImU32 color, float thickness) {
    const ImVec2 a = screen(from), b = screen(to);
    const float dx = b.x - a.x, dy = b.y - a.y, len = std::hypot(dx, dy);
    if (len < 1e-3f) return;
    const float ux = dx / len, uy = dy / len, head = std::min(len, 10.0f * scale_);
    const ImVec2 base{b.x - ux * head, b.y - uy * head};
    const ImVec2 left{base.x - uy * head * 0.45f, base.y + ux * head * 0.45f};
    const ImVec2 right{base.x + uy * head * 0.45f, base.y - ux * head * 0.45f};
    dl_->AddLine(a, base, color, thickness);
    dl_->AddTriangleFilled(b, left, right, color);
    if (svg_) {
        svg_->line(a, base, color, thickness);
        svg_->triangle(b, left, right, color);
    }
}

void Canvas::label(glm::dvec2 world, const std::string& text, ImU32 color, glm::dvec2 offset_px) {
    const ImVec2 p = screen(world);
    const ImVec2 at{p.x + float(offset_px.x) * scale_, p.y + float(offset_px.y) * scale_ - ImGui::GetFontSize()};
    dl_->AddText(at, color, text.c_str());
    if (svg_) svg_->text(at, ImGui::GetFontSize(), color, text);
}

double Canvas::grid_step() const {
    const double target = 60.0 * scale_ / view_.pixels_per_unit();
    const double p10 = std::pow(10.0, std::floor(std::log10(target)));
    for (double m : {1.0, 2.0, 5.0})
        if (m * p10 >= target) return m * p10;
    return 10.0 * p10;
}

void Canvas::grid() {
    const glm::dvec2 o = view_.viewport_origin(), s = view_.viewport_size();
    const double step = grid_step();
    const glm::dvec2 w0 = view_.to_world(o + glm::dvec2(0, s.y)), w1 = view_.to_world(o + glm::dvec2(s.x, 0));
    const auto f = [](double v) { return static_cast<float>(v); };
    for (double x = std::ceil(w0.x / step) * step; x <= w1.x; x += step) {
        const float sx = f(view_.to_screen({x, 0}).x);
        dl_->AddLine({sx, f(o.y)}, {sx, f(o.y + s.y)}, std::abs(x) < step * 1e-6 ? theme_.axis : theme_.grid);
    }
    for (double y = std::ceil(w0.y / step) * step; y <= w1.y; y += step) {
        const float sy = f(view_.to_screen({0, y}).y);
        dl_->AddLine({f(o.x), sy}, {f(o.x + s.x), sy}, std::abs(y) < step * 1e-6 ? theme_.axis : theme_.grid);
    }
}

void Canvas::notice(const std::string& text) {
    notices_.push_back(text);
    const glm::dvec2 o = view_.viewport_origin(), s = view_.viewport_size();
    const float wrap = std::min(float(s.x) - 40 * scale_, 520 * scale_);
    const ImVec2 ts = ImGui::CalcTextSize(text.c_str(), nullptr, false, wrap);
    const float pad = 10 * scale_;
    // Notices of one frame (the demo's, then the shell's) stack downwards
    // instead of drawing over each other.
    const ImVec2 p0{float(o.x + 0.5 * s.x) - ts.x * 0.5f - pad, float(o.y) + 16 * scale_ + notice_bottom_};
    const ImVec2 p1{p0.x + ts.x + 2 * pad, p0.y + ts.y + 2 * pad};
    notice_bottom_ = p1.y + 6 * scale_ - float(o.y) - 16 * scale_;
    dl_->AddRectFilled(p0, p1, theme_.notice_fill, 6 * scale_);
    dl_->AddText(ImGui::GetFont(), ImGui::GetFontSize(), {p0.x + pad, p0.y + pad}, theme_.notice_text, text.c_str(),
                 nullptr, wrap);
}

}  // namespace splinelab::ui
