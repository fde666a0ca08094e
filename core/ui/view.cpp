#include "view.hpp"

#include <algorithm>

namespace splinelab::ui {

void View2D::zoom_at(glm::dvec2 screen, double factor) {
    const glm::dvec2 anchor = to_world(screen);
    // Limits keep the transform invertible and the numbers readable.
    pixels_per_unit_ = std::clamp(pixels_per_unit_ * factor, 1e-3, 1e6);
    center_ += anchor - to_world(screen);
}

void View2D::fit(const Bounds<glm::dvec2>& bounds, double margin_px) {
    const glm::dvec2 extent = glm::max(bounds.max - bounds.min, glm::dvec2(1e-6));
    const glm::dvec2 room = glm::max(size_ - 2.0 * margin_px, glm::dvec2(16.0));
    pixels_per_unit_ = std::clamp(std::min(room.x / extent.x, room.y / extent.y), 1e-3, 1e6);
    center_ = 0.5 * (bounds.min + bounds.max);
}

}  // namespace splinelab::ui
