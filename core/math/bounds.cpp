#include "bounds.hpp"

#include <algorithm>

namespace splinelab {
namespace {
double cross(const glm::dvec2& o, const glm::dvec2& a, const glm::dvec2& b) {
    return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x);
}
}  // namespace

std::vector<glm::dvec2> convex_hull(std::vector<glm::dvec2> points) {
    std::sort(points.begin(), points.end(), [](const glm::dvec2& a, const glm::dvec2& b) {
        return a.x < b.x || (a.x == b.x && a.y < b.y);
    });
    points.erase(std::unique(points.begin(), points.end()), points.end());
    if (points.size() < 3) return points;

    std::vector<glm::dvec2> hull(2 * points.size());
    std::size_t k = 0;
    for (const auto& p : points) {  // lower chain
        while (k >= 2 && cross(hull[k - 2], hull[k - 1], p) <= 0) --k;
        hull[k++] = p;
    }
    const std::size_t lower = k + 1;
    for (auto it = points.rbegin() + 1; it != points.rend(); ++it) {  // upper chain
        while (k >= lower && cross(hull[k - 2], hull[k - 1], *it) <= 0) --k;
        hull[k++] = *it;
    }
    hull.resize(k - 1);
    return hull;
}

bool convex_polygon_contains(const std::vector<glm::dvec2>& hull, const glm::dvec2& p, double tolerance) {
    if (hull.empty()) return false;
    if (hull.size() == 1) return glm::length(p - hull[0]) <= tolerance;
    for (std::size_t i = 0; i < hull.size(); ++i) {
        const glm::dvec2& a = hull[i];
        const glm::dvec2& b = hull[(i + 1) % hull.size()];
        const double edge = glm::length(b - a);
        if (cross(a, b, p) < -tolerance * std::max(edge, 1.0)) return false;
        if (hull.size() == 2) {  // a segment: also stay between its ends
            const double s = glm::dot(p - a, b - a) / (edge * edge);
            return s >= -tolerance && s <= 1 + tolerance && std::abs(cross(a, b, p)) <= tolerance * edge;
        }
    }
    return true;
}

}  // namespace splinelab
