#include "undo_history.hpp"

namespace splinelab::ui {

void UndoHistory::reset(const std::string& state) {
    states_.assign(1, state);
    index_ = 0;
}

bool UndoHistory::record(const std::string& state) {
    if (state == states_[index_]) return false;
    states_.resize(index_ + 1);
    states_.push_back(state);
    if (states_.size() > limit_) states_.erase(states_.begin());
    index_ = states_.size() - 1;
    return true;
}

const std::string& UndoHistory::undo() { return states_[--index_]; }
const std::string& UndoHistory::redo() { return states_[++index_]; }

}  // namespace splinelab::ui
