// Interactive description, the static part: numbers and points as a screen
// reader should say them, and the generic sentences every demo starts from
// (what it is, its points, the joints of its curve, the point at t).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "math/piecewise_curve.hpp"

namespace splinelab::ui {

// "-1.50" with a real minus sign (read as "minus"), no "-0.00".
std::string spoken_number(double v, int decimals = 2);
// "(-1.50, 2.00)", "(0.96, -0.26, 0.00)"
std::string spoken_point(glm::dvec2 p, int decimals = 2);
std::string spoken_point(glm::dvec3 p, int decimals = 2);
// "1 control point", "4 control points", "2 families", "16 control points
// (projected)": `noun` is English as declared (a handle's role, marked N_)
// and translated here.
std::string counted(std::size_t n, const std::string& noun);
// Items joined as the language lists them: "a, b, c", and "a, b and c".
std::string list_separator();
std::string listed(const std::vector<std::string>& items);
std::string listed_with_and(const std::vector<std::string>& items);

// The Bezier demo's idea in words: the degree, how the curve leaves and
// reaches its end points, its convex hull; a path's segments and anchor types.
std::string bezier_curve_sentence(const std::vector<glm::dvec2>& control_points);
std::string bezier_path_sentence(std::size_t point_count, const std::vector<JointType>& anchor_types);
// The one for `scene`, as a curve or (path) as a spline path.
template <class Scene>
std::string bezier_sentence(const Scene& scene, bool path) {
    return path ? bezier_path_sentence(scene.points.size(), scene.joints) : bezier_curve_sentence(scene.points);
}

// "3 joints: 2 C2, 1 C0." or "One polynomial piece, no joints." for the
// inspected curve of a demo.
std::string joints_sentence(const PiecewiseCurve<glm::dvec2>& curve);

}  // namespace splinelab::ui
