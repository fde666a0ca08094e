// Records what a demo draws on its canvas as SVG, so "Export SVG" gives the
// figure exactly as shown (minus the grid), at vector quality for slides.
// Canvas forwards every drawing helper here while a recording is active.
#pragma once

#include <string>
#include <vector>

#include <imgui.h>

namespace splinelab::ui {

class SvgRecorder {
public:
    // origin: the canvas's top-left on screen; everything is stored relative to it.
    SvgRecorder(ImVec2 origin, ImVec2 size) : origin_(origin), size_(size) {}

    void polyline(const std::vector<ImVec2>& pts, ImU32 color, float width, bool closed, float dash = 0.0f);
    void polygon_fill(const std::vector<ImVec2>& pts, ImU32 fill);
    void circle(ImVec2 c, float r, ImU32 fill, ImU32 stroke, float stroke_width);
    void line(ImVec2 a, ImVec2 b, ImU32 color, float width);
    void triangle(ImVec2 a, ImVec2 b, ImVec2 c, ImU32 fill);
    void text(ImVec2 top_left, float font_size, ImU32 color, const std::string& text);

    std::string finish() const;  // the whole document

private:
    std::string point_list(const std::vector<ImVec2>& pts) const;
    ImVec2 origin_, size_;
    std::string body_;
};

}  // namespace splinelab::ui
