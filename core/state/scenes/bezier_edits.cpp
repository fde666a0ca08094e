#include "bezier_edits.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace splinelab::state::bezier_edit {
namespace {

using Anchors = std::vector<Anchor<glm::dvec2>>;

std::vector<JointType> joints_of(const Scene& scene) {
    std::vector<JointType> joints = scene.joints;
    joints.resize(anchor_count(scene), JointType::Corner);
    return joints;
}

std::optional<Spline> spline_of(const Scene& scene) {
    Scene s = scene;
    s.joints = joints_of(scene);
    auto spline = make_bezier_spline(s);
    if (!spline) return std::nullopt;
    return spline.value();
}

// Builds the spline from anchors with the stored joint types (an open path's
// ends as corners, as make_bezier_spline does) and writes it back.
bool rebuild(Scene& scene, Anchors anchors, const std::vector<JointType>& joints, bool closed) {
    for (std::size_t k = 0; k < anchors.size(); ++k) {
        const bool open_end = !closed && (k == 0 || k + 1 == anchors.size());
        anchors[k].joint = open_end ? JointType::Corner : joints[k];
    }
    auto spline = Spline::from_anchors(std::move(anchors), closed);
    if (!spline) return false;
    scene = bezier_scene_from_spline(spline.value(), joints);
    return true;
}

// The handle on the far side of an anchor that agrees with its joint, or
// `fallback` where the joint leaves it free.
glm::dvec2 matching_handle(JointType joint, glm::dvec2 anchor, glm::dvec2 handle, glm::dvec2 fallback) {
    return joint == JointType::Corner ? fallback : constrained_opposite_handle(joint, anchor, handle, fallback);
}

}  // namespace

std::size_t anchor_count(const Scene& scene) {
    const std::size_t n = scene.points.size();
    return scene.closed ? n / 3 : n / 3 + 1;
}

PointRole role_of(const Scene& scene, std::size_t point) {
    switch (point % 3) {
        case 0: return {point / 3, Role::Anchor};
        case 1: return {point / 3, Role::HandleOut};
        default: return {((point + 1) / 3) % anchor_count(scene), Role::HandleIn};
    }
}

bool is_open_end(const Scene& scene, std::size_t anchor) {
    return !scene.closed && (anchor == 0 || anchor + 1 == anchor_count(scene));
}

bool drag_point(Scene& scene, std::size_t point, glm::dvec2 to) {
    auto spline = spline_of(scene);
    if (!spline || point >= scene.points.size()) return false;
    const PointRole r = role_of(scene, point);
    const bool ok = r.role == Role::Anchor ? spline->move_anchor(r.anchor, to)
                                           : spline->move_handle(r.anchor,
                                                                 r.role == Role::HandleIn ? HandleSide::In
                                                                                          : HandleSide::Out,
                                                                 to);
    if (!ok) return false;
    scene = bezier_scene_from_spline(*spline, joints_of(scene));
    return true;
}

bool set_joint(Scene& scene, std::size_t anchor, JointType joint) {
    auto spline = spline_of(scene);
    if (!spline || anchor >= anchor_count(scene)) return false;
    std::vector<JointType> joints = joints_of(scene);
    joints[anchor] = joint;
    return rebuild(scene, spline->anchors(), joints, scene.closed);
}

bool split_segment(Scene& scene, std::size_t segment, double t) {
    auto spline = spline_of(scene);
    if (!spline || segment >= spline->segment_count() || !(t > 1e-6 && t < 1.0 - 1e-6)) return false;
    const auto seg = spline->segment(segment);
    const auto curve = BezierCurve<glm::dvec2>::from_points(std::vector<glm::dvec2>(seg.begin(), seg.end()));
    if (!curve) return false;
    const auto [left, right] = curve->split(t);
    const auto& l = left.control();
    const auto& r = right.control();

    Anchors anchors = spline->anchors();
    std::vector<JointType> joints = joints_of(scene);
    const std::size_t next = (segment + 1) % anchors.size();
    anchors[segment].handle_out = l[1];
    anchors[next].handle_in = r[2];
    for (std::size_t k : {segment, next})
        if (joints[k] == JointType::Smooth && !is_open_end(scene, k)) joints[k] = JointType::Aligned;
    const JointType joint = std::abs(t - 0.5) < 1e-12 ? JointType::Smooth : JointType::Aligned;
    const auto at = static_cast<std::ptrdiff_t>(segment + 1);
    anchors.insert(anchors.begin() + at, Anchor<glm::dvec2>{l[3], l[2], r[1], joint});
    joints.insert(joints.begin() + at, joint);
    return rebuild(scene, std::move(anchors), joints, scene.closed);
}

bool append_anchor(Scene& scene, glm::dvec2 at) {
    auto spline = spline_of(scene);
    if (!spline) return false;
    Anchors anchors = spline->anchors();
    std::vector<JointType> joints = joints_of(scene);
    const Anchor<glm::dvec2>& last = anchors.back();
    if (scene.closed) {
        // Between the last anchor and the seam, with its tangent along the
        // chord of its neighbours.
        const glm::dvec2 d = (anchors.front().position - last.position) / 6.0;
        anchors.push_back({at, at - d, at + d, JointType::Smooth});
        joints.push_back(JointType::Smooth);
    } else {
        // The old end becomes a joint: give it the out-handle its joint asks for.
        Anchor<glm::dvec2>& end = anchors.back();
        end.handle_out = matching_handle(joints.back(), end.position, end.handle_in,
                                         end.position + (at - end.position) / 3.0);
        anchors.push_back({at, at + (end.position - at) / 3.0, at, JointType::Corner});
        joints.push_back(JointType::Smooth);
    }
    return rebuild(scene, std::move(anchors), joints, scene.closed);
}

bool delete_anchor(Scene& scene, std::size_t anchor) {
    auto spline = spline_of(scene);
    if (!spline || anchor >= anchor_count(scene) || anchor_count(scene) <= 2) return false;
    Anchors anchors = spline->anchors();
    std::vector<JointType> joints = joints_of(scene);
    anchors.erase(anchors.begin() + static_cast<std::ptrdiff_t>(anchor));
    joints.erase(joints.begin() + static_cast<std::ptrdiff_t>(anchor));
    return rebuild(scene, std::move(anchors), joints, scene.closed);
}

bool set_closed(Scene& scene, bool closed) {
    if (scene.closed == closed) return true;
    auto spline = spline_of(scene);
    if (!spline) return false;
    Anchors anchors = spline->anchors();
    const std::vector<JointType> joints = joints_of(scene);
    if (closed) {
        // The closing segment starts as a third-length chord at each end,
        // bent where the end's joint type asks for it.
        Anchor<glm::dvec2>& first = anchors.front();
        Anchor<glm::dvec2>& last = anchors.back();
        last.handle_out = matching_handle(joints.back(), last.position, last.handle_in,
                                          last.position + (first.position - last.position) / 3.0);
        first.handle_in = matching_handle(joints.front(), first.position, first.handle_out,
                                          first.position + (last.position - first.position) / 3.0);
    }
    return rebuild(scene, std::move(anchors), joints, closed);
}

std::optional<Scene> spline_from_split(const BezierCurve<glm::dvec2>& curve, double t) {
    if (curve.degree() > 3 || !(t > 1e-6 && t < 1.0 - 1e-6)) return std::nullopt;
    BezierCurve<glm::dvec2> cubic = curve;
    while (cubic.degree() < 3) cubic = cubic.elevated();
    const auto [left, right] = cubic.split(t);
    Scene s;
    s.spline = true;
    s.points = left.control();
    s.points.insert(s.points.end(), right.control().begin() + 1, right.control().end());
    const JointType middle = std::abs(t - 0.5) < 1e-12 ? JointType::Smooth : JointType::Aligned;
    s.joints = {JointType::Smooth, middle, JointType::Smooth};
    auto spline = spline_of(s);
    if (!spline) return std::nullopt;
    return bezier_scene_from_spline(*spline, s.joints);
}

Scene sample_path() {
    Scene s;
    s.spline = true;
    s.points = {{-4, -1},    {-3.5, 1}, {-2.8, 1.5}, {-2, 1},    {-1.2, 0.5}, {-0.6, -1.2}, {0, -1},
                {1.2, -0.6}, {1.6, 0.6}, {2, 1.5},   {2.8, 1.2}, {3.5, -0.5}, {4, 0.5}};
    s.joints = {JointType::Smooth, JointType::Smooth, JointType::Aligned, JointType::Corner, JointType::Smooth};
    return s;
}

Scene circle_path(double r) {
    Scene s;
    s.spline = true;
    s.closed = true;
    const double k = 0.5523 * r;
    s.points = {{r, 0},  {r, k},   {k, r},   {0, r},  {-k, r}, {-r, k},
                {-r, 0}, {-r, -k}, {-k, -r}, {0, -r}, {k, -r}, {r, -k}};
    s.joints = std::vector<JointType>(4, JointType::Smooth);
    return s;
}

// [SECTION] one curve

int append_control_point(Scene& curve) {
    auto& points = curve.points;
    const glm::dvec2 last = points.back();
    const glm::dvec2 prev = points.size() > 1 ? points[points.size() - 2] : last - glm::dvec2(1, 0);
    points.push_back(last + (last - prev) * 0.5 + glm::dvec2(0.0, 0.5));
    return static_cast<int>(points.size()) - 1;
}

void delete_control_point(Scene& curve, int selected) {
    auto& points = curve.points;
    if (points.size() <= 1) return;
    points.erase(points.begin() + (selected >= 0 && selected < int(points.size()) ? selected : int(points.size()) - 1));
}

void elevate_degree(Scene& curve) {
    if (auto c = BezierCurve<glm::dvec2>::from_points(curve.points)) curve.points = c->elevated().control();
}

void keep_part(Scene& curve, double t, bool left) {
    const auto c = BezierCurve<glm::dvec2>::from_points(curve.points);
    if (!c) return;
    const auto halves = c->split(t);
    curve.points = left ? halves.first.control() : halves.second.control();
}

// [SECTION] where a parameter or a point falls on the path

const char* joint_name(JointType joint) {
    static const char* const names[] = {"corner", "aligned", "smooth"};  // JointType's order
    return names[static_cast<int>(joint)];
}

std::size_t segment_count(const Scene& scene) {
    const std::size_t a = anchor_count(scene);
    return scene.closed ? a : a - 1;
}

std::pair<std::size_t, double> locate(const Scene& scene, double u) {
    const auto i = std::min(static_cast<std::size_t>(std::max(0.0, std::floor(u))), segment_count(scene) - 1);
    return {i, std::clamp(u - double(i), 0.0, 1.0)};
}

int selected_anchor(const Scene& scene, int selected_point) {
    if (selected_point < 0 || std::size_t(selected_point) >= scene.points.size()) return -1;
    return int(role_of(scene, std::size_t(selected_point)).anchor);
}

int insert_at(Scene& scene, double u) {
    const auto [segment, local] = locate(scene, u);
    return split_segment(scene, segment, local) ? int(anchor_point(segment + 1)) : -1;
}

bool delete_point(Scene& scene, std::size_t point) {
    const PointRole role = role_of(scene, point);
    return role.role == Role::Anchor && delete_anchor(scene, role.anchor);
}

}  // namespace splinelab::state::bezier_edit
