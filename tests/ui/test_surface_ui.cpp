// The Bezier surface demo: the orbit camera's projection and unprojection,
// dragging projected control points in 3D, orbiting and zooming the camera
// (which must not touch the net), overlays, render modes, presets including
// the collapsed edge, and strict state validation; the description, the
// announcements and the mirror say the net in the state's own coordinates.
#include <doctest/doctest.h>

#include <cmath>

#include "math/orbit_camera.hpp"
#include "ui/accessibility_model.hpp"
#include "ui/demo.hpp"
#include "ui/description.hpp"
#include "ui_harness.hpp"

using namespace splinelab::test;
using splinelab::OrbitCamera;
using Json = splinelab::state::Json;

namespace {

glm::dvec3 net_point(const Json& s, std::size_t i, std::size_t j) {
    const Json& p = s["net"][i][j];
    return {p[0].get<double>(), p[1].get<double>(), p[2].get<double>()};
}

// The view direction from the camera's angles, written out independently of
// OrbitCamera: the eye sits at (cos p cos y, cos p sin y, sin p) * distance.
glm::dvec3 forward_of(const Json& camera) {
    const double y = glm::radians(camera["yaw"].get<double>()), p = glm::radians(camera["pitch"].get<double>());
    return -glm::dvec3(std::cos(p) * std::cos(y), std::cos(p) * std::sin(y), std::sin(p));
}

}  // namespace

TEST_CASE("orbit camera: unproject inverts project, and axis picking finds the point on the axis") {
    OrbitCamera cam;
    cam.yaw = -40;
    cam.pitch = 25;
    cam.distance = 7;
    cam.target = {0.2, -0.1, 0.3};
    const glm::dvec3 p{0.7, -1.2, 0.9};
    const auto q = cam.project(p);
    REQUIRE(q.visible);
    CHECK(q.depth == doctest::Approx(glm::dot(p - cam.eye(), cam.forward())));
    CHECK(glm::length(cam.unproject(q.image, p) - p) < 1e-9);
    // The target is in the middle of the image; up is +y on screen for z up.
    CHECK(glm::length(cam.project(cam.target).image) < 1e-12);
    CHECK(cam.project(cam.target + glm::dvec3(0, 0, 1)).image.y > 0.0);
    // Clicking the image of p + 0.5 z while dragging along z lands on p + 0.5 z.
    const glm::dvec3 goal = p + glm::dvec3(0, 0, 0.5);
    CHECK(glm::length(cam.closest_on_line(cam.project(goal).image, p, {0, 0, 1}) - goal) < 1e-9);
    // Behind the eye: flagged, finite.
    const auto behind = cam.project(cam.eye() - 2.0 * cam.forward());
    CHECK_FALSE(behind.visible);
    CHECK(std::isfinite(behind.image.x));
    cam.orbit(400, 100);
    CHECK(cam.yaw == doctest::Approx(0.0));  // -40 + 400 wraps to 0
    CHECK(cam.pitch == OrbitCamera::kMaxPitch);
}

TEST_CASE("surface: dragging a projected control point moves it in 3D, parallel to the view plane") {
    UiHarness ui("surface");
    const Json before = ui.state();
    auto h = ui.handles();
    REQUIRE(h.size() == 16);
    const glm::dvec2 to = h[5] + glm::dvec2(45, -35);
    ui.drag(h[5], to);
    const Json after = ui.state();
    const glm::dvec3 d = net_point(after, 1, 1) - net_point(before, 1, 1);
    CHECK(glm::length(d) > 0.1);
    CHECK(std::abs(glm::dot(d, forward_of(after["camera"]))) < 1e-6 * glm::length(d));
    CHECK(d.z > 0.0);  // dragged up on screen, the camera looks down at the patch
    for (std::size_t i = 0; i < 4; ++i)
        for (std::size_t j = 0; j < 4; ++j)
            if (i != 1 || j != 1) CHECK(net_point(after, i, j) == net_point(before, i, j));
    CHECK(after["camera"] == before["camera"]);
    CHECK(glm::length(ui.handles()[5] - to) < 0.5);  // the point stays under the finger
    ui.ctrl_key(ImGuiKey_Z);
    CHECK(ui.state() == before);
}

TEST_CASE("surface: dragging empty canvas orbits and the wheel zooms; the net stays put") {
    UiHarness ui("surface");
    const Json before = ui.state();
    const auto handles_before = ui.handles();
    const glm::dvec2 from = ui.empty_canvas_point(40.0);
    ui.drag(from, from + glm::dvec2(50, 0));
    Json s = ui.state();
    CHECK(s["net"] == before["net"]);
    CHECK(s["camera"]["yaw"].get<double>() < before["camera"]["yaw"].get<double>() - 5.0);
    CHECK(s["camera"]["pitch"] == before["camera"]["pitch"]);
    // The handles move with the camera (the 2D view itself is not panned).
    CHECK(glm::length(ui.handles()[0] - handles_before[0]) > 5.0);
    CHECK(glm::length((ui.handles()[0] - ui.handles()[15]) - (handles_before[0] - handles_before[15])) > 5.0);
    const glm::dvec2 from2 = ui.empty_canvas_point(40.0);
    ui.drag(from2, from2 + glm::dvec2(0, 30));
    s = ui.state();
    CHECK(s["camera"]["pitch"].get<double>() > before["camera"]["pitch"].get<double>() + 5.0);
    const double dist = s["camera"]["distance"].get<double>();
    const auto h0 = ui.handles();
    ui.wheel(ui.empty_canvas_point(40.0), 2.0f);
    ui.frames(1);
    s = ui.state();
    CHECK(s["camera"]["distance"].get<double>() == doctest::Approx(dist / (1.15 * 1.15)));
    CHECK(s["net"] == before["net"]);
    // Closer camera: the projected net spreads out on screen.
    const auto h1 = ui.handles();
    CHECK(glm::length(h1[15] - h1[0]) > glm::length(h0[15] - h0[0]) * 1.1);
}

TEST_CASE("surface: render modes and overlays change the figure and the state") {
    UiHarness ui("surface");
    CHECK(ui.state()["mode"] == "shaded");
    const std::string shaded = ui.export_svg();
    CHECK(count_of(shaded, "<polygon") >= 2 * 20 * 20);  // the tessellation's triangles
    Json doc = ui.state();
    doc["mode"] = "wireframe";
    doc["lines"] = 5;
    REQUIRE(ui.set_state(doc) == "");
    const std::string wire = ui.export_svg();
    CHECK(count_of(wire, "<polygon") < 20);  // only arrow heads
    CHECK(count_of(wire, "<polyline") >= 2 * 5);

    CHECK(ui.state()["overlays"]["net"] == true);
    ui.type("c");
    CHECK(ui.state()["overlays"]["net"] == false);
    ui.type("n");
    CHECK(ui.state()["overlays"]["normals"] == true);
    ui.type("i");
    CHECK(ui.state()["overlays"]["iso"] == false);
    ui.type("x");
    CHECK(ui.state()["overlays"]["axes"] == false);
    // With everything but the normals off, the figure is the iso lines,
    // the 16 control points and the normals.
    const std::string bare = ui.export_svg();
    CHECK(count_of(bare, "<circle") == 16);
    CHECK(count_of(bare, "<polyline") >= 2 * 5 + 11 * 11);
}

TEST_CASE("surface: every preset loads, and the collapsed edge shades without NaN") {
    const auto presets = demo_info("surface").presets;
    CHECK(presets.size() >= 4);
    UiHarness ui("surface");
    bool saw_collapsed = false;
    for (const auto& p : presets) {
        Json doc = scene_doc("surface", p.fields);
        doc["overlays"] = {{"normals", true}};
        CHECK_MESSAGE(ui.set_state(doc) == "", p.name);
        ui.frames(2);
        const std::string svg = ui.export_svg();
        CHECK_MESSAGE(svg.find("nan") == std::string::npos, p.name);
        CHECK(count_of(svg, "<polygon") >= 800);
        const Json& row0 = p.fields["net"][0];
        if (row0[0] == row0[1] && row0[1] == row0[2] && row0[2] == row0[3]) saw_collapsed = true;
    }
    CHECK(saw_collapsed);
}

TEST_CASE("surface: the state is validated strictly and a bad document changes nothing") {
    UiHarness ui("surface");
    const Json before = ui.state();
    const auto with = [&](const char* field, Json value) {
        Json d = before;
        d[field] = std::move(value);
        return ui.set_state(d);
    };
    Json three_rows = before["net"];
    three_rows.erase(3);
    CHECK(with("net", three_rows) == "\"net\" must be 4 rows of 4 points [x, y, z]");
    Json short_row = before["net"];
    short_row[2].erase(0);
    CHECK(with("net", short_row) == "\"net\"[2] must be a row of 4 points [x, y, z]");
    Json bad_point = before["net"];
    bad_point[1][3] = {1, 2};
    CHECK(with("net", bad_point) == "\"net\"[1][3] must be three numbers [x, y, z]");
    bad_point[1][3] = {1, 2, 1e6};
    CHECK(with("net", bad_point) == "\"net\"[1][3] must have coordinates from -100 to 100");
    CHECK(with("camera", {{"yaw", 0}, {"roll", 1}}) == "\"camera\": unknown field \"roll\"");
    CHECK(with("camera", {{"pitch", 95}}).find("\"camera\": \"pitch\" must be a number from -85 to 85") == 0);
    CHECK(with("camera", {{"distance", 0.5}}).find("\"camera\": \"distance\"") == 0);
    CHECK(with("mode", "points").find("\"mode\" must be one of \"wireframe\", \"shaded\"") == 0);
    CHECK(with("u", 1.5).find("\"u\" must be a number from 0 to 1") == 0);
    CHECK(with("lines", 1).find("\"lines\" must be a whole number from 2 to 24") == 0);
    CHECK(with("color", "red") == "unknown field \"color\"");
    Json no_net = before;
    no_net.erase("net");
    CHECK(ui.set_state(no_net) == "missing field \"net\"");
    CHECK(ui.state() == before);
    // A valid camera without a target keeps the default one.
    CHECK(with("camera", {{"yaw", 120}, {"pitch", -20}, {"distance", 12}}) == "");
    CHECK(ui.state()["camera"]["yaw"] == 120.0);
}

TEST_CASE("surface: declared controls: render key, drag axis, the selected point's coordinates, camera, look at") {
    UiHarness ui("surface");
    CHECK(ui.state()["mode"] == "shaded");
    ui.type("m");
    CHECK(ui.state()["mode"] == "wireframe");
    // No selection: the coordinate fields are greyed out.
    CHECK_FALSE(ui.app().set_control("z", 1.0).ok());
    // Select P₁₂ (row 1, column 2) by clicking it, then type its z.
    const auto h = ui.handles();
    REQUIRE(h.size() == 16);
    ui.click(h[6]);
    const Json before = ui.state();
    REQUIRE(ui.app().set_control("z", -0.75).ok());
    ui.frames(1);
    const Json after = ui.state();
    CHECK(net_point(after, 1, 2) == glm::dvec3(net_point(before, 1, 2).x, net_point(before, 1, 2).y, -0.75));
    CHECK(net_point(after, 1, 1) == net_point(before, 1, 1));
    CHECK_FALSE(ui.app().set_control("x", 150).ok());  // the format's bound
    // Dragging along z ('a' cycles view plane, x, y, z) moves only z.
    ui.type("aaa");
    const auto h2 = ui.handles();
    ui.drag(h2[6], h2[6] + glm::dvec2(30, -40));
    const Json dragged = ui.state();
    CHECK(net_point(dragged, 1, 2).x == net_point(after, 1, 2).x);
    CHECK(net_point(dragged, 1, 2).y == net_point(after, 1, 2).y);
    CHECK(net_point(dragged, 1, 2).z > -0.75 + 0.05);
    // Camera sliders and the look-at button are the state's camera.
    REQUIRE(ui.app().set_control("yaw", 30).ok());
    ui.frames(1);
    CHECK(ui.state()["camera"]["yaw"] == 30.0);
    Json moved = ui.state();
    for (auto& row : moved["net"])
        for (auto& p : row) p[0] = p[0].get<double>() + 2.0;
    REQUIRE(ui.set_state(moved) == "");
    ui.type("l");
    const Json looked = ui.state();
    double lo = 1e300, hi = -1e300;
    for (const auto& row : looked["net"])
        for (const auto& p : row) {
            lo = std::min(lo, p[0].get<double>());
            hi = std::max(hi, p[0].get<double>());
        }
    CHECK(looked["camera"]["target"][0].get<double>() == doctest::Approx(0.5 * (lo + hi)));
}

TEST_CASE("surface: the description, the announcements and the mirror say the net in the state's coordinates") {
    UiHarness ui("surface");
    Json doc = ui.state();
    doc["net"][0][0] = {-1.5, -2, 0.5};
    doc["net"][3][3] = {1.5, 1.25, -0.25};
    REQUIRE(ui.set_state(doc) == "");
    ui.frames(2);
    const std::string said = ui.app().describe();
    CAPTURE(said);
    CHECK(said.find("16 control points, from P₀₀ (\u22121.50, \u22122.00, 0.50) to P₃₃ (1.50, 1.25, \u22120.25).") !=
          std::string::npos);
    CHECK(said.find(splinelab::ui::spoken_point(ui.app().handle_infos()[0].world)) == std::string::npos);

    const Json mirror = Json::parse(splinelab::ui::accessibility_json(ui.app()));
    CHECK(mirror["dimensions"] == 3);
    CHECK(mirror["points"][0]["z"] == 0.5);
    CHECK(mirror["points"][0]["value"] == "x \u22121.50, y \u22122.00, z 0.50");
    // A move with U+2212 in the text lands in the state; one beyond the
    // format's bound gets the state reader's message and changes nothing.
    const auto command = [&](const Json& c) { return splinelab::ui::run_accessibility_command(ui.app(), c.dump()); };
    CHECK(command({{"cmd", "move"}, {"index", 5}, {"x", 0.5}, {"y", "\u22120.25"}, {"z", "\u22121.5"}}) == "");
    ui.frames(1);
    CHECK(net_point(ui.state(), 1, 1) == glm::dvec3(0.5, -0.25, -1.5));
    CHECK(ui.app().take_announcement().rfind("P₁₁ moved to (0.50, \u22120.25, \u22121.50).", 0) == 0);
    const Json before = ui.state();
    CHECK(command({{"cmd", "move"}, {"index", 5}, {"x", 0}, {"y", 0}, {"z", 150}}) ==
          "\"net\"[1][1] must have coordinates from -100 to 100");
    ui.frames(1);
    CHECK(ui.state() == before);
}
