// Editing a Bezier spline scene as a vector-drawing tool does: drag an anchor
// or a handle (the joint's constraint follows), insert an anchor by splitting
// a segment (the shape stays), append, delete, open and close the path.
// The scene keeps the state format's layout a0, out0, in1, a1, out1, ... with
// one joint type per anchor; the constraint math is BezierSpline's.
#pragma once

#include <cstddef>
#include <optional>
#include <utility>

#include <glm/glm.hpp>

#include "math/bezier.hpp"
#include "math/bezier_spline.hpp"
#include "state/curve_scene.hpp"
#include "ui/canvas.hpp"
#include "ui/point_editor.hpp"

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

// [SECTION] the path on the canvas, its selection kept by a PointEditor

// "corner", "aligned" or "smooth".
const char* joint_name(JointType joint);
std::size_t segment_count(const Scene& scene);
// The segment holding u (one unit of u per segment) and the local parameter in it.
std::pair<std::size_t, double> locate(const Scene& scene, double u);
// The anchor of the selected point (a handle selects its anchor), or -1.
int selected_anchor(const Scene& scene, int selected_point);
// Splits the segment at u (the shape stays): the new anchor's point, or -1.
int insert_at(Scene& scene, double u);
// A double-click at `world`: near the path it splits the segment there,
// elsewhere it appends an anchor. The point to select, or nothing when the
// path did not change.
std::optional<int> add_at(Scene& scene, const Canvas& canvas, glm::dvec2 world);
// The editor's events on the path: a double-click adds (add_at, selecting
// the new anchor), a right-click deletes an anchor, a drag moves the active
// point (`moved` holds the points after it) under its joint's constraint.
void apply_events(Scene& scene, const Canvas& canvas, PointEditor& editor, const EditEvents& events,
                  const std::vector<glm::dvec2>& moved);
// A right-click on a point: an anchor is deleted with its handles (true), a
// handle stays.
bool delete_point(Scene& scene, std::size_t point);
// The path's curve, segment by segment, with each segment's convex hull and
// its handles as a drawing tool shows them; a notice for a segment that
// collapsed to a point.
void draw_path(Canvas& canvas, const Spline& spline, bool hulls, bool handles);
// The panel's text for the path and the Bernstein basis of the segment at u.
void path_panel(const Canvas& canvas, const Scene& scene, int selected_anchor, double u);
// Anchors named with their joint type ("A2 smooth"), the selected one ringed;
// handles smaller and unnamed.
void draw_path_points(Canvas& canvas, const Scene& scene, const PointEditor& editor, int selected_anchor);

}  // namespace splinelab::ui::bezier_edit
