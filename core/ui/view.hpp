// The 2D view of a canvas: world coordinates (y up, as in the lectures) to
// screen pixels (y down), with pan, zoom about a point, and fit-to-view.
#pragma once

#include <glm/glm.hpp>

#include "math/bounds.hpp"

namespace splinelab::ui {

class View2D {
public:
    // The canvas rectangle on screen, in ImGui pixels; set every frame.
    void set_viewport(glm::dvec2 origin, glm::dvec2 size) { origin_ = origin; size_ = size; }
    glm::dvec2 viewport_origin() const { return origin_; }
    glm::dvec2 viewport_size() const { return size_; }

    glm::dvec2 to_screen(glm::dvec2 world) const {
        const glm::dvec2 d = (world - center_) * pixels_per_unit_;
        return origin_ + 0.5 * size_ + glm::dvec2(d.x, -d.y);
    }
    glm::dvec2 to_world(glm::dvec2 screen) const {
        const glm::dvec2 d = (screen - origin_ - 0.5 * size_) / pixels_per_unit_;
        return center_ + glm::dvec2(d.x, -d.y);
    }
    double pixels_per_unit() const { return pixels_per_unit_; }

    void pan_pixels(glm::dvec2 delta) { center_ -= glm::dvec2(delta.x, -delta.y) / pixels_per_unit_; }
    // Keeps the world point under `screen` fixed while scaling.
    void zoom_at(glm::dvec2 screen, double factor);
    // Frames the bounds with a margin (in pixels) on every side.
    void fit(const Bounds<glm::dvec2>& bounds, double margin_px);

private:
    glm::dvec2 origin_{0, 0};
    glm::dvec2 size_{800, 600};
    glm::dvec2 center_{0, 0};
    double pixels_per_unit_ = 100.0;
};

}  // namespace splinelab::ui
