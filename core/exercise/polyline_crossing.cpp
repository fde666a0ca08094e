#include "polyline_crossing.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

namespace splinelab::exercise::checks {
namespace {

double cross(glm::dvec2 a, glm::dvec2 b) { return a.x * b.y - a.y * b.x; }

// Each end of one edge lies strictly on either side of the other edge.
bool edges_cross(glm::dvec2 a0, glm::dvec2 a1, glm::dvec2 b0, glm::dvec2 b1) {
    const double d1 = cross(a1 - a0, b0 - a0), d2 = cross(a1 - a0, b1 - a0);
    const double d3 = cross(b1 - b0, a0 - b0), d4 = cross(b1 - b0, a1 - b0);
    return ((d1 > 0.0 && d2 < 0.0) || (d1 < 0.0 && d2 > 0.0)) && ((d3 > 0.0 && d4 < 0.0) || (d3 < 0.0 && d4 > 0.0));
}

}  // namespace

std::size_t first_crossing_edge(const std::vector<glm::dvec2>& points, bool closed) {
    const std::size_t edges = points.size() < 2 ? 0 : points.size() - 1;
    if (edges < 3) return kNoCrossing;
    // Edges are bucketed in a grid of about one cell per edge, and only edges
    // that share a cell are compared: near-linear for the short edges of a
    // sampled curve or a refined polygon, where testing every pair would be
    // quadratic (minutes for a polygon of 10^5 edges).
    glm::dvec2 lo = points[0], hi = points[0];
    for (const glm::dvec2& p : points) {
        lo = glm::min(lo, p);
        hi = glm::max(hi, p);
    }
    const std::size_t side = std::clamp<std::size_t>(std::size_t(std::sqrt(double(edges))), 1, 1024);
    const glm::dvec2 cell = glm::max(hi - lo, glm::dvec2(1e-300)) / double(side);
    const auto cell_of = [&](double v, int axis) {
        const double k = std::floor((v - lo[axis]) / cell[axis]);
        return std::size_t(std::clamp(k, 0.0, double(side - 1)));
    };
    std::vector<std::pair<std::size_t, std::size_t>> entries;  // (cell, edge)
    entries.reserve(2 * edges);
    for (std::size_t e = 0; e < edges; ++e) {
        const glm::dvec2 a = glm::min(points[e], points[e + 1]), b = glm::max(points[e], points[e + 1]);
        for (std::size_t y = cell_of(a.y, 1); y <= cell_of(b.y, 1); ++y)
            for (std::size_t x = cell_of(a.x, 0); x <= cell_of(b.x, 0); ++x) entries.emplace_back(y * side + x, e);
    }
    std::sort(entries.begin(), entries.end());
    const auto neighbours = [&](std::size_t i, std::size_t j) {
        return j - i <= 1 || (closed && i == 0 && j + 1 == edges);
    };
    std::size_t first = kNoCrossing;
    for (std::size_t begin = 0, end = 0; begin < entries.size(); begin = end) {
        while (end < entries.size() && entries[end].first == entries[begin].first) ++end;
        for (std::size_t a = begin; a < end; ++a) {
            for (std::size_t b = a + 1; b < end; ++b) {
                const std::size_t i = entries[a].second, j = entries[b].second;  // i < j: sorted by edge
                if (i >= first || neighbours(i, j)) continue;
                if (edges_cross(points[i], points[i + 1], points[j], points[j + 1])) first = i;
            }
        }
    }
    return first;
}

}  // namespace splinelab::exercise::checks
