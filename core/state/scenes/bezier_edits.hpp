// Editing a Bezier spline scene as a vector-drawing tool does, as values of
// the scene: drag an anchor or a handle (the joint's constraint follows),
// insert an anchor by splitting a segment (the shape stays), append, delete,
// open and close the path; and the one-curve edits (append, delete, elevate,
// keep a part). The scene keeps the state format's layout a0, out0, in1, a1,
// out1, ... with one joint type per anchor; the constraint math is
// BezierSpline's. The Bezier demo's canvas and panel (ui/demos/
// bezier_spline_edit.hpp) turn clicks and drags into these edits.
#pragma once

#include <cstddef>
#include <optional>
#include <utility>

#include <glm/glm.hpp>

#include "math/bezier.hpp"
#include "math/bezier_spline.hpp"
#include "state/scenes/bezier.hpp"

namespace splinelab::state::bezier_edit {

using Scene = BezierScene<glm::dvec2>;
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

// A path with one joint of each kind, so the continuity inspector shows C1,
// G1 and C0 side by side.
Scene sample_path();
// A closed circle of radius r: four smooth anchors with handles 0.5523 r
// long (the usual cubic circle constant).
Scene circle_path(double r);

// [SECTION] one curve (spline = false)

// A control point after the last one, continuing the polygon's last edge;
// its index.
int append_control_point(Scene& curve);
// Deletes the selected control point (else the last one), keeping one.
void delete_control_point(Scene& curve, int selected);
// The same curve with one more control point.
void elevate_degree(Scene& curve);
// Keeps the part on [0, t] (left) or on [t, 1].
void keep_part(Scene& curve, double t, bool left);

// [SECTION] where a parameter or a point falls on the path

// "corner", "aligned" or "smooth".
const char* joint_name(JointType joint);
std::size_t segment_count(const Scene& scene);
// The segment holding u (one unit of u per segment) and the local parameter in it.
std::pair<std::size_t, double> locate(const Scene& scene, double u);
// The anchor of the selected point (a handle selects its anchor), or -1.
int selected_anchor(const Scene& scene, int selected_point);
// Splits the segment at u (the shape stays): the new anchor's point, or -1.
int insert_at(Scene& scene, double u);
// A right-click on a point: an anchor is deleted with its handles (true), a
// handle stays.
bool delete_point(Scene& scene, std::size_t point);

}  // namespace splinelab::state::bezier_edit
