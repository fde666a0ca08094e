// The Bezier demo driven through the real ImGui layer: drag, add, delete,
// overlay shortcuts, undo/redo, stacked-point cycling, bad state, SVG export.
#include <doctest/doctest.h>

#include <algorithm>
#include <memory>

#include "math/bezier.hpp"
#include "ui/demo.hpp"
#include "ui_harness.hpp"

using namespace splinelab::test;
using Json = splinelab::state::Json;

TEST_CASE("bezier: drag moves exactly the grabbed point, in world units (y up)") {
    UiHarness ui("bezier");
    const Json before = ui.state();
    const auto h = ui.handles();
    REQUIRE(h.size() == 4);
    ui.drag(h[1], h[1] + glm::dvec2(60, 40));
    const Json after = ui.state();
    const glm::dvec2 d = point(after, 1) - point(before, 1);
    CHECK(d.x > 0.05);
    CHECK(d.y < -0.05);  // screen down is world down
    CHECK(std::abs(d.x / d.y + 1.5) < 1e-6);  // the same 60:40 ratio, mirrored
    for (std::size_t i : {0u, 2u, 3u}) CHECK(point(after, i) == point(before, i));
    CHECK(glm::length(ui.handles()[1] - (h[1] + glm::dvec2(60, 40))) < 0.5);
}

TEST_CASE("bezier: double-click adds a point, right-click deletes one, and both undo") {
    UiHarness ui("bezier");
    ui.double_click(ui.empty_canvas_point());
    CHECK(ui.state()["points"].size() == 5);
    const auto h = ui.handles();
    ui.click(h[2], 1);
    CHECK(ui.state()["points"].size() == 4);
    ui.ctrl_key(ImGuiKey_Z);
    CHECK(ui.state()["points"].size() == 5);
    ui.ctrl_key(ImGuiKey_Z);
    CHECK(ui.state()["points"].size() == 4);
    ui.ctrl_key(ImGuiKey_Z, true);  // redo
    CHECK(ui.state()["points"].size() == 5);
}

TEST_CASE("bezier: overlay shortcuts toggle the state's overlays, and a drag is one undo step") {
    UiHarness ui("bezier");
    CHECK(ui.state()["overlays"]["hull"] == true);
    ui.type("h");
    CHECK(ui.state()["overlays"]["hull"] == false);
    const Json before_drag = ui.state();
    const auto h = ui.handles();
    ui.drag(h[0], h[0] + glm::dvec2(30, 0), 10);
    CHECK(point(ui.state(), 0) != point(before_drag, 0));
    ui.ctrl_key(ImGuiKey_Z);
    CHECK(ui.state() == before_drag);
    ui.ctrl_key(ImGuiKey_Z);
    CHECK(ui.state()["overlays"]["hull"] == true);
}

TEST_CASE("bezier: clicking again on stacked points cycles to the one underneath") {
    UiHarness ui("bezier", {1280, 800},
                 R"({"version":1,"demo":"bezier","points":[[0,0],[1,1],[1,1],[2,0]]})");
    const auto h = ui.handles();
    REQUIRE(glm::length(h[1] - h[2]) < 1e-9);
    ui.click(h[1]);          // takes the nearest (the first of the two)
    ui.drag(h[1], h[1] + glm::dvec2(0, -50));  // clicking the same spot again takes the other one
    const Json s = ui.state();
    const bool one_moved = (point(s, 1) == glm::dvec2(1, 1)) != (point(s, 2) == glm::dvec2(1, 1));
    CHECK(one_moved);
    CHECK(point(s, 2) != glm::dvec2(1, 1));  // the second click went to the point underneath
}

TEST_CASE("bezier: a bad state is refused with a message and changes nothing") {
    UiHarness ui("bezier");
    const Json before = ui.state();
    CHECK(ui.set_state(Json{{"version", 1}, {"demo", "bezier"}, {"points", Json::array()}}) ==
          "\"points\" must hold at least 1 point");
    CHECK(ui.set_state(Json{{"version", 1}, {"demo", "bezier"}, {"points", {{0, 0}}}, {"tension", 1}}) ==
          "unknown field \"tension\"");
    CHECK(ui.set_state(Json{{"version", 2}, {"demo", "bezier"}}).find("unsupported state version 2") == 0);
    CHECK(ui.set_state(Json{{"version", 1}, {"demo", "bezier"}, {"points", {{0, 0}}}, {"overlays", {{"hull", 3}}}}) ==
          "overlay \"hull\" must be true or false");
    CHECK(ui.state() == before);
}

TEST_CASE("bezier: exporting SVG records the figure that is drawn") {
    UiHarness ui("bezier");
    ui.app().take_requests();
    ui.app().export_svg();
    ui.frames(1);
    const auto requests = ui.app().take_requests();
    REQUIRE(requests.files.size() == 1);
    const auto& svg = requests.files[0];
    CHECK(svg.filename == "splinelab-bezier.svg");
    CHECK(svg.bytes.find("<svg xmlns=\"http://www.w3.org/2000/svg\"") != std::string::npos);
    // 4 control points + the de Casteljau points of a cubic (3 + 2 + 1) + p(t).
    CHECK(count_of(svg.bytes, "<circle") == 4 + 6 + 1);
    CHECK(count_of(svg.bytes, "<text") >= 5);  // P0..P3 and p(t)
    CHECK(count_of(svg.bytes, "<polyline") >= 4);  // curve, dashed polygon, two construction levels
    // Turning the construction off removes its points from the next figure.
    ui.type("c");
    CHECK(count_of(ui.export_svg(), "<circle") == 4 + 1);
}

// ---- splitting and degree elevation (one curve)

namespace {
using splinelab::BezierCurve;
using splinelab::BezierSpline;

std::vector<glm::dvec2> points_of(const Json& s) {
    std::vector<glm::dvec2> out;
    for (std::size_t i = 0; i < s["points"].size(); ++i) out.push_back(point(s, i));
    return out;
}

BezierCurve<glm::dvec2> curve_of(const Json& s) { return BezierCurve<glm::dvec2>::from_points(points_of(s)).value(); }

// World <-> screen from two handles (the view is a uniform scale with y up).
struct ScreenMap {
    glm::dvec2 origin;
    double scale;
    glm::dvec2 to_screen(glm::dvec2 w) const { return origin + scale * glm::dvec2(w.x, -w.y); }
};
ScreenMap screen_map(UiHarness& ui, std::size_t a, std::size_t b) {
    const auto h = ui.handles();
    const auto pts = points_of(ui.state());
    const double scale = (h[b].x - h[a].x) / (pts[b].x - pts[a].x);
    return {h[a] - scale * glm::dvec2(pts[a].x, -pts[a].y), scale};
}

Json spline_doc(const Json& fields) {
    Json d = fields;
    d["version"] = 1;
    d["demo"] = "bezier";
    return d;
}

const char* kSpline =
    R"({"version":1,"demo":"bezier","spline":true,"t":0.5,
        "points":[[-4,-1],[-3.5,1],[-2.8,1.5],[-2,1],[-1.2,0.5],[-0.6,-1.2],[0,-1],[1.2,-0.6],[1.6,0.6],[2,1.5],
                  [2.8,1.2],[3.5,-0.5],[4,0.5]],
        "joints":["smooth","smooth","aligned","corner","smooth"]})";
}  // namespace

TEST_CASE("bezier: 'e' elevates the degree: one more control point, the same curve") {
    UiHarness ui("bezier");
    const auto before = curve_of(ui.state());
    ui.type("e");
    const Json s = ui.state();
    REQUIRE(s["points"].size() == 5);
    const auto after = curve_of(s);
    CHECK(after.degree() == 4);
    for (double t : {0.0, 0.2, 0.5, 0.77, 1.0}) CHECK(glm::length(after.evaluate(t) - before.evaluate(t)) < 1e-12);
    ui.type("e");
    CHECK(ui.state()["points"].size() == 6);
    ui.ctrl_key(ImGuiKey_Z);
    CHECK(ui.state()["points"].size() == 5);
}

TEST_CASE("bezier: keeping a half replaces the curve by its part on [0,t] or [t,1]") {
    UiHarness ui("bezier");
    const double t = ui.state()["t"].get<double>();
    REQUIRE(t == doctest::Approx(0.4));
    const auto whole = curve_of(ui.state());
    ui.type("l");
    const auto left = curve_of(ui.state());
    CHECK(left.degree() == 3);
    for (double s : {0.0, 0.3, 0.6, 1.0}) CHECK(glm::length(left.evaluate(s) - whole.evaluate(t * s)) < 1e-12);
    ui.ctrl_key(ImGuiKey_Z);
    CHECK(glm::length(curve_of(ui.state()).evaluate(0.9) - whole.evaluate(0.9)) < 1e-12);
    ui.type("r");
    const auto right = curve_of(ui.state());
    for (double s : {0.0, 0.3, 0.6, 1.0})
        CHECK(glm::length(right.evaluate(s) - whole.evaluate(t + (1 - t) * s)) < 1e-12);
}

TEST_CASE("bezier: the split overlay draws both halves' control polygons") {
    UiHarness ui("bezier");
    const std::size_t circles = count_of(ui.export_svg(), "<circle");
    ui.type("s");
    CHECK(ui.state()["overlays"]["split"] == true);
    const std::string svg = ui.export_svg();
    CHECK(count_of(svg, "<circle") == circles + 8);  // 4 + 4 control points of the halves
    CHECK(svg.find("[0, t]") != std::string::npos);
    CHECK(svg.find("[t, 1]") != std::string::npos);
}

TEST_CASE("bezier: '2' turns the curve into a two-segment spline joined at p(t)") {
    UiHarness ui("bezier");
    const auto whole = curve_of(ui.state());
    ui.type("2");
    const Json s = ui.state();
    REQUIRE(s["spline"] == true);
    REQUIRE(s["points"].size() == 7);
    CHECK(s["joints"] == Json({"smooth", "aligned", "smooth"}));
    CHECK(s["t"].get<double>() == doctest::Approx(1.0));
    auto demo = make_demo("bezier");
    REQUIRE(load(*demo, s) == "");
    const auto path = demo->inspected_curve();
    REQUIRE(path);
    for (double u : {0.0, 0.5, 1.0}) CHECK(glm::length(path->position(u) - whole.evaluate(0.4 * u)) < 1e-12);
    for (double u : {1.25, 1.5, 2.0})
        CHECK(glm::length(path->position(u) - whole.evaluate(0.4 + 0.6 * (u - 1))) < 1e-12);
    const auto joints = path->joints();
    REQUIRE(joints.size() == 1);
    CHECK(joints[0].continuity.g1);
    CHECK_FALSE(joints[0].continuity.c1);  // t = 0.4: the halves run at different speeds
    // A quartic cannot become cubic segments: nothing happens.
    ui.ctrl_key(ImGuiKey_Z);
    ui.type("e2");
    CHECK(ui.state().value("spline", false) == false);
    CHECK(ui.state()["points"].size() == 5);
}

// ---- spline mode

TEST_CASE("bezier spline: the measured continuity at each joint matches its joint type") {
    auto demo = make_demo("bezier");
    REQUIRE(load(*demo, Json::parse(kSpline)) == "");
    const auto path = demo->inspected_curve();
    REQUIRE(path);
    const auto joints = path->joints();
    REQUIRE(joints.size() == 3);
    CHECK(joints[0].continuity.c1);  // A1 smooth
    CHECK(joints[1].continuity.g1);  // A2 aligned
    CHECK_FALSE(joints[1].continuity.c1);
    CHECK(joints[2].continuity.c0);  // A3 corner
    CHECK_FALSE(joints[2].continuity.g1);
    CHECK(demo->handles(splinelab::ui::Overlays(demo_info("bezier").overlays)).size() == 13);
}

TEST_CASE("bezier spline: dragging a handle keeps its joint's rule, dragging an anchor carries its handles") {
    UiHarness ui("bezier", {1280, 800}, kSpline);
    const Json start = ui.state();
    auto h = ui.handles();
    REQUIRE(h.size() == 13);
    // Smooth A1 (point 3): its out-handle (4) mirrors the dragged in-handle (2).
    ui.drag(h[2], h[2] + glm::dvec2(-30, -25));
    Json s = ui.state();
    CHECK(point(s, 2) != point(start, 2));
    CHECK(glm::length(point(s, 4) - (2.0 * point(s, 3) - point(s, 2))) < 1e-12);
    // Aligned A2 (point 6): the out-handle (7) turns opposite, keeping its length.
    h = ui.handles();
    const double out_length = glm::length(point(s, 7) - point(s, 6));
    ui.drag(h[5], h[5] + glm::dvec2(0, 40));
    s = ui.state();
    const glm::dvec2 in = point(s, 5) - point(s, 6), out = point(s, 7) - point(s, 6);
    CHECK(glm::length(out) == doctest::Approx(out_length));
    CHECK(std::abs(in.x * out.y - in.y * out.x) < 1e-9);  // collinear
    CHECK(glm::dot(in, out) < 0);                          // on opposite sides
    // Corner A3 (point 9): the other handle (10) stays.
    h = ui.handles();
    const Json before_corner = ui.state();
    ui.drag(h[8], h[8] + glm::dvec2(20, 20));
    s = ui.state();
    CHECK(point(s, 8) != point(before_corner, 8));
    CHECK(point(s, 10) == point(before_corner, 10));
    // Anchor A1 moves with both handles.
    h = ui.handles();
    const Json before_anchor = ui.state();
    ui.drag(h[3], h[3] + glm::dvec2(40, 0));
    s = ui.state();
    const glm::dvec2 shift = point(s, 3) - point(before_anchor, 3);
    CHECK(shift.x > 0.05);
    for (std::size_t i : {2u, 4u}) CHECK(glm::length(point(s, i) - point(before_anchor, i) - shift) < 1e-12);
    CHECK(point(s, 6) == point(before_anchor, 6));
}

TEST_CASE("bezier spline: select an anchor, then 'j' cycles its joint type and enforces it") {
    UiHarness ui("bezier", {1280, 800}, kSpline);
    const auto h = ui.handles();
    ui.click(h[9]);  // A3, a corner
    ui.type("j");
    Json s = ui.state();
    CHECK(s["joints"][3] == "aligned");
    glm::dvec2 in = point(s, 8) - point(s, 9), out = point(s, 10) - point(s, 9);
    CHECK(std::abs(in.x * out.y - in.y * out.x) < 1e-9);
    CHECK(glm::dot(in, out) < 0);
    ui.type("j");
    s = ui.state();
    CHECK(s["joints"][3] == "smooth");
    CHECK(glm::length(point(s, 8) - (2.0 * point(s, 9) - point(s, 10))) < 1e-12);
    ui.type("j");
    CHECK(ui.state()["joints"][3] == "corner");
    ui.ctrl_key(ImGuiKey_Z);
    CHECK(ui.state()["joints"][3] == "smooth");
    // A selected handle selects its anchor; an end of the open path has no joint to cycle.
    ui.click(ui.handles()[1]);
    const Json before = ui.state();
    ui.type("j");
    CHECK(ui.state()["joints"] == before["joints"]);
}

TEST_CASE("bezier spline: double-click on the path inserts an anchor without changing the shape") {
    UiHarness ui("bezier", {1280, 800}, kSpline);
    auto old_demo = make_demo("bezier");
    REQUIRE(load(*old_demo, Json::parse(kSpline)) == "");
    const auto old_path = old_demo->inspected_curve().value();
    const ScreenMap map = screen_map(ui, 0, 12);
    const glm::dvec2 on_path = old_path.position(0.5);  // middle of segment 0
    ui.double_click(map.to_screen(on_path));
    const Json s = ui.state();
    REQUIRE(s["points"].size() == 16);
    CHECK(s["joints"].size() == 6);
    CHECK(glm::length(point(s, 3) - on_path) < 3.0 / map.scale);  // the new anchor A1
    auto new_demo = make_demo("bezier");
    REQUIRE(load(*new_demo, s) == "");
    const auto new_path = new_demo->inspected_curve().value();
    // Every old point is on the new path: sample the new one densely and compare.
    for (double u = 0.0; u <= 4.0; u += 0.125) {
        double best = 1e9;
        for (double v = 0.0; v <= 5.0; v += 1.0 / 2048) best = std::min(best, glm::length(new_path.position(v) - old_path.position(u)));
        CHECK(best < 5e-3);
    }
    CHECK(glm::length(new_path.position(5.0) - old_path.position(4.0)) < 1e-12);
}

TEST_CASE("bezier spline: double-click off the path appends an anchor, right-click deletes one") {
    UiHarness ui("bezier", {1280, 800}, kSpline);
    const ScreenMap map = screen_map(ui, 0, 12);
    ui.double_click(map.to_screen({3.5, -2.5}));
    Json s = ui.state();
    REQUIRE(s["points"].size() == 16);
    CHECK(glm::length(point(s, 15) - glm::dvec2(3.5, -2.5)) < 3.0 / map.scale);
    CHECK(s["joints"].size() == 6);
    // Right-click on a handle: nothing; on an anchor: it goes with its handles.
    auto h = ui.handles();
    ui.click(h[4], 1);
    CHECK(ui.state()["points"].size() == 16);
    ui.click(h[6], 1);  // A2
    s = ui.state();
    REQUIRE(s["points"].size() == 13);
    CHECK(s["joints"] == Json({"smooth", "smooth", "corner", "smooth", "smooth"}));
    CHECK(point(s, 6) == point(Json::parse(kSpline), 9));  // A3 took A2's place
    ui.ctrl_key(ImGuiKey_Z);
    CHECK(ui.state()["points"].size() == 16);
}

TEST_CASE("bezier spline: a closed path measures its seam, and bad spline states are refused") {
    auto demo = make_demo("bezier");
    Json circle;
    for (const auto& p : demo_info("bezier").presets)
        if (p.name == "Spline: closed circle") circle = p.fields;
    REQUIRE(!circle.is_null());
    UiHarness ui("bezier");
    REQUIRE(ui.set_state(spline_doc(circle)) == "");
    CHECK(ui.handles().size() == 12);
    REQUIRE(load(*demo, circle) == "");
    const auto joints = demo->inspected_curve()->joints();
    REQUIRE(joints.size() == 4);  // three inner joints and the seam
    for (const auto& j : joints) CHECK(j.continuity.c1);

    const Json before = ui.state();
    Json bad = Json::parse(kSpline);
    bad["points"].erase(bad["points"].size() - 1);
    CHECK(ui.set_state(bad).find("open Bezier spline needs 3k+1 points") != std::string::npos);
    bad = Json::parse(kSpline);
    bad["joints"].erase(0);
    CHECK(ui.set_state(bad) == "\"joints\" must have one entry per anchor (5), got 4");
    bad = Json::parse(kSpline);
    bad["joints"][2] = "round";
    CHECK(ui.set_state(bad).find("\"joints[2]\" must be one of") == 0);
    CHECK(ui.state() == before);

    // Valid documents that the demo shows otherwise than written load, and
    // the notice says how: u past the path's end, a path's fields on one curve.
    bad = Json::parse(kSpline);
    bad["t"] = 4.5;
    REQUIRE(ui.set_state(bad) == "");
    CHECK(ui.state()["t"] == 4.0);
    CHECK(ui.app().visible_notice().find("t = 4.50 lies outside the curve's parameter range") != std::string::npos);
    REQUIRE(ui.set_state(Json{{"version", 1}, {"demo", "bezier"}, {"points", {{0, 0}, {1, 1}}}, {"joints", {"smooth"}}}) == "");
    CHECK_FALSE(ui.state().contains("joints"));
    CHECK(ui.app().visible_notice().find("its \"joints\" and \"closed\" are not used") != std::string::npos);
}

TEST_CASE("bezier: degenerate scenes keep running, and every preset loads") {
    UiHarness ui("bezier");
    CHECK(ui.set_state(Json{{"version", 1}, {"demo", "bezier"}, {"points", {{1, 1}, {1, 1}, {1, 1}}}}) == "");
    ui.frames(3);
    ui.type("els2");
    CHECK(ui.state()["points"].size() >= 3);
    CHECK(ui.set_state(Json{{"version", 1}, {"demo", "bezier"}, {"points", {{1, 1}}}}) == "");
    ui.type("e");
    CHECK(ui.state()["points"].size() == 2);
    Json collapsed = Json::parse(kSpline);
    for (std::size_t i = 0; i < 4; ++i) collapsed["points"][i] = {0, 0};
    CHECK(ui.set_state(collapsed) == "");
    ui.frames(3);
    ui.double_click(ui.empty_canvas_point());
    ui.frames(2);
    for (const auto& p : demo_info("bezier").presets) {
        CAPTURE(p.name);
        CHECK(ui.set_state(spline_doc(p.fields)) == "");
        ui.frames(2);
    }
}

TEST_CASE("bezier: the declared buttons and keys act in their own mode only") {
    UiHarness ui("bezier");
    auto& app = ui.app();
    REQUIRE(app.set_control("add_point", 1).ok());
    CHECK(ui.state()["points"].size() == 5);
    REQUIRE(app.set_control("delete_point", 1).ok());
    CHECK(ui.state()["points"].size() == 4);
    CHECK_FALSE(app.set_control("insert_anchor", 1).ok());  // a spline-path command
    ui.type("ij");
    CHECK(ui.state()["points"].size() == 4);

    REQUIRE(app.set_control("mode", 1).ok());
    ui.frames(1);
    Json s = ui.state();
    REQUIRE(s["spline"] == true);
    const std::size_t points = s["points"].size();
    CHECK_FALSE(app.set_control("elevate", 1).ok());  // a one-curve command
    ui.type("elr2");
    CHECK(ui.state()["points"].size() == points);
    ui.type("i");  // one anchor more: itself and its two handles
    CHECK(ui.state()["points"].size() == points + 3);
    CHECK(app.set_control("joint", 2).ok());  // the new anchor is selected
    REQUIRE(app.set_control("mode", 0).ok());
    CHECK(ui.state().value("spline", false) == false);
    CHECK(ui.state()["points"].size() == 4);  // the curve of the other mode is kept
}
