// Edits of the draggable points that come from the keyboard or the page's
// mirror instead of the mouse. The App queues them on the canvas; the demo's
// PointEditor applies them in its next update as if the mouse had made them
// (same events, so the same demo code runs), and reports back what happened,
// mouse edits included, so the App can follow the selection, cancel a drag
// and announce every edit whatever its source.
#pragma once

#include <deque>
#include <optional>

#include <glm/glm.hpp>

#include "point_editor.hpp"

namespace splinelab::ui {

struct HandleEdit {
    enum class Kind { select, move, add, remove, cancel_drag };
    Kind kind = Kind::select;
    int index = -1;          // select, move, remove
    glm::dvec2 world{0, 0};  // move, add
};

struct HandleEditChannel {
    // In: one edit is applied per update (a demo maps back only the handle
    // its editor reports as active), the rest wait for the next frames.
    std::deque<HandleEdit> queue;

    // Out, rewritten by every update of the editor that serves the channel.
    bool served = false;      // an editor ran this frame
    EditEvents events;        // what changed this frame, from any source
    int active = -1;          // the handle moved or dragged this frame
    int selected = -1;        // the editor's selection after the update
    // Where that handle is, in the canvas's world (handles(overlays)[selected]):
    // read for the focus ring, so the App never copies every handle to find one.
    std::optional<glm::dvec2> selected_at;
    bool dragging = false;    // the mouse holds a point
    bool refused = false;     // the edit taken this frame was not allowed (too few points, no adding)
    bool applied_edit = false;  // an edit was taken from the queue this frame
    HandleEdit last;          // that edit
};

}  // namespace splinelab::ui
