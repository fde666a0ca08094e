// Draws ImGui's draw data with WebGL 2, and never reads GL state back.
//
// In a browser every glGet*, status query and location lookup is a round
// trip to the GPU process that waits for all the work queued before it.
// ImGui's own OpenGL 3 renderer (used by native/) makes about a dozen per
// frame: it saves and restores the caller's state, checks each shader as it
// compiles and looks up its inputs by name. With a software GPU (SwiftShader,
// which Chrome falls back to on a blocklisted GPU, and which the budget test
// runs on) each round trip waited 10-180 ms behind the browser's own
// compositing, on every frame and above all the first (BENCHMARKS.md, "First
// frame"). This renderer owns its context, sets the state it needs, fixes
// its attribute locations in the shader, passes the projection as a constant
// attribute instead of a uniform, and asks about the link only when told to.
#pragma once

#include <string>

struct ImDrawData;

namespace splinelab::web {

class WebGL2Renderer {
public:
    // Compiles and links the program and makes its buffers; the current
    // context must be WebGL 2. Names the renderer to ImGui.
    void init();
    // (Re)uploads ImGui's font atlas, which must be built, as a one-channel
    // texture: the atlas is coverage only, a quarter of RGBA's bytes.
    void upload_font_atlas();
    // Draws into the current framebuffer of fb_width x fb_height pixels.
    void render(const ImDrawData& draw_data, int fb_width, int fb_height) const;
    // Empty if the program linked, else why not. A round trip: call it once
    // the first frames are on their way, not before them.
    std::string link_failure() const;

private:
    unsigned program_ = 0, vertex_shader_ = 0, fragment_shader_ = 0;
    unsigned vertex_array_ = 0, vertex_buffer_ = 0, index_buffer_ = 0;
    unsigned font_texture_ = 0;
};

}  // namespace splinelab::web
