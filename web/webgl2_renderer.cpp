#include "webgl2_renderer.hpp"

#include <cstddef>
#include <cstdint>

#include <GLES3/gl3.h>
#include <imgui.h>

#include "i18n/translate.hpp"

namespace splinelab::web {
namespace {

// Attribute locations, fixed in the shader so that none is looked up.
constexpr GLuint kPosition = 0, kUv = 1, kColor = 2;
// The projection: clip = position * to_clip.xy + to_clip.zw. A vertex
// attribute with no array bound reads the constant set by glVertexAttrib4f;
// a uniform would need glGetUniformLocation, which waits for the link.
constexpr GLuint kToClip = 3;

constexpr const char* kVertexShader = R"(#version 300 es
layout(location = 0) in vec2 position;
layout(location = 1) in vec2 uv;
layout(location = 2) in vec4 color;
layout(location = 3) in vec4 to_clip;
out vec2 frag_uv;
out vec4 frag_color;
void main() {
    frag_uv = uv;
    frag_color = color;
    gl_Position = vec4(position * to_clip.xy + to_clip.zw, 0.0, 1.0);
}
)";

// The atlas holds coverage in its red channel; ImGui's solid shapes sample
// its white texel, so one shader draws text and shapes alike. The sampler
// reads texture unit 0, a sampler uniform's initial value.
constexpr const char* kFragmentShader = R"(#version 300 es
precision highp float;
uniform sampler2D atlas;
in vec2 frag_uv;
in vec4 frag_color;
out vec4 out_color;
void main() {
    out_color = vec4(frag_color.rgb, frag_color.a * texture(atlas, frag_uv).r);
}
)";

GLuint compile(GLenum kind, const char* source) {
    const GLuint shader = glCreateShader(kind);
    glShaderSource(shader, 1, &source, nullptr);
    glCompileShader(shader);  // its status is read only if the link fails
    return shader;
}

std::string shader_log(GLuint shader) {
    GLint length = 0;
    glGetShaderiv(shader, GL_INFO_LOG_LENGTH, &length);
    std::string log(length > 0 ? std::size_t(length) : 0, '\0');
    if (length > 0) glGetShaderInfoLog(shader, length, nullptr, log.data());
    return log.c_str();  // without the terminator GL counts
}

}  // namespace

void WebGL2Renderer::init() {
    ImGui::GetIO().BackendRendererName = "splinelab_webgl2";
    // 32-bit indices (core/ui/config/splinelab_imconfig.h): WebGL 2 has no
    // base-vertex draw, so ImGui must not split a list with vertex offsets.
    static_assert(sizeof(ImDrawIdx) == 4, "the draw call below passes GL_UNSIGNED_INT");  // i18n: not shown
    vertex_shader_ = compile(GL_VERTEX_SHADER, kVertexShader);
    fragment_shader_ = compile(GL_FRAGMENT_SHADER, kFragmentShader);
    program_ = glCreateProgram();
    glAttachShader(program_, vertex_shader_);
    glAttachShader(program_, fragment_shader_);
    glLinkProgram(program_);

    glGenVertexArrays(1, &vertex_array_);
    glGenBuffers(1, &vertex_buffer_);
    glGenBuffers(1, &index_buffer_);
    glBindVertexArray(vertex_array_);
    glBindBuffer(GL_ARRAY_BUFFER, vertex_buffer_);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, index_buffer_);  // kept by the vertex array
    const GLsizei stride = sizeof(ImDrawVert);
    glEnableVertexAttribArray(kPosition);
    glVertexAttribPointer(kPosition, 2, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<void*>(offsetof(ImDrawVert, pos)));
    glEnableVertexAttribArray(kUv);
    glVertexAttribPointer(kUv, 2, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<void*>(offsetof(ImDrawVert, uv)));
    glEnableVertexAttribArray(kColor);
    glVertexAttribPointer(kColor, 4, GL_UNSIGNED_BYTE, GL_TRUE, stride, reinterpret_cast<void*>(offsetof(ImDrawVert, col)));
    glBindVertexArray(0);
}

void WebGL2Renderer::upload_font_atlas() {
    ImGuiIO& io = ImGui::GetIO();
    // The atlas load_ui_font built (core/ui/fonts.cpp), read as it is:
    // GetTexDataAsAlpha8 would build a missing one with ImGui's own font,
    // whose data would then be in the module.
    const unsigned char* pixels = io.Fonts->TexPixelsAlpha8;
    const int width = io.Fonts->TexWidth, height = io.Fonts->TexHeight;
    if (font_texture_ != 0) glDeleteTextures(1, &font_texture_);
    glGenTextures(1, &font_texture_);
    glBindTexture(GL_TEXTURE_2D, font_texture_);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_R8, width, height, 0, GL_RED, GL_UNSIGNED_BYTE, pixels);
    io.Fonts->SetTexID(reinterpret_cast<ImTextureID>(static_cast<std::intptr_t>(font_texture_)));
}

void WebGL2Renderer::render(const ImDrawData& draw_data, int fb_width, int fb_height) const {
    if (fb_width <= 0 || fb_height <= 0 || draw_data.DisplaySize.x <= 0 || draw_data.DisplaySize.y <= 0) return;
    // The context is ours alone, so the state is set, never saved or restored.
    glViewport(0, 0, fb_width, fb_height);
    glEnable(GL_BLEND);
    glBlendEquation(GL_FUNC_ADD);
    // The alpha channel stays 1 over the opaque clear (the canvas is opaque).
    glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
    glDisable(GL_CULL_FACE);
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_STENCIL_TEST);
    glEnable(GL_SCISSOR_TEST);
    glUseProgram(program_);
    glActiveTexture(GL_TEXTURE0);
    // ImGui's coordinates (y down, from DisplayPos) to clip space (y up).
    const ImVec2 pos = draw_data.DisplayPos, size = draw_data.DisplaySize;
    glVertexAttrib4f(kToClip, 2.0f / size.x, -2.0f / size.y, -1.0f - 2.0f * pos.x / size.x, 1.0f + 2.0f * pos.y / size.y);
    glBindVertexArray(vertex_array_);
    glBindBuffer(GL_ARRAY_BUFFER, vertex_buffer_);

    const ImVec2 scale = draw_data.FramebufferScale;
    GLuint bound_texture = 0;
    for (int n = 0; n < draw_data.CmdListsCount; ++n) {
        const ImDrawList& list = *draw_data.CmdLists[n];
        glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(list.VtxBuffer.Size) * GLsizeiptr(sizeof(ImDrawVert)), list.VtxBuffer.Data, GL_STREAM_DRAW);
        glBufferData(GL_ELEMENT_ARRAY_BUFFER, GLsizeiptr(list.IdxBuffer.Size) * GLsizeiptr(sizeof(ImDrawIdx)), list.IdxBuffer.Data, GL_STREAM_DRAW);
        for (const ImDrawCmd& cmd : list.CmdBuffer) {
            if (cmd.UserCallback) {  // no demo adds one; honoured for completeness
                if (cmd.UserCallback != ImDrawCallback_ResetRenderState) cmd.UserCallback(&list, &cmd);
                continue;
            }
            IM_ASSERT(cmd.VtxOffset == 0);  // see init: no ImGuiBackendFlags_RendererHasVtxOffset
            const float x0 = (cmd.ClipRect.x - pos.x) * scale.x, y0 = (cmd.ClipRect.y - pos.y) * scale.y;
            const float x1 = (cmd.ClipRect.z - pos.x) * scale.x, y1 = (cmd.ClipRect.w - pos.y) * scale.y;
            if (x1 <= x0 || y1 <= y0 || cmd.ElemCount == 0) continue;
            glScissor(GLint(x0), GLint(float(fb_height) - y1), GLsizei(x1 - x0), GLsizei(y1 - y0));  // GL's y points up
            const GLuint texture = GLuint(reinterpret_cast<std::intptr_t>(cmd.GetTexID()));
            if (texture != bound_texture) {
                glBindTexture(GL_TEXTURE_2D, texture);
                bound_texture = texture;
            }
            glDrawElements(GL_TRIANGLES, GLsizei(cmd.ElemCount), GL_UNSIGNED_INT,
                           reinterpret_cast<void*>(std::uintptr_t(cmd.IdxOffset) * sizeof(ImDrawIdx)));
        }
    }
    glBindVertexArray(0);
    glDisable(GL_SCISSOR_TEST);  // so the next frame's clear covers the whole canvas
}

std::string WebGL2Renderer::link_failure() const {
    GLint linked = GL_FALSE;
    glGetProgramiv(program_, GL_LINK_STATUS, &linked);
    if (linked == GL_TRUE) return "";
    GLint length = 0;
    glGetProgramiv(program_, GL_INFO_LOG_LENGTH, &length);
    std::string log(length > 0 ? std::size_t(length) : 0, '\0');
    if (length > 0) glGetProgramInfoLog(program_, length, nullptr, log.data());
    // TRANSLATORS: {log} is the browser's own (English) report of the shaders' errors.
    return i18n::format(i18n::tr("the drawing program did not link: {log}"),
                        {{"log", std::string(log.c_str()) + shader_log(vertex_shader_) + shader_log(fragment_shader_)}});
}

}  // namespace splinelab::web
