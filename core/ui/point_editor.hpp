// Picking and editing of draggable points, shared by every demo.
//
// - Hover highlights the nearest point within the pick radius and shows a hand
//   cursor; dragging shows a move cursor.
// - A point hidden under another stays reachable: the nearest is taken first,
//   and clicking again on the same spot cycles through the points under it.
// - Double-click on empty canvas adds a point, right-click deletes one.
// - Dragging empty canvas pans, the wheel zooms about the mouse.
#pragma once

#include <optional>
#include <vector>

#include <glm/glm.hpp>

#include "canvas.hpp"

namespace splinelab::ui {

struct EditorOptions {
    bool allow_add = true;
    bool allow_delete = true;
    std::size_t min_points = 1;  // deleting stops here
    bool closed = false;         // the polygon wraps, for inserting on the closing edge
    double snap = 0.0;           // grid step in world units; 0 = the canvas's (App setting)

    // Points that can be dragged but never added or deleted (a chain, a face).
    static EditorOptions drag_only() { return {false, false, 1, false, 0.0}; }
};

struct EditEvents {
    bool moved = false;          // a point moved this frame
    bool drag_finished = false;  // the mouse was released after moving a point
    int added = -1;              // index of a point inserted this frame
    int deleted = -1;            // index of a point removed this frame
    bool changed() const { return moved || added >= 0 || deleted >= 0; }
};

class PointEditor {
public:
    EditEvents update(Canvas& canvas, std::vector<glm::dvec2>& points, const EditorOptions& options = {});

    int hovered() const { return hovered_; }
    int active() const { return active_; }    // being dragged
    int selected() const { return selected_; }
    void select(int index) { selected_ = index; }
    // The selection when it names one of `count` points (a scene loaded or
    // edited since may have fewer), else none.
    std::optional<std::size_t> selected_of(std::size_t count) const {
        if (selected_ < 0 || std::size_t(selected_) >= count) return std::nullopt;
        return std::size_t(selected_);
    }
    // The point a "delete" or "add after" button acts on: the selected one,
    // else the last (count > 0).
    std::size_t selected_or_last(std::size_t count) const { return selected_of(count).value_or(count - 1); }

    // Points within the pick radius of `screen`, nearest first.
    static std::vector<int> pick(const Canvas& canvas, const std::vector<glm::dvec2>& points, glm::dvec2 screen);
    // Where a new point at `world` goes: after the nearest polygon edge's
    // start if the click is near an edge, else at the end.
    static std::size_t insertion_index(const Canvas& canvas, const std::vector<glm::dvec2>& points,
                                       glm::dvec2 world, bool closed);

private:
    // The oldest queued keyboard / mirror edit of the canvas's channel.
    void apply_queued_edit(Canvas& canvas, std::vector<glm::dvec2>& points, const EditorOptions& options,
                           EditEvents& ev);
    void report(Canvas& canvas, const EditEvents& ev, const std::vector<glm::dvec2>& points) const;

    int hovered_ = -1;
    int active_ = -1;
    int selected_ = -1;
    bool panning_ = false;
    bool dragged_ = false;
    bool keyboard_moved_ = false;  // active_ was set by a queued move, for one update
    glm::dvec2 grab_offset_{0, 0};
    glm::dvec2 last_click_{-1e9, -1e9};
    std::vector<int> last_candidates_;
    std::size_t cycle_ = 0;
};

}  // namespace splinelab::ui
