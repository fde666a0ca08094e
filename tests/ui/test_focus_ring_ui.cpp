// The focus ring around the selected point (the mirror's focus, a click, the
// keyboard) is drawn where that point is drawn, on every demo, after a
// keyboard move and while a 3D view turns: the App reads the point the demo's
// editor reported instead of copying every handle.
#include <optional>
#include <string>

#include <doctest/doctest.h>

#include "ui/theme.hpp"
#include "ui_harness.hpp"

using namespace splinelab;
using splinelab::test::UiHarness;

namespace {

// The centre of what the last frame drew in the focus-ring colour (the ring's
// vertices, evenly around its centre), or nothing if it drew none.
std::optional<glm::dvec2> ring_centre() {
    const ImU32 ring = ui::make_theme(false).focus_ring;
    const ImDrawData* data = ImGui::GetDrawData();
    glm::dvec2 sum{0, 0};
    int n = 0;
    for (int l = 0; data && l < data->CmdListsCount; ++l)
        for (const ImDrawVert& v : data->CmdLists[l]->VtxBuffer)
            if (v.col == ring) {
                sum += glm::dvec2(v.pos.x, v.pos.y);
                ++n;
            }
    if (n == 0) return std::nullopt;
    return sum / double(n);
}

void check_ring_on(UiHarness& ui, std::size_t i) {
    const std::optional<glm::dvec2> c = ring_centre();
    REQUIRE(c);
    const glm::dvec2 at = ui.handles().at(i);
    INFO("ring at (" << c->x << ", " << c->y << "), point " << i << " at (" << at.x << ", " << at.y << ")");
    CHECK(glm::length(*c - at) < 0.5);
}

}  // namespace

TEST_CASE("the focus ring is drawn on the selected point of every demo, and follows a keyboard move") {
    int moved = 0;
    for (const auto* info : ui::DemoRegistry::instance().list()) {
        INFO(info->id);
        UiHarness ui(info->id);
        CHECK_FALSE(ring_centre());  // nothing selected: no ring
        const std::size_t i = ui.handles().size() > 1 ? 1 : 0;
        REQUIRE(ui.app().select_handle(int(i)));
        ui.frames(1);
        check_ring_on(ui, i);
        const glm::dvec2 before = ui.handles().at(i);
        ui.key(ImGuiKey_RightArrow);
        ui.frames(1);
        if (ui.handles().at(i) != before) {  // a chain may hold the point where it is
            check_ring_on(ui, i);
            ++moved;
        }
        REQUIRE(ui.app().select_handle(-1));
        ui.frames(1);
        CHECK_FALSE(ring_centre());
    }
    CHECK(moved >= 10);
}

TEST_CASE("the focus ring stays on a 3D point while the view orbits") {
    UiHarness ui("surface");
    REQUIRE(ui.app().select_handle(5));
    ui.frames(1);
    const glm::dvec2 before = ui.handles().at(5);
    // Drag empty canvas: the camera orbits, so every projected point moves.
    const glm::dvec2 from = ui.empty_canvas_point(), to = from + glm::dvec2(120, 40);
    ui.move_to(from);
    ui.press(0);
    for (int k = 1; k <= 4; ++k) {
        ui.move_to(from + (to - from) * (k / 4.0));
        check_ring_on(ui, 5);
    }
    ui.release(0);
    CHECK(glm::length(ui.handles().at(5) - before) > 5.0);
    check_ring_on(ui, 5);
}
