// A cheap fingerprint of a frame's ImGui draw data, so a platform can skip
// submitting a frame that would draw exactly the pixels already on screen.
// With a software GL (SwiftShader in headless test browsers, some school
// laptops), submitting an unchanged frame costs more than everything else the
// frame does; an idle demo then also stops spending battery on phones.
#pragma once

#include <cstdint>

struct ImDrawData;

namespace splinelab::ui {

// Equal for two frames whose vertices, indices, draw commands (clip rects,
// textures, element counts), display size and framebuffer scale are equal.
// A collision only costs one frame that is not redrawn, never a wrong state.
std::uint64_t draw_fingerprint(const ImDrawData& data);

}  // namespace splinelab::ui
