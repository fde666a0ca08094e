// A demo's own message over the canvas (an edit it refused, a fallback it
// took) that fades after a few seconds; the app speaks it once when it appears.
#pragma once

#include <string>
#include <utility>

#include "canvas.hpp"

namespace splinelab::ui {

// A message over the canvas that fades after a few seconds.
class TimedNotice {
public:
    void show(std::string text) {  // "" keeps the current notice
        if (text.empty()) return;
        text_ = std::move(text);
        time_left_ = 5.0;
    }
    void advance(double dt) { time_left_ -= dt; }
    void draw(Canvas& canvas) const {
        if (time_left_ > 0 && !text_.empty()) canvas.notice(text_);
    }

private:
    std::string text_;
    double time_left_ = 0.0;
};

}  // namespace splinelab::ui
