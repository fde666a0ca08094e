#include "png_writer.hpp"

#include <vector>

#include <SDL_opengl.h>

// Debian's libstb-dev ships the header; the implementation is compiled here once.
#define STB_IMAGE_WRITE_IMPLEMENTATION
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wconversion"
#pragma GCC diagnostic ignored "-Wsign-conversion"
#pragma GCC diagnostic ignored "-Wmissing-field-initializers"
#include <stb/stb_image_write.h>
#pragma GCC diagnostic pop

namespace splinelab::native {

bool write_framebuffer_png(const std::string& path, int width, int height) {
    return write_framebuffer_region_png(path, 0, 0, width, height, height);
}

bool write_framebuffer_region_png(const std::string& path, int x, int y_top, int width, int height,
                                  int framebuffer_height) {
    if (width <= 0 || height <= 0) return false;
    const auto w = static_cast<std::size_t>(width), h = static_cast<std::size_t>(height);
    std::vector<unsigned char> pixels(w * h * 4);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(x, framebuffer_height - y_top - height, width, height, GL_RGBA, GL_UNSIGNED_BYTE, pixels.data());
    // GL's origin is bottom-left; PNG rows go top-down.
    stbi_flip_vertically_on_write(1);
    return stbi_write_png(path.c_str(), width, height, 4, pixels.data(), width * 4) != 0;
}

}  // namespace splinelab::native
