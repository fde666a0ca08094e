#pragma once
#include <string>

namespace splinelab::native {
// Reads the current GL framebuffer (bottom-up) and writes it as a top-down PNG.
bool write_framebuffer_png(const std::string& path, int width, int height);
// The same for a rectangle given in framebuffer pixels from the top-left.
bool write_framebuffer_region_png(const std::string& path, int x, int y_top, int width, int height, int framebuffer_height);
}  // namespace splinelab::native
