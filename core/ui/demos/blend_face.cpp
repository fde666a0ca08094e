#include "blend_face.hpp"

#include <cmath>

#include "i18n/translate.hpp"

namespace splinelab::ui::blend {
namespace {

constexpr double kPi = 3.14159265358979323846;

struct Expression {
    double smile = 0.0, brows = 0.0, open = 0.0, blink = 0.0;
};

struct FaceBuilder {
    std::vector<glm::dvec2> points;
    std::vector<state::ShapeStroke> strokes;
    void stroke(const std::vector<glm::dvec2>& pts, bool closed) {
        strokes.push_back({points.size(), pts.size(), closed});
        points.insert(points.end(), pts.begin(), pts.end());
    }
};

std::vector<glm::dvec2> ellipse(glm::dvec2 c, double rx, double ry, int n) {
    std::vector<glm::dvec2> pts;
    for (int k = 0; k < n; ++k) {
        const double a = 2 * kPi * k / n;
        pts.push_back(c + glm::dvec2(rx * std::cos(a), ry * std::sin(a)));
    }
    return pts;
}

std::vector<glm::dvec2> face(const Expression& e, std::vector<state::ShapeStroke>* strokes) {
    FaceBuilder f;
    auto head = ellipse({0, 0}, 2.4, 3.0, 28);
    for (auto& p : head)
        if (p.y < 0) p.y += 0.17 * e.open * p.y;  // the jaw drops with the mouth
    f.stroke(head, true);
    for (double side : {-1.0, 1.0}) f.stroke(ellipse({0.95 * side, 0.7}, 0.42, 0.22 * (1.0 - e.blink), 10), true);
    for (double side : {-1.0, 1.0}) {
        std::vector<glm::dvec2> brow;
        for (int k = 0; k < 5; ++k) {
            const double x = side * (0.45 + 0.25 * k);
            const double arch = 0.12 * std::sin(kPi * k / 4.0);
            brow.push_back({x, 1.3 + arch + e.brows * (0.35 + 0.06 * k)});
        }
        f.stroke(brow, false);
    }
    f.stroke({{0.0, 0.45}, {-0.28, -0.55}, {0.12, -0.65}}, false);
    // The mouth: the upper lip left to right, then the lower lip back.
    std::vector<glm::dvec2> mouth;
    const auto lip = [&](double x, bool upper) {
        const double r = x / 0.9, bulge = 1.0 - r * r;
        const double y = -1.55 + (upper ? 0.08 : -0.12) * bulge + e.smile * (0.45 * r * r - 0.1) +
                         e.open * (upper ? 0.1 : -0.75) * bulge;
        return glm::dvec2(x * (1.0 + 0.08 * e.smile), y);
    };
    for (int k = 0; k <= 6; ++k) mouth.push_back(lip(-0.9 + 0.3 * k, true));
    for (int k = 5; k >= 1; --k) mouth.push_back(lip(-0.9 + 0.3 * k, false));
    f.stroke(mouth, true);
    if (strokes) *strokes = f.strokes;
    return f.points;
}

}  // namespace

state::BlendShapesScene face_scene(double duration) {
    state::BlendShapesScene s;
    s.neutral = face({}, &s.strokes);
    const double T = duration;
    // The names are the scene's data, English in every saved file; the demo shows them translated.
    s.targets = {
        {NC_("blend shape target", "smile"), face({1, 0, 0, 0}, nullptr), {{0, 0}, {0.35 * T, 1}, {0.7 * T, 1}, {T, 0}}},
        {NC_("blend shape target", "brows up"), face({0, 1, 0, 0}, nullptr), {{0, 0}, {0.2 * T, 0.9}, {0.45 * T, 0}, {T, 0}}},
        {NC_("blend shape target", "mouth open"), face({0, 0, 1, 0}, nullptr), {{0, 0}, {0.5 * T, 0}, {0.65 * T, 0.9}, {0.85 * T, 0}, {T, 0}}},
        {NC_("blend shape target", "eyes closed"), face({0, 0, 0, 1}, nullptr), {{0, 0}, {0.78 * T, 0}, {0.82 * T, 1}, {0.86 * T, 0}, {T, 0}}}};
    return s;
}

}  // namespace splinelab::ui::blend
