// The one path from a typed key to an action. The shell, the overlays, the
// controls and the demo's own commands all add their keys here; a key added
// twice is a clash, reported (the first binding wins) so that a test can
// require none. The help overlay and the keyboard map in the docs list the
// same entries.
#pragma once

#include <functional>
#include <string>
#include <vector>

namespace splinelab::ui {

struct KeyBinding {
    char key;              // the typed character (letters are matched case-insensitively)
    std::string label;     // what it does, for the help overlay
    std::string source;    // "shell", "overlay", "control", "demo": for clash reports
    std::function<void()> run;
};

class KeyMap {
public:
    void add(char key, std::string label, std::string source, std::function<void()> run);
    // Runs the binding of `typed`; false if none.
    bool dispatch(char typed) const;
    const std::vector<KeyBinding>& bindings() const { return bindings_; }
    // "key 'c': Colour each segment (overlay) and Curvature comb (control)", one per clash.
    const std::vector<std::string>& clashes() const { return clashes_; }

private:
    std::vector<KeyBinding> bindings_;
    std::vector<std::string> clashes_;
};

// The key as the help overlay shows it ("space" for ' ').
std::string key_name(char key);

}  // namespace splinelab::ui
