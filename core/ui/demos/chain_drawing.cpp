#include "chain_drawing.hpp"

#include <algorithm>
#include <cmath>

#include "i18n/translate.hpp"
#include "state/scenes/animation_fields.hpp"
#include "ui/function_plot.hpp"
#include "ui/theme.hpp"

namespace splinelab::ui {
namespace {

constexpr double kPi = 3.14159265358979323846;

}  // namespace

std::vector<glm::dvec2> arc_points(glm::dvec2 centre, double radius, double from, double to, int segments) {
    std::vector<glm::dvec2> pts;
    for (int k = 0; k <= segments; ++k) {
        const double a = from + (to - from) * k / segments;
        pts.push_back(centre + radius * glm::dvec2(std::cos(a), std::sin(a)));
    }
    return pts;
}

void draw_chain(Canvas& canvas, const std::vector<glm::dvec2>& joints, ImU32 link_color, float width) {
    const Theme& th = canvas.theme();
    const float px = canvas.ui_scale();
    for (std::size_t i = 0; i + 1 < joints.size(); ++i) canvas.polyline({joints[i], joints[i + 1]}, link_color, width);
    for (std::size_t i = 0; i < joints.size(); ++i)
        canvas.point(joints[i], (i == 0 ? 7.0f : 4.5f) * px, i + 1 == joints.size() ? th.marker : th.point,
                     th.point_outline);
}

void draw_joint_limits(Canvas& canvas, const KinematicChain& chain, const std::vector<double>& angles,
                       const std::vector<glm::dvec2>& joints) {
    double phi = 0.0;
    for (std::size_t i = 0; i < chain.links.size() && i < angles.size(); ++i) {
        const ChainLink& l = chain.links[i];
        if (l.max_angle - l.min_angle < 2 * kPi - 1e-9) {
            auto wedge = arc_points(joints[i], 0.4 * l.length, phi + l.min_angle, phi + l.max_angle);
            wedge.insert(wedge.begin(), joints[i]);
            canvas.polyline(wedge, with_alpha(canvas.theme().series_color(1), 0.7f), 1.5f * canvas.ui_scale(), true);
        }
        phi += angles[i];
    }
}

void draw_keyed_poses(Canvas& canvas, const KinematicChain& chain, const std::vector<KeyedPose>& poses,
                      double duration) {
    if (poses.empty()) return;
    for (const auto& p : poses)
        canvas.polyline(forward_kinematics(chain, clamp_to_limits(chain, state::to_radians(p.values))),
                        with_alpha(canvas.theme().curve, 0.25f), 4.0f * canvas.ui_scale());
    std::vector<glm::dvec2> trail;
    for (int k = 0; k <= 200; ++k) {
        const auto pose = evaluate_keyed_poses(poses, duration * k / 200.0);
        trail.push_back(end_effector(chain, clamp_to_limits(chain, state::to_radians(pose))));
    }
    canvas.polyline(trail, canvas.theme().series_color(2), 2.0f * canvas.ui_scale());
}

void plot_residuals(const Canvas& canvas, const std::vector<double>& residuals) {
    const auto& r = residuals;
    PlotSpec spec{i18n::tr("log₁₀ residual per iteration (last solve)"), 0, double(std::max<std::size_t>(r.size(), 2) - 1),
                  -12, 1, 1, std::max(2, int(r.size()) - 1), -1, false, -1};
    function_plot(spec, [&](int, double x) {
        return r.empty() ? -12.0 : std::log10(std::max(r[std::min(r.size() - 1, std::size_t(std::lround(x)))], 1e-12));
    }, canvas.theme(), canvas.ui_scale(), 100.0f * canvas.ui_scale());
}

}  // namespace splinelab::ui
