// Undo/redo over whole state documents. Demos know nothing about it: the App
// records the state whenever an edit gesture ends, so every demo gets
// Ctrl+Z / Ctrl+Shift+Z for free, and an undo restores exactly what a shared
// link would.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace splinelab::ui {

class UndoHistory {
public:
    explicit UndoHistory(std::size_t limit = 200) : limit_(limit) {}

    // Starts over from `state` (a new demo, a loaded file).
    void reset(const std::string& state);
    // Records `state` if it differs from the current one; clears the redo side.
    bool record(const std::string& state);
    bool can_undo() const { return index_ > 0; }
    bool can_redo() const { return index_ + 1 < states_.size(); }
    // Returns the state to restore; precondition: can_undo() / can_redo().
    const std::string& undo();
    const std::string& redo();
    const std::string& current() const { return states_[index_]; }

private:
    std::size_t limit_;
    std::vector<std::string> states_{std::string()};
    std::size_t index_ = 0;
};

}  // namespace splinelab::ui
