#include "announcer.hpp"

namespace splinelab::ui {

void Announcer::say(std::string text, double now) {
    if (text.empty()) return;
    ready_ = std::move(text);
    held_.clear();
    last_ = now;
}

std::string joint_change_sentence(const std::vector<std::string>& before, const std::vector<std::string>& after) {
    if (before.size() != after.size()) {
        const std::size_t n = after.size();
        return n == 0 ? "The curve now has no joints."
                      : "The curve now has " + std::to_string(n) + (n == 1 ? " joint." : " joints.");
    }
    std::string out;
    for (std::size_t i = 0; i < after.size(); ++i)
        if (before[i] != after[i]) {
            if (!out.empty()) out += ' ';
            out += "Joint " + std::to_string(i + 1) + " is now " + after[i] + ".";
        }
    return out;
}

}  // namespace splinelab::ui
