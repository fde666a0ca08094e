// The compare demo: its measurement helper (interpolation error, weakest
// continuity, locality count) against what the lecture predicts, and the demo
// driven through the real ImGui layer (families, drag, add, delete, live
// locality, degenerate input, state validation, presets).
#include <doctest/doctest.h>

#include <cmath>
#include <string>

#include "state/scenes/compare_measure.hpp"
#include "ui_harness.hpp"

using namespace splinelab::test;
using Json = splinelab::state::Json;
namespace cmp = splinelab::state::compare;

namespace {

std::vector<glm::dvec2> wave(std::size_t n) {
    std::vector<glm::dvec2> p;
    for (std::size_t i = 0; i < n; ++i) p.push_back({double(i), std::sin(1.3 * double(i)) + 0.3 * double(i % 3)});
    return p;
}

}  // namespace

// [SECTION] the measurement helper

TEST_CASE("compare measure: locality counts match the lecture (global natural, local B-spline and Catmull-Rom)") {
    const auto pts = wave(9);
    const glm::dvec2 offset(0.1, 0.1);
    for (std::size_t moved : {0u, 1u, 4u, 8u}) {
        CAPTURE(moved);
        const auto natural = cmp::measure_locality(cmp::Family::natural, pts, moved, offset);
        REQUIRE(natural);
        CHECK(natural->total == 8);
        CHECK(natural->changed == 8);  // every segment

        for (auto f : {cmp::Family::catmull_rom, cmp::Family::centripetal, cmp::Family::bspline}) {
            const auto local = cmp::measure_locality(f, pts, moved, offset);
            REQUIRE(local);
            CHECK(local->changed >= 1);
            CHECK(local->changed <= 4);
            CHECK(local->changed < local->total);
        }
        // One polynomial: the one piece changes.
        for (auto f : {cmp::Family::lagrange, cmp::Family::bezier}) {
            const auto one = cmp::measure_locality(f, pts, moved, offset);
            REQUIRE(one);
            CHECK(one->total == 1);
            CHECK(one->changed == 1);
        }
    }
    // An interior point of a uniform Catmull-Rom spline steers exactly the
    // 4 segments p(i-2)p(i-1) ... p(i+1)p(i+2); of the cubic B-spline 4 spans.
    const auto cr = cmp::measure_locality(cmp::Family::catmull_rom, pts, 4, offset);
    CHECK(cr->changed == 4);
    CHECK(cr->piece_changed == std::vector<bool>{false, false, true, true, true, true, false, false});
    const auto bs = cmp::measure_locality(cmp::Family::bspline, pts, 4, offset);
    CHECK(bs->total == 6);  // 9 points, degree 3: 6 spans
    CHECK(bs->changed == 4);
}

TEST_CASE("compare measure: interpolating families have ~0 error, Bezier and B-spline do not") {
    const auto pts = wave(7);
    for (auto f : {cmp::Family::lagrange, cmp::Family::catmull_rom, cmp::Family::centripetal, cmp::Family::natural}) {
        const auto m = cmp::measure_family(f, pts, 3);
        CAPTURE(cmp::family_info(f).id);
        REQUIRE(m.error.empty());
        CHECK(m.interpolation_error < 1e-9);
        CHECK(m.interpolates);
    }
    for (auto f : {cmp::Family::bezier, cmp::Family::bspline}) {
        const auto m = cmp::measure_family(f, pts, 3);
        CAPTURE(cmp::family_info(f).id);
        REQUIRE(m.error.empty());
        CHECK(m.interpolation_error > 0.05);
        CHECK_FALSE(m.interpolates);
    }
    // The error is a real distance: a 3-point Bezier misses its middle point by
    // a quarter of the way from the chord midpoint (B(1/2) = (p0 + 2p1 + p2)/4),
    // and the closest point of the curve is that apex here.
    const std::vector<glm::dvec2> tri = {{-1, 0}, {0, 2}, {1, 0}};
    auto bez = cmp::build_family(cmp::Family::bezier, tri);
    REQUIRE(bez);
    CHECK(cmp::interpolation_error(bez.value(), tri) == doctest::Approx(1.0).epsilon(1e-9));
}

TEST_CASE("compare measure: the weakest continuity at the joints") {
    const auto pts = wave(7);
    const auto text = [&](cmp::Family f) {
        auto c = cmp::build_family(f, pts);
        REQUIRE(c);
        return cmp::continuity_text(cmp::weakest_continuity(c.value()));
    };
    CHECK(text(cmp::Family::natural) == "C2");
    CHECK(text(cmp::Family::bspline) == "C2");
    CHECK(text(cmp::Family::catmull_rom).rfind("C1", 0) == 0);
    CHECK(text(cmp::Family::lagrange) == "C∞ (1 piece)");
    CHECK(text(cmp::Family::bezier) == "C∞ (1 piece)");
    // A polyline has corners: C0 only.
    auto poly = splinelab::piecewise_polyline(pts, false);
    REQUIRE(poly);
    const auto s = cmp::weakest_continuity(poly.value());
    CHECK(s.joints == 5);
    CHECK(s.parametric == 0);
    CHECK(cmp::continuity_text(s) == "C0");
}

TEST_CASE("compare measure: degenerate input is an error, not a crash") {
    CHECK_FALSE(cmp::build_family(cmp::Family::natural, {{0, 0}}));
    CHECK_FALSE(cmp::build_family(cmp::Family::lagrange, wave(splinelab::state::limits::kMaxCompareLagrangePoints + 1)));
    // Coincident neighbours: centripetal knots need distinct points.
    const std::vector<glm::dvec2> dup = {{0, 0}, {1, 1}, {1, 1}, {2, 0}};
    const auto m = cmp::measure_family(cmp::Family::centripetal, dup, 1);
    CHECK_FALSE(m.error.empty());
    CHECK(cmp::measure_family(cmp::Family::catmull_rom, dup, 1).error.empty());
    CHECK_FALSE(cmp::measure_locality(cmp::Family::natural, wave(4), 9, {0.1, 0}));
    for (const auto& f : cmp::all_families()) CHECK(cmp::family_from_id(f.id) == f.family);
    CHECK_FALSE(cmp::family_from_id("hermite"));
}

// [SECTION] the demo

TEST_CASE("compare: default state, family shortcuts and overlay shortcuts") {
    UiHarness ui("compare");
    Json s = ui.state();
    CHECK(s["points"].size() == 7);
    CHECK(s["families"] == Json({"lagrange", "catmull-rom", "natural", "bspline", "bezier"}));
    ui.type("3");
    CHECK(ui.state()["families"] == Json({"lagrange", "catmull-rom", "centripetal", "natural", "bspline", "bezier"}));
    ui.type("1");
    CHECK(ui.state()["families"] == Json({"catmull-rom", "centripetal", "natural", "bspline", "bezier"}));
    ui.ctrl_key(ImGuiKey_Z);
    CHECK(ui.state()["families"][0] == "lagrange");
    for (const char* key : {"polygon", "joints", "changed", "ghost", "legend"}) CHECK(ui.state()["overlays"][key] == true);
    ui.type("j");
    CHECK(ui.state()["overlays"]["joints"] == false);
    ui.type("o");
    CHECK(ui.state()["overlays"]["ghost"] == false);
    CHECK(ui.set_state(ui.state()) == "");
}

TEST_CASE("compare: drag moves one point and shows live changed-piece counts; add and delete") {
    UiHarness ui("compare", {1280, 800},
                 R"({"version":1,"demo":"compare","families":["catmull-rom","natural","bspline"],)"
                 R"("points":[[-4,0],[-3,1],[-2,0],[-1,1],[0,0],[1,1],[2,0],[3,1],[4,0]]})");
    const Json before = ui.state();
    const auto h = ui.handles();
    REQUIRE(h.size() == 9);
    // Hold the drag open and look at the legend while the point is moving.
    ui.move_to(h[4]);
    ui.press();
    for (int k = 1; k <= 6; ++k) ui.move_to(h[4] + glm::dvec2(0, -8.0 * k));
    const std::string live = ui.export_svg();
    CHECK(live.find("Catmull-Rom, uniform: 4 of 8 pieces changed") != std::string::npos);
    CHECK(live.find("Natural cubic: 8 of 8 pieces changed") != std::string::npos);
    CHECK(live.find("Cubic B-spline (open-uniform): 4 of 6 pieces changed") != std::string::npos);
    ui.release();
    const Json after = ui.state();
    CHECK(point(after, 4).y > point(before, 4).y + 0.1);
    for (std::size_t i = 0; i < 9; ++i)
        if (i != 4) CHECK(point(after, i) == point(before, i));
    // After the drag the legend has no counts.
    CHECK(ui.export_svg().find("pieces changed") == std::string::npos);

    ui.double_click(ui.empty_canvas_point());
    CHECK(ui.state()["points"].size() == 10);
    ui.click(ui.handles()[0], 1);
    CHECK(ui.state()["points"].size() == 9);
}

TEST_CASE("compare: degenerate scenes keep running") {
    UiHarness ui("compare");
    CHECK(ui.set_state(Json{{"version", 1}, {"demo", "compare"}, {"points", {{0, 0}}}}) == "");
    ui.frames(3);
    CHECK(ui.state()["points"].size() == 1);
    // Coincident points: centripetal Catmull-Rom is off, the others draw.
    CHECK(ui.set_state(Json{{"version", 1}, {"demo", "compare"}, {"points", {{0, 0}, {1, 1}, {1, 1}, {2, 0}}},
                            {"families", {"centripetal", "natural"}}}) == "");
    const std::string svg = ui.export_svg();
    CHECK(svg.find("Catmull-Rom, centripetal: off") != std::string::npos);
    CHECK(svg.find(">Natural cubic<") != std::string::npos);
    // No family at all.
    CHECK(ui.set_state(Json{{"version", 1}, {"demo", "compare"}, {"points", {{0, 0}, {1, 1}}},
                            {"families", Json::array()}}) == "");
    ui.frames(2);
    CHECK(ui.state()["families"].empty());
    // Many points: Lagrange is switched off by its point limit, the rest stay fast.
    Json many = {{"version", 1}, {"demo", "compare"}, {"points", Json::array()}};
    for (int i = 0; i < 400; ++i) many["points"].push_back({i * 0.05, std::sin(i * 0.3)});
    CHECK(ui.set_state(many) == "");
    CHECK(ui.export_svg().find("Lagrange (equispaced): off") != std::string::npos);
}

TEST_CASE("compare: strict validation names the field") {
    UiHarness ui("compare");
    const Json before = ui.state();
    const auto with = [](Json extra) {
        Json d = {{"version", 1}, {"demo", "compare"}, {"points", {{0, 0}, {1, 1}}}};
        d.update(extra);
        return d;
    };
    CHECK(ui.set_state(with({{"familes", Json::array()}})) == "unknown field \"familes\"");
    CHECK(ui.set_state(with({{"families", "natural"}})) == "\"families\" must be an array of family names");
    CHECK(ui.set_state(with({{"families", {"natural", "hermite"}}})).find("\"families\"[1] must be one of") == 0);
    CHECK(ui.set_state(with({{"families", {"natural", 3}}})).find("\"families\"[1] must be one of") == 0);
    CHECK(ui.set_state(with({{"families", {"natural", "natural"}}})) == "\"families\" lists \"natural\" twice");
    CHECK(ui.set_state(with({{"points", Json::array()}})) == "\"points\" must hold at least 1 point");
    CHECK(ui.set_state(with({{"points", {{0, "a"}}}})).find("\"points\"[0]") == 0);
    CHECK(ui.state() == before);
}

TEST_CASE("compare: every preset loads") {
    UiHarness ui("compare");
    const auto presets = demo_info("compare").presets;
    REQUIRE(presets.size() >= 4);
    for (const auto& p : presets) {
        const Json d = scene_doc("compare", p.fields);
        CHECK_MESSAGE(ui.set_state(d) == "", p.name);
        ui.frames(2);
        CHECK(ui.state()["families"] == p.fields["families"]);
        CHECK(ui.state()["points"].size() == p.fields["points"].size());
    }
}

TEST_CASE("compare: families are declared controls with keys 1-6, and the desiderata are a result table") {
    UiHarness ui("compare", {1280, 800},
                 R"({"version":1,"demo":"compare","families":["catmull-rom","natural","bspline"],)"
                 R"("points":[[-4,0],[-3,1],[-2,0],[-1,1],[0,0],[1,1],[2,0],[3,1],[4,0]]})");
    const auto table = [&ui](const std::string& id) {
        for (const auto& t : ui.app().demo().tables())
            if (t.id == id) return t;
        return splinelab::ui::ResultTable{};
    };
    ui.frames(2);
    auto d = table("desiderata");
    REQUIRE(d.rows.size() == 3);
    CHECK(d.columns == std::vector<std::string>{"Family", "Through?", "Joints", "Local?"});
    // Moving the middle point P4: Catmull-Rom changes 4 of 8 segments, the
    // natural spline all 8, the B-spline 4 of its 6 spans (as measured above).
    CHECK(d.rows[0] == std::vector<std::string>{cmp::family_info(cmp::Family::catmull_rom).short_label, "yes",
                                                d.rows[0][2], "4/8"});
    CHECK(d.rows[1][3] == "8/8");
    CHECK(d.rows[1][2] == "C2");
    CHECK(d.rows[2][1].rfind("no, ", 0) == 0);
    CHECK(d.rows[2][3] == "4/6");
    CHECK(table("live").rows.empty());  // no drag, no live table

    REQUIRE(ui.app().set_control("bezier", 1).ok());
    ui.frames(1);
    CHECK(ui.state()["families"] == Json({"catmull-rom", "natural", "bspline", "bezier"}));
    CHECK(table("desiderata").rows.size() == 4);
    ui.type("6");
    CHECK(ui.state()["families"] == Json({"catmull-rom", "natural", "bspline"}));

    // During a drag the live counts are a table too.
    const auto h = ui.handles();
    ui.move_to(h[4]);
    ui.press();
    for (int k = 1; k <= 4; ++k) ui.move_to(h[4] + glm::dvec2(0, -8.0 * k));
    const auto live = table("live");
    ui.release();
    REQUIRE(live.rows.size() == 3);
    CHECK(live.rows[0] == std::vector<std::string>{cmp::family_info(cmp::Family::catmull_rom).short_label, "4", "8"});
    CHECK(live.rows[1][1] == "8");
}
