// Start-up options as key=value pairs: the same keys come from the URL query
// on the web (?demo=bezier&scale=2) and from the command line natively
// (--demo bezier --scale 2), so a figure and a link describe the same view.
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace splinelab::ui {

struct AppOptions {
    std::string demo = "bezier";
    float ui_scale = 1.0f;  // 1x .. 3x
    bool dark = false;
    bool embed = false;      // canvas and a compact toolbar only
    std::string state_json;  // a full state document, validated on load
    std::string notice;      // shown once at start (e.g. the page could not decode a link)
    int select = -1;         // a point selected as if by the keyboard (figures of the focus ring); -1: none
    std::string lang;        // the language asked for ("ko"); the platform loads its catalog (App::set_locale)
};

using KeyValues = std::vector<std::pair<std::string, std::string>>;

// Unknown keys and bad values are reported in `warnings` and otherwise ignored:
// a mistyped link still opens a working demo.
AppOptions parse_app_options(const KeyValues& pairs, std::vector<std::string>& warnings);

}  // namespace splinelab::ui
