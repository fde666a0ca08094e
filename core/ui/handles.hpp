// How a draggable point looks, shared by every demo: its fill and size follow
// its state (idle, hovered, dragged, selected by the keyboard), and its name
// sits beside it. Crowded scenes drop the names but keep the points pickable.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "canvas.hpp"
#include "point_editor.hpp"

namespace splinelab::ui {

enum class HandleState { idle, hovered, active };

// The state of handle `index` of `editor`.
HandleState handle_state(const PointEditor& editor, int index);
// Fill colour and radius for a handle in that state.
ImU32 handle_fill(const Theme& theme, HandleState state);
float handle_radius(const Canvas& canvas, HandleState state);

// One handle: the point in its state's fill and size, with `name` beside it
// (nothing when empty).
void draw_handle(Canvas& canvas, glm::dvec2 at, HandleState state, const std::string& name,
                 glm::dvec2 label_offset = {8, -8});

struct HandleRow {
    const char* prefix = "P";     // names: P0, P1, ...
    int first_index = 0;          // editor index of points[0]
    std::size_t max_named = 40;   // above this many points, no names
    glm::dvec2 label_offset{8, -8};
};

// Every point of `points` as a handle of `editor`, named prefix + i.
void draw_handles(Canvas& canvas, const std::vector<glm::dvec2>& points, const PointEditor& editor,
                  const HandleRow& row = {});

}  // namespace splinelab::ui
