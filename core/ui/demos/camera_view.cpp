#include "camera_view.hpp"

#include <algorithm>
#include <cmath>

#include <imgui.h>

#include "i18n/translate.hpp"
#include "ui/theme.hpp"
#include "ui/view3d.hpp"

namespace splinelab::ui::camera {
namespace {

constexpr double kInsetFocal = 1.4281480067421144;  // cot 35°: a 70° horizontal field of view
constexpr double kInsetNear = 0.02;

// A point in the camera's coordinates: (right, up, depth along forward).
glm::dvec3 to_view(const CameraPose& pose, const glm::dvec3& p) {
    const glm::dvec3 d = p - pose.position;
    return {glm::dot(d, pose.right), glm::dot(d, pose.up), glm::dot(d, pose.forward)};
}

// A direction (a point at infinity) in the camera's coordinates: it does not
// move with the camera, only turns with it.
glm::dvec3 direction_in_view(const CameraPose& pose, const glm::dvec3& d) {
    return {glm::dot(d, pose.right), glm::dot(d, pose.up), glm::dot(d, pose.forward)};
}

glm::dvec2 image_of(const glm::dvec3& v) { return kInsetFocal * glm::dvec2(v.x, v.y) / v.z; }

// A polyline in the camera's coordinates, clipped at the near plane (so lines
// passing beside the camera, the ground grid, are drawn up to it) and
// projected: the runs in front of the camera, in image coordinates.
std::vector<std::vector<glm::dvec2>> image_runs(const std::vector<glm::dvec3>& view_points) {
    std::vector<std::vector<glm::dvec2>> runs;
    std::vector<glm::dvec2> run;
    const auto flush = [&] {
        if (run.size() >= 2) runs.push_back(run);
        run.clear();
    };
    for (std::size_t i = 0; i + 1 < view_points.size(); ++i) {
        glm::dvec3 a = view_points[i], b = view_points[i + 1];
        if (a.z < kInsetNear && b.z < kInsetNear) {
            flush();
            continue;
        }
        const bool cut_a = a.z < kInsetNear, cut_b = b.z < kInsetNear;
        if (cut_a) a = a + (b - a) * ((kInsetNear - a.z) / (b.z - a.z));
        if (cut_b) b = b + (a - b) * ((kInsetNear - b.z) / (a.z - b.z));
        if (run.empty() || cut_a) {
            flush();
            run.push_back(image_of(a));
        }
        run.push_back(image_of(b));
        if (cut_b) flush();
    }
    flush();
    return runs;
}

// A 3D polyline through the pose's pinhole.
void polyline_through(Canvas& canvas, const CameraPose& pose, const std::vector<glm::dvec3>& points, ImU32 color,
                      float width) {
    std::vector<glm::dvec3> view_points;
    view_points.reserve(points.size());
    for (const glm::dvec3& p : points) view_points.push_back(to_view(pose, p));
    for (const auto& run : image_runs(view_points)) canvas.polyline(run, color, width);
}

// The ground rectangle seen from the pose: clipped to the near plane
// (Sutherland-Hodgman against one plane), then projected.
std::vector<glm::dvec2> ground_image(const CameraPose& pose, const World& w) {
    const glm::dvec2 lo = w.ground_lo, hi = w.ground_hi;
    const glm::dvec3 corners[] = {{lo.x, lo.y, w.ground_z}, {hi.x, lo.y, w.ground_z}, {hi.x, hi.y, w.ground_z},
                                  {lo.x, hi.y, w.ground_z}};
    std::vector<glm::dvec2> out;
    for (std::size_t i = 0; i < 4; ++i) {
        const glm::dvec3 a = to_view(pose, corners[i]), b = to_view(pose, corners[(i + 1) % 4]);
        if (a.z >= kInsetNear) out.push_back(image_of(a));
        if ((a.z >= kInsetNear) != (b.z >= kInsetNear))
            out.push_back(image_of(a + (b - a) * ((kInsetNear - a.z) / (b.z - a.z))));
    }
    return out;
}

// Calls line(from, to) for every line of the ground grid and every post.
template <class Line>
void for_each_ground_line(const World& w, Line&& line) {
    for (double x = w.ground_lo.x; x <= w.ground_hi.x + 1e-9; x += 1.0)
        line(glm::dvec3(x, w.ground_lo.y, w.ground_z), glm::dvec3(x, w.ground_hi.y, w.ground_z), false);
    for (double y = w.ground_lo.y; y <= w.ground_hi.y + 1e-9; y += 1.0)
        line(glm::dvec3(w.ground_lo.x, y, w.ground_z), glm::dvec3(w.ground_hi.x, y, w.ground_z), false);
    for (const glm::dvec3& k : w.keys) line(glm::dvec3(k.x, k.y, w.ground_z), k, true);
}

}  // namespace

std::vector<SkyLine> sky_lines(const CameraPose& pose) {
    constexpr double kPi = 3.14159265358979323846;
    const auto direction = [](double azimuth, double elevation) {
        return glm::dvec3(std::cos(elevation) * std::cos(azimuth), std::cos(elevation) * std::sin(azimuth),
                          std::sin(elevation));
    };
    std::vector<SkyLine> lines;
    const auto add = [&](bool horizon, const std::vector<glm::dvec3>& directions) {
        std::vector<glm::dvec3> view_points;
        for (const glm::dvec3& d : directions) view_points.push_back(direction_in_view(pose, d));
        for (auto& run : image_runs(view_points)) lines.push_back({horizon, std::move(run)});
    };
    // Circles of equal elevation: the horizon (0°), 30° and 60°, 96 chords each.
    for (int k = 0; k < 3; ++k) {
        std::vector<glm::dvec3> circle;
        for (int i = 0; i <= 96; ++i) circle.push_back(direction(2.0 * kPi * i / 96, k * kPi / 6));
        add(k == 0, circle);
    }
    // Meridians every 45° of azimuth, from the horizon to the zenith.
    for (int m = 0; m < 8; ++m) {
        std::vector<glm::dvec3> meridian;
        for (int i = 0; i <= 24; ++i) meridian.push_back(direction(m * kPi / 4, 0.5 * kPi * i / 24));
        add(false, meridian);
    }
    return lines;
}

void aim_at(OrbitCamera& view, const std::vector<glm::dvec3>& points) {
    if (points.empty()) return;
    glm::dvec3 lo = points.front(), hi = lo;
    for (const auto& k : points) {
        lo = glm::min(lo, k);
        hi = glm::max(hi, k);
    }
    view.target = 0.5 * (lo + hi);
    view.distance = std::clamp(1.6 * glm::length(hi - lo), 6.0, OrbitCamera::kMaxDistance);
}

World make_world(std::vector<glm::dvec3> path, std::vector<glm::dvec3> keys) {
    World w;
    glm::dvec3 lo(0.0), hi(0.0);
    if (!path.empty()) lo = hi = path.front();
    for (const auto& p : path) {
        lo = glm::min(lo, p);
        hi = glm::max(hi, p);
    }
    // Whole units with a wide margin, so the ground reaches towards the horizon
    // in the inset, and at most 80 lines each way for a huge path.
    w.ground_lo = glm::floor(glm::dvec2(lo)) - 12.0;
    w.ground_hi = glm::min(glm::ceil(glm::dvec2(hi)) + 12.0, w.ground_lo + 80.0);
    w.ground_z = std::floor(lo.z) - 1.0;
    w.path = std::move(path);
    w.keys = std::move(keys);
    return w;
}

void draw_ground(Canvas& canvas, const OrbitCamera& view, const World& world) {
    const Theme& th = canvas.theme();
    const float s = canvas.ui_scale();
    for_each_ground_line(world, [&](glm::dvec3 a, glm::dvec3 b, bool post) {
        view3d::polyline3(canvas, view, {a, b}, post ? th.polygon : th.grid, (post ? 1.2f : 1.0f) * s, post);
    });
}

void draw_frame(Canvas& canvas, const OrbitCamera& view, const CameraPose& pose, double length, bool labels) {
    const Theme& th = canvas.theme();
    const float s = canvas.ui_scale();
    const glm::dvec3 p = pose.position;
    const struct {
        glm::dvec3 axis;
        ImU32 color;
        const char* name;
    } axes[] = {{pose.forward, th.tangent, i18n::trc("camera axis", "forward")},
                {pose.up, th.series_color(1), i18n::trc("camera axis", "up")},
                {pose.right, th.series_color(0), i18n::trc("camera axis", "right")}};
    for (const auto& a : axes) {
        const ImU32 color = pose.defined ? a.color : th.muted_text;
        if (labels && pose.defined) {
            view3d::arrow3(canvas, view, p, p + length * a.axis, color, a.name);
        } else {
            view3d::polyline3(canvas, view, {p, p + length * a.axis}, color, (pose.defined ? 2.0f : 1.5f) * s,
                               !pose.defined);
        }
    }
    if (labels && !pose.defined) {
        const auto q = view.project(p + length * pose.up);
        if (q.visible) canvas.label(q.image, i18n::tr("up: undefined"), th.muted_text);
    }
}

void draw_camera(Canvas& canvas, const OrbitCamera& view, const CameraPose& pose, double size) {
    const Theme& th = canvas.theme();
    const glm::dvec3 p = pose.position, c = p + size * pose.forward;
    const glm::dvec3 r = 0.45 * size * pose.right, u = 0.34 * size * pose.up;
    const std::vector<glm::dvec3> rim = {c - r - u, c + r - u, c + r + u, c - r + u, c - r - u};
    const float w = 1.6f * canvas.ui_scale();
    view3d::polyline3(canvas, view, rim, th.marker, w);
    for (std::size_t k = 0; k < 4; ++k) view3d::polyline3(canvas, view, {p, rim[k]}, th.marker, w);
    // The tick on the up side tells an upright camera from one upside down.
    view3d::polyline3(canvas, view, {c - 0.5 * r + u, c + 1.6 * u, c + 0.5 * r + u}, th.marker, w);
    const auto q = view.project(p);
    if (q.visible) canvas.point(q.image, 5.0f * canvas.ui_scale(), th.marker, th.point_outline);
}

std::pair<glm::dvec2, glm::dvec2> draw_inset(Canvas& canvas, const CameraPose& pose, const World& world,
                                             const std::string& title) {
    const View2D& main = canvas.view();
    const float s = canvas.ui_scale();
    const double width = std::clamp(0.34 * main.viewport_size().x, 160.0 * s, 440.0 * s);
    const glm::dvec2 size(width, 0.72 * width), margin(12.0 * s);
    const glm::dvec2 lo = main.viewport_origin() + main.viewport_size() - size - margin, hi = lo + size;
    // The inset's own world coordinates are the camera's image plane, x in [-1, 1].
    View2D view;
    view.set_viewport(lo, size);
    const double half_h = size.y / size.x;
    view.fit({{-1.0, -half_h}, {1.0, half_h}}, 0.0);
    Canvas inset(view, canvas.theme(), s, canvas.draw_list(), false);
    const Theme& th = canvas.theme();
    ImDrawList* dl = canvas.draw_list();
    dl->PushClipRect(ImVec2(float(lo.x), float(lo.y)), ImVec2(float(hi.x), float(hi.y)), true);
    const std::vector<glm::dvec2> box = {{-1, -half_h}, {1, -half_h}, {1, half_h}, {-1, half_h}};
    inset.filled_convex(box, th.background);
    // The ground, filled: where it lies in the picture shows pitch and roll at a glance.
    if (const auto ground = ground_image(pose, world); ground.size() >= 3) inset.filled_convex(ground, th.hull_fill);
    // The sky's lines: looking steeply up, ground and horizon leave the picture,
    // and the rings around the zenith and the meridians still show where the
    // camera looks and how it is rolled about the vertical.
    for (const SkyLine& line : sky_lines(pose))
        inset.polyline(line.image, line.horizon ? th.polygon : th.axis, (line.horizon ? 1.5f : 1.0f) * s);
    for_each_ground_line(world, [&](glm::dvec3 a, glm::dvec3 b, bool post) {
        polyline_through(inset, pose, {a, b}, post ? th.polygon : th.axis, (post ? 1.5f : 1.0f) * s);
    });
    polyline_through(inset, pose, world.path, th.curve, 3.0f * s);
    for (const glm::dvec3& k : world.keys) {
        const glm::dvec3 v = to_view(pose, k);
        if (v.z > kInsetNear) inset.point(image_of(v), 4.0f * s, th.point, th.point_outline);
    }
    // A cross at the image centre: where the camera looks.
    inset.polyline({{-0.04, 0}, {0.04, 0}}, th.marker, 1.5f * s);
    inset.polyline({{0, -0.04}, {0, 0.04}}, th.marker, 1.5f * s);
    dl->PopClipRect();
    inset.polyline(box, th.text, 1.5f * s, true);
    inset.label({-1.0, half_h}, title, th.text, {6, 22});
    return {lo, hi};
}

}  // namespace splinelab::ui::camera
