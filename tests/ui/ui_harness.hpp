// Drives the shared ImGui layer headlessly: a real ImGui context and the real
// App, synthetic mouse and keyboard input, no window and no GL. Each frame is
// NewFrame -> App::frame -> Render, exactly as on web and native, minus the
// draw calls.
#pragma once

#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include <glm/glm.hpp>
#include <imgui.h>

#include "state/json_fields.hpp"
#include "ui/app.hpp"
#include "ui/demo.hpp"

namespace splinelab::test {

class UiHarness {
public:
    explicit UiHarness(const std::string& demo, glm::dvec2 size = {1280, 800}, const std::string& state = "");
    ~UiHarness();
    UiHarness(const UiHarness&) = delete;
    UiHarness& operator=(const UiHarness&) = delete;

    ui::App& app() { return *app_; }
    void frames(int n = 1);

    void move_to(glm::dvec2 p);
    void press(int button = 0);
    void release(int button = 0);
    void click(glm::dvec2 p, int button = 0);
    void double_click(glm::dvec2 p);
    void drag(glm::dvec2 from, glm::dvec2 to, int steps = 6);
    void type(const std::string& text);      // characters, as SDL_TEXTINPUT delivers them
    void ctrl_key(ImGuiKey key, bool shift = false);  // e.g. Ctrl+Z
    void key(ImGuiKey key, bool shift = false);       // e.g. an arrow, Delete, Escape
    void wheel(glm::dvec2 at, float clicks);

    std::vector<glm::dvec2> handles();       // screen positions
    state::Json state();                     // the full state document
    // "" on success, else the error's message.
    std::string set_state(const state::Json& doc) { return app_->set_state_json(doc.dump()).error(); }
    // A canvas point at least `clearance` pixels from every handle (for
    // double-clicks that must land on empty canvas).
    glm::dvec2 empty_canvas_point(double clearance = 60.0);
    // Exports the canvas as SVG and returns the one file's text.
    std::string export_svg();
    // The text the demo's own panel widgets draw (Demo::panel), one frame's
    // worth, as ImGui's logging records it.
    std::string demo_panel_text();
    // Every announcement the next `frames` frames make (App::take_announcement).
    std::vector<std::string> announcements(int frames);

private:
    ImGuiContext* context_;
    ui::App* app_;
    glm::dvec2 size_;
};

// [SECTION] helpers for reading what the app shows

// An [x, y] pair of the state document, and its i-th "points" entry.
glm::dvec2 vec2(const state::Json& pair);
glm::dvec2 point(const state::Json& state, std::size_t i);

// How often `what` occurs in `text` (e.g. "<circle" in an exported SVG).
std::size_t count_of(const std::string& text, const std::string& what);

// A state document for `demo`: the fields plus version and demo id.
state::Json scene_doc(const std::string& demo, state::Json fields);

// A fresh instance of a registered demo (for its defaults), and its descriptor.
std::unique_ptr<ui::Demo> make_demo(const std::string& id);
const ui::DemoInfo& demo_info(const std::string& id);
// Loads fields into a demo: "" on success, else the error's message.
std::string load(ui::Demo& demo, const state::Json& fields);

}  // namespace splinelab::test
