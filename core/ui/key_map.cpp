#include "key_map.hpp"

#include <cctype>

namespace splinelab::ui {
namespace {

char fold(char c) { return static_cast<char>(std::tolower(static_cast<unsigned char>(c))); }

}  // namespace

void KeyMap::add(char key, std::string label, std::string source, std::function<void()> run) {
    if (!key) return;
    for (const KeyBinding& b : bindings_)
        if (fold(b.key) == fold(key)) {
            clashes_.push_back("key '" + key_name(key) + "': " + b.label + " (" + b.source + ") and " + label + " (" +
                               source + ")");
            return;
        }
    bindings_.push_back({key, std::move(label), std::move(source), std::move(run)});
}

bool KeyMap::dispatch(char typed) const {
    for (const KeyBinding& b : bindings_)
        if (fold(b.key) == fold(typed)) {
            if (b.run) b.run();
            return true;
        }
    return false;
}

std::string key_name(char key) { return key == ' ' ? std::string("space") : std::string(1, key); }

}  // namespace splinelab::ui
