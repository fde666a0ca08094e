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
    // Says `text` at the next take(). `subject` names what it is about (a
    // point, a control): a newer sentence about the same subject replaces
    // the one not yet taken, one about another subject is said after it, so
    // a control's "Render: shaded." is not lost to a point's move that the
    // same poll of the page's live region picks up.
    void say(std::string text, double now, const std::string& subject = {});
    // Says `text` instead of everything pending: an edit that was undone
    // (a locked point) leaves only the reason.
    void replace(std::string text, double now);
    // Adds to the pending announcement: a notice that appears with an edit
    // is said after the edit's own words, not instead of them.
    void add(const std::string& text, double now);
    // Keeps `text` for when the drag ends (release_held).
    void hold(std::string text, std::string subject = {}) {
        held_ = std::move(text);
        held_subject_ = std::move(subject);
    }
    bool has_held() const { return !held_.empty(); }
    const std::string& held_subject() const { return held_subject_; }
    std::string release_held() { return std::exchange(held_, std::string()); }
    // Everything pending, in the order said, cleared ("" if none).
    std::string take();

private:
    struct Pending {
        std::string subject, text;
    };
    double interval_;
    double last_ = -1e300;
    std::vector<Pending> pending_;
    std::string held_, held_subject_;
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
