// The Bezier demo's path on the canvas, as a vector-drawing tool shows it:
// a double-click near the path inserts an anchor, elsewhere appends one; a
// right-click deletes an anchor; a drag moves a point under its joint's
// constraint. The edits themselves are values of the scene
// (state/scenes/bezier_edits.hpp); this adds the canvas, the panel and the
// selection a PointEditor keeps.
#pragma once

#include <optional>
#include <vector>

#include <glm/glm.hpp>

#include "state/scenes/bezier_edits.hpp"
#include "ui/canvas.hpp"
#include "ui/point_editor.hpp"

namespace splinelab::ui::bezier_edit {

// The scene edits and the canvas side of them under one name, bezier_edit::.
using namespace state::bezier_edit;

// A double-click at `world`: near the path it splits the segment there,
// elsewhere it appends an anchor. The point to select, or nothing when the
// path did not change.
std::optional<int> add_at(Scene& scene, const Canvas& canvas, glm::dvec2 world);
// The editor's events on the path: a double-click adds (add_at, selecting
// the new anchor), a right-click deletes an anchor, a drag moves the active
// point (`moved` holds the points after it) under its joint's constraint.
void apply_events(Scene& scene, const Canvas& canvas, PointEditor& editor, const EditEvents& events,
                  const std::vector<glm::dvec2>& moved);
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
