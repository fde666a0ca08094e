// Editing a Bezier spline scene as a vector-drawing tool does: drag an anchor
// or a handle (the joint's constraint follows), insert an anchor by splitting
// a segment (the shape stays), append, delete, open and close the path.
// The scene keeps the state format's layout a0, out0, in1, a1, out1, ... with
// one joint type per anchor; the constraint math is BezierSpline's.
#pragma once

#include <cstddef>
#include <optional>

#include <glm/glm.hpp>

#include "math/bezier.hpp"
#include "math/bezier_spline.hpp"
#include "state/curve_scene.hpp"

namespace splinelab::ui::bezier_edit {

using Scene = state::BezierScene<glm::dvec2>;
using Spline = BezierSpline<glm::dvec2>;

enum class Role { Anchor, HandleIn, HandleOut };
struct PointRole {
    std::size_t anchor;
    Role role;
};

std::size_t anchor_count(const Scene& scene);
// Which anchor a point of the layout belongs to, and as what.
PointRole role_of(const Scene& scene, std::size_t point);
inline std::size_t anchor_point(std::size_t anchor) { return 3 * anchor; }
// The first and last anchor of an open path have one handle and no joint.
bool is_open_end(const Scene& scene, std::size_t anchor);

// Each edit returns false and leaves the scene unchanged when it cannot apply
// (index out of range, too few anchors, a result outside double range).
bool drag_point(Scene& scene, std::size_t point, glm::dvec2 to);
bool set_joint(Scene& scene, std::size_t anchor, JointType joint);
// Inserts an anchor at local t of a segment from the two halves of de
// Casteljau's split, so the path keeps its shape. The new anchor is aligned
// (smooth when t = 1/2); smooth neighbours become aligned, because each new
// segment covers only part of the old one and their handle lengths no longer
// match in the spline's parameter.
bool split_segment(Scene& scene, std::size_t segment, double t);
// A new anchor after the last one (open) or before the seam (closed).
bool append_anchor(Scene& scene, glm::dvec2 at);
bool delete_anchor(Scene& scene, std::size_t anchor);
bool set_closed(Scene& scene, bool closed);

// The two halves of a curve of degree <= 3 (elevated to cubic) as a
// two-segment spline; nothing for higher degrees or t outside (0, 1).
std::optional<Scene> spline_from_split(const BezierCurve<glm::dvec2>& curve, double t);

}  // namespace splinelab::ui::bezier_edit
