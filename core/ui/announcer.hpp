// Interactive description, the live part: what the last edit did, for the
// page's aria-live region and the native panel. A screen reader that gets a
// sentence per frame while the mouse drags says nothing useful, so while a
// drag goes on at most one announcement per interval passes and the newest
// is held back until the drag ends.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "control.hpp"

namespace splinelab::ui {

class Announcer {
public:
    explicit Announcer(double interval_seconds = 0.5) : interval_(interval_seconds) {}

    // May a new announcement pass at `now`?
    bool due(double now) const { return now - last_ >= interval_; }
    // Replaces the pending announcement now.
    void say(std::string text, double now);
    // Adds to the pending announcement: a notice that appears with an edit
    // is said after the edit's own words, not instead of them.
    void add(const std::string& text, double now);
    // Keeps `text` for when the drag ends (release_held).
    void hold(std::string text) { held_ = std::move(text); }
    bool has_held() const { return !held_.empty(); }
    std::string release_held() { return std::exchange(held_, std::string()); }
    // The pending announcement, cleared ("" if none).
    std::string take() { return std::exchange(ready_, std::string()); }

private:
    double interval_;
    double last_ = -1e300;
    std::string ready_, held_;
};

// "Joint 1 is now C1." for every joint whose class changed between `before`
// and `after` (labels as continuity_label gives them, joints numbered from 1);
// "The curve now has 3 joints." when the count changed; "" when nothing did.
std::string joint_change_sentence(const std::vector<std::string>& before, const std::vector<std::string>& after);

// A control's label as the start of a sentence: "Tension s", "Closed curve";
// a one-letter name ("t", "u") stays as it is.
std::string sentence_start(std::string label);

// What a declared control says after it was operated (the panel, its key or
// the mirror), from its declaration and its value now: "Degree p set to 4.",
// "Closed curve on.", "Knots: open uniform.", "Elevate degree." The curve
// parameter speaks as a formula: "t = 0.49."
std::string control_change_sentence(const Control& control, bool is_parameter);

}  // namespace splinelab::ui
