#pragma once
#include <string>

namespace splinelab::native {
// Reads the current GL framebuffer (bottom-up) and writes it as a top-down PNG.
bool write_framebuffer_png(const std::string& path, int width, int height);
}  // namespace splinelab::native
