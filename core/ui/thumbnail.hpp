// A demo's default scene as an SVG picture, rendered without a window or GL:
// a private ImGui context runs the App for a few frames in embed mode and the
// canvas is recorded (svg_recorder.hpp). The site generator uses it for the
// gallery's thumbnails, so they are made at build time from the registry.
#pragma once

#include <string>

namespace splinelab::ui {

// "" for an unknown demo. The caller's ImGui context, if any, is restored.
std::string render_demo_svg(const std::string& demo_id, float width, float height);

}  // namespace splinelab::ui
