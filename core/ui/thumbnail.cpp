#include "thumbnail.hpp"

#include <imgui.h>

#include "app.hpp"

namespace splinelab::ui {

std::string render_demo_svg(const std::string& demo_id, float width, float height) {
    if (!DemoRegistry::instance().find(demo_id)) return "";
    ImGuiContext* previous = ImGui::GetCurrentContext();
    ImGuiContext* context = ImGui::CreateContext();
    ImGui::SetCurrentContext(context);
    ImGuiIO& io = ImGui::GetIO();
    io.DisplaySize = ImVec2(width, height);
    io.DeltaTime = 1.0f / 60.0f;
    io.MousePos = ImVec2(-1e6f, -1e6f);  // no hover highlights in the picture
    std::string svg;
    {
        AppOptions options;
        options.demo = demo_id;
        options.embed = true;
        App app(options);
        const auto frame = [&app] {
            if (app.prepare_frame(1.0f)) {
                unsigned char* pixels = nullptr;
                int w = 0, h = 0;
                ImGui::GetIO().Fonts->GetTexDataAsRGBA32(&pixels, &w, &h);  // marks the atlas built
            }
            ImGui::NewFrame();
            app.frame(1.0 / 60.0);
            ImGui::Render();
        };
        for (int i = 0; i < 3; ++i) frame();  // layout settles and the view fits
        app.export_svg();
        frame();
        for (const auto& f : app.take_requests().files)
            if (f.mime == "image/svg+xml") svg = f.bytes;
    }
    ImGui::DestroyContext(context);
    ImGui::SetCurrentContext(previous);
    return svg;
}

}  // namespace splinelab::ui
