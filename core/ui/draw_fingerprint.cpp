#include "draw_fingerprint.hpp"

#include <cstring>

#include <imgui.h>

namespace splinelab::ui {
namespace {

// FNV-1a-style mixing, one 64-bit word at a time (the buffers are a few
// hundred kilobytes a frame, so byte-wise hashing would show in a profile).
struct Mixer {
    std::uint64_t h = 1469598103934665603ull;
    void word(std::uint64_t w) { h = (h ^ w) * 1099511628211ull; }
    void bytes(const void* data, std::size_t n) {
        const auto* p = static_cast<const unsigned char*>(data);
        for (; n >= 8; p += 8, n -= 8) {
            std::uint64_t w;
            std::memcpy(&w, p, 8);
            word(w);
        }
        std::uint64_t tail = 0;
        std::memcpy(&tail, p, n);
        word(tail ^ n);
    }
    void real(float f) {
        std::uint32_t bits;
        std::memcpy(&bits, &f, 4);
        word(bits);
    }
};

}  // namespace

std::uint64_t draw_fingerprint(const ImDrawData& data) {
    Mixer m;
    m.real(data.DisplaySize.x);
    m.real(data.DisplaySize.y);
    m.real(data.FramebufferScale.x);
    m.real(data.FramebufferScale.y);
    m.word(std::uint64_t(data.CmdListsCount));
    for (int i = 0; i < data.CmdListsCount; ++i) {
        const ImDrawList& list = *data.CmdLists[i];
        m.bytes(list.VtxBuffer.Data, std::size_t(list.VtxBuffer.Size) * sizeof(ImDrawVert));
        m.bytes(list.IdxBuffer.Data, std::size_t(list.IdxBuffer.Size) * sizeof(ImDrawIdx));
        for (const ImDrawCmd& cmd : list.CmdBuffer) {
            m.real(cmd.ClipRect.x);
            m.real(cmd.ClipRect.y);
            m.real(cmd.ClipRect.z);
            m.real(cmd.ClipRect.w);
            m.word(reinterpret_cast<std::uintptr_t>(cmd.TextureId));
            m.word(std::uint64_t(cmd.VtxOffset) << 32 | cmd.IdxOffset);
            m.word(cmd.ElemCount);
            m.word(cmd.UserCallback != nullptr);
        }
    }
    return m.h;
}

}  // namespace splinelab::ui
