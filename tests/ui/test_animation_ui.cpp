// The keyframe animation demo: the timing helper against closed forms
// (constant speed, velocity jumps at the corners of a linear path), and the
// demo driven through the real ImGui layer (drag, add, delete, overlays,
// state validation, presets, a degenerate scene).
#include <doctest/doctest.h>

#include <cmath>
#include <regex>

#include <glm/gtc/constants.hpp>

#include "ui/demo.hpp"
#include "math/keyframe_motion.hpp"
#include "cell_number.hpp"
#include "ui_harness.hpp"

using namespace splinelab::test;
using Json = splinelab::state::Json;
namespace anim = splinelab::anim;

namespace {

const std::vector<glm::dvec2> kUneven = {{-4, -1}, {-3.2, 0.6}, {-2.6, 1.2}, {0, 1.5}, {3.5, 0.5}, {4, -1.5}};

anim::KeyframeMotion motion(anim::Interpolation i, anim::Timing t, double duration = 6.0,
                            const std::vector<glm::dvec2>& keys = kUneven) {
    auto m = anim::KeyframeMotion::build(keys, i, t, duration);
    REQUIRE(m.ok());
    return m.value();
}

// Interior speeds of a tabulated motion: the ends use shifted stencils.
std::pair<double, double> speed_range(const anim::MotionTable& table) {
    double lo = 1e300, hi = 0.0;
    for (std::size_t k = 1; k + 1 < table.samples.size(); ++k) {
        const double s = glm::length(table.samples[k].velocity);
        lo = std::min(lo, s);
        hi = std::max(hi, s);
    }
    return {lo, hi};
}

// Where the particle is drawn in the canvas (SVG coordinates): the circle of
// the particle's radius (9 px + outline at scale 1).
std::vector<glm::dvec2> particle_in_svg(UiHarness& ui) {
    const std::string svg = ui.export_svg();
    CHECK(svg.find("nan") == std::string::npos);
    std::vector<glm::dvec2> out;
    const std::regex circle("<circle cx=\"([-0-9.e]+)\" cy=\"([-0-9.e]+)\" r=\"9.75\"");
    for (auto it = std::sregex_iterator(svg.begin(), svg.end(), circle); it != std::sregex_iterator(); ++it)
        out.push_back({splinelab::test::cell_number((*it)[1]), splinelab::test::cell_number((*it)[2])});
    return out;
}

}  // namespace

TEST_CASE("animation timing: arc length gives constant speed L/T, uniform timing does not") {
    for (auto interp : {anim::Interpolation::CatmullRom, anim::Interpolation::Natural, anim::Interpolation::Linear}) {
        const auto m = motion(interp, anim::Timing::ArcLength);
        const auto table = anim::tabulate_motion(m, 240);
        const auto [lo, hi] = speed_range(table);
        const double expected = m.length() / m.duration();
        // The exact speed |p'| u̇ is L/T up to the arc-length table's accuracy.
        CHECK(hi <= expected * (1.0 + 1e-6));
        CHECK(lo >= expected * (1.0 - 1e-6));
        // Most samples are much closer than that.
        CHECK(glm::length(table.samples[120].velocity) == doctest::Approx(expected).epsilon(0.005));
    }
    const auto uniform = anim::tabulate_motion(motion(anim::Interpolation::CatmullRom, anim::Timing::Uniform), 240);
    const auto [lo, hi] = speed_range(uniform);
    CHECK(hi / lo > 2.0);  // long and short segments take the same time
}

TEST_CASE("animation timing: the polyline's length and key times are the closed forms") {
    const auto m = motion(anim::Interpolation::Linear, anim::Timing::ArcLength, 4.0);
    std::vector<double> cumulative{0.0};
    for (std::size_t i = 1; i < kUneven.size(); ++i)
        cumulative.push_back(cumulative.back() + glm::length(kUneven[i] - kUneven[i - 1]));
    CHECK(m.length() == doctest::Approx(cumulative.back()).epsilon(1e-9));
    for (std::size_t i = 0; i < kUneven.size(); ++i) {
        CHECK(m.key_time(i) == doctest::Approx(4.0 * cumulative[i] / cumulative.back()).epsilon(1e-9));
        CHECK(glm::length(m.position(m.key_time(i)) - kUneven[i]) < 1e-7);
    }
    // Ease: the distance covered follows (1 - cos(pi x)) / 2.
    const auto e = motion(anim::Interpolation::Linear, anim::Timing::Ease, 4.0);
    const double t = e.key_time(3);
    CHECK(0.5 * (1.0 - std::cos(glm::pi<double>() * t / 4.0)) == doctest::Approx(cumulative[3] / cumulative.back()).epsilon(1e-9));
    // Uniform: every segment takes T / n.
    const auto u = motion(anim::Interpolation::Linear, anim::Timing::Uniform, 4.0);
    CHECK(u.key_time(2) == doctest::Approx(4.0 * 2.0 / 5.0));
}

TEST_CASE("animation timing: linear interpolation jumps in velocity at a key, Catmull-Rom does not") {
    const double T = 5.0, n = double(kUneven.size() - 1);
    const auto lin = motion(anim::Interpolation::Linear, anim::Timing::Uniform, T);
    const double t1 = lin.key_time(2);
    const auto before = lin.sample_at(t1 - 0.05, 0.01), after = lin.sample_at(t1 + 0.05, 0.01);
    // Uniform timing: v = (K(i+1) - K(i)) * n / T on segment i.
    const glm::dvec2 v_before = (kUneven[2] - kUneven[1]) * n / T, v_after = (kUneven[3] - kUneven[2]) * n / T;
    CHECK(glm::length(before.velocity - v_before) < 1e-9);
    CHECK(glm::length(after.velocity - v_after) < 1e-9);
    CHECK(glm::length(lin.sample_at(t1 - 0.3, 0.01).acceleration) < 1e-6);  // straight: no acceleration
    // Across the key the second difference is |Δv| / h: a spike that grows as h shrinks.
    const double jump = glm::length(v_after - v_before);
    CHECK(glm::length(lin.sample_at(t1, 0.01).acceleration) == doctest::Approx(jump / 0.01).epsilon(1e-6));
    CHECK(glm::length(lin.sample_at(t1, 0.001).acceleration) == doctest::Approx(jump / 0.001).epsilon(1e-6));
    CHECK(anim::tabulate_motion(lin, 240).velocity_jumps);

    const auto cr = motion(anim::Interpolation::CatmullRom, anim::Timing::Uniform, T);
    const double k = cr.key_time(2);
    const auto b = cr.sample_at(k - 0.002, 0.0005), a = cr.sample_at(k + 0.002, 0.0005);
    CHECK(glm::length(a.velocity - b.velocity) < 0.02 * glm::length(a.velocity));
    CHECK_FALSE(anim::tabulate_motion(cr, 240).velocity_jumps);
    CHECK_FALSE(anim::tabulate_motion(motion(anim::Interpolation::Natural, anim::Timing::Ease, T), 240)
                    .velocity_jumps);
}

TEST_CASE("animation timing: the exact velocity and acceleration agree with finite differences away from keys") {
    const double T = 6.0, h = 1e-3;
    for (auto interp : {anim::Interpolation::Linear, anim::Interpolation::CatmullRom, anim::Interpolation::Natural})
        for (auto timing : {anim::Timing::Uniform, anim::Timing::ArcLength, anim::Timing::Ease}) {
            const auto m = motion(interp, timing, T);
            const double scale = anim::tabulate_motion(m, 240).acceleration_scale;
            int compared = 0;
            for (int k = 1; k < 120; ++k) {
                const double t = T * k / 120.0;
                bool near_key = false;
                for (std::size_t j = 0; j <= m.segments(); ++j) near_key = near_key || std::abs(t - m.key_time(j)) < 4 * h;
                if (near_key) continue;
                const auto exact = m.exact_at(t), fd = m.sample_at(t, h);
                CAPTURE(int(interp));
                CAPTURE(int(timing));
                CAPTURE(t);
                CHECK(glm::length(exact.position - fd.position) < 1e-12);
                CHECK(glm::length(exact.velocity - fd.velocity) < 1e-4 * std::max(1.0, glm::length(exact.velocity)));
                CHECK(glm::length(exact.acceleration - fd.acceleration) < 2e-3 * std::max(1.0, scale));
                ++compared;
            }
            CHECK(compared > 60);
        }
    // Closed form: uniform timing on a straight 2-key line is at rest in a,
    // and ease on it has a = L e''(x)/T² along the line, e'' = (π²/2) cos πx.
    const auto line = motion(anim::Interpolation::Linear, anim::Timing::Ease, 2.0, {{0, 0}, {3, 0}});
    const double pi = glm::pi<double>();
    for (double t : {0.2, 0.7, 1.5}) {
        const auto s = line.exact_at(t);
        CHECK(s.acceleration.x == doctest::Approx(3.0 * 0.5 * pi * pi * std::cos(pi * t / 2.0) / 4.0).epsilon(1e-9));
        CHECK(s.velocity.x == doctest::Approx(3.0 * 0.5 * pi * std::sin(pi * t / 2.0) / 2.0).epsilon(1e-9));
        CHECK(s.acceleration.y == doctest::Approx(0.0));
    }
    CHECK(glm::length(motion(anim::Interpolation::Linear, anim::Timing::Uniform, 2.0, {{0, 0}, {3, 0}}).exact_at(0.5).acceleration) == 0.0);
}

TEST_CASE("animation timing: keys at one spot stand still instead of failing") {
    const std::vector<glm::dvec2> same = {{1, 1}, {1, 1}, {1, 1}};
    auto m = anim::KeyframeMotion::build(same, anim::Interpolation::Natural, anim::Timing::ArcLength, 3.0);
    REQUIRE(m.ok());
    CHECK(m->length() == 0.0);
    CHECK(m->timing() == anim::Timing::Uniform);
    const auto table = anim::tabulate_motion(m.value(), 60);
    for (const auto& s : table.samples) {
        CHECK(s.position == glm::dvec2(1, 1));
        CHECK(std::isfinite(s.acceleration.x));
    }
    CHECK_FALSE(anim::KeyframeMotion::build({{0, 0}}, anim::Interpolation::Linear, anim::Timing::Uniform, 1.0).ok());
}

TEST_CASE("animation: drag moves one key, double-click adds, right-click deletes down to two keys") {
    UiHarness ui("animation");
    const Json before = ui.state();
    auto h = ui.handles();
    REQUIRE(h.size() == 6);
    ui.drag(h[3], h[3] + glm::dvec2(40, 50));
    Json s = ui.state();
    CHECK(point(s, 3).y < point(before, 3).y - 0.1);  // screen down is world down
    CHECK(point(s, 3).x > point(before, 3).x + 0.1);
    for (std::size_t i : {0u, 1u, 2u, 4u, 5u}) CHECK(point(s, i) == point(before, i));

    ui.double_click(ui.empty_canvas_point());
    CHECK(ui.state()["points"].size() == 7);
    for (int n = 7; n > 2; --n) {
        h = ui.handles();
        ui.click(h[1], 1);
        CHECK(ui.state()["points"].size() == std::size_t(n - 1));
    }
    h = ui.handles();
    ui.click(h[0], 1);  // two keys are the minimum
    CHECK(ui.state()["points"].size() == 2);
}

TEST_CASE("animation: the particle is drawn where the timing puts it") {
    UiHarness ui("animation");
    REQUIRE(ui.set_state(Json{{"version", 1},
                              {"demo", "animation"},
                              {"points", {{0, 0}, {1, 0}, {4, 0}}},
                              {"interpolation", "linear"},
                              {"timing", "uniform"},
                              {"duration", 2.0},
                              {"time", 0.5}}) == "");
    ui.frames(2);
    const auto h = ui.handles();  // screen positions of keys (0,0), (1,0), (4,0)
    const double ppu = (h[2].x - h[0].x) / 4.0;
    const auto req_origin = [&ui] {
        const auto r = ui.app().take_requests();
        return glm::dvec2(r.canvas_x, r.canvas_y);
    };
    const glm::dvec2 origin = req_origin();
    // Uniform: each segment takes 1 s, so at 0.5 s the particle is half way to key 1.
    auto p = particle_in_svg(ui);
    REQUIRE(p.size() == 1);
    CHECK(std::abs(p[0].x + origin.x - (h[0].x + 0.5 * ppu)) < 1.0);
    CHECK(std::abs(p[0].y + origin.y - h[0].y) < 1.0);
    // Arc length: a quarter of the time covers a quarter of the length 4.
    Json doc = ui.state();
    doc["timing"] = "arc-length";
    doc["time"] = 0.5;
    REQUIRE(ui.set_state(doc) == "");
    ui.frames(2);
    p = particle_in_svg(ui);
    REQUIRE(p.size() == 1);
    CHECK(std::abs(p[0].x + origin.x - (h[0].x + 1.0 * ppu)) < 1.0);
    doc["time"] = 1.0;
    REQUIRE(ui.set_state(doc) == "");
    ui.frames(2);
    p = particle_in_svg(ui);
    REQUIRE(p.size() == 1);
    CHECK(std::abs(p[0].x + origin.x - (h[0].x + 2.0 * ppu)) < 1.0);
}

TEST_CASE("animation: overlay shortcuts toggle the state's overlays") {
    UiHarness ui("animation");
    const Json s0 = ui.state();
    CHECK(s0["overlays"]["ticks"] == true);
    CHECK(s0["overlays"]["acceleration"] == false);
    ui.type("k");
    CHECK(ui.state()["overlays"]["ticks"] == false);
    ui.type("a");
    CHECK(ui.state()["overlays"]["acceleration"] == true);
    ui.type("v");
    CHECK(ui.state()["overlays"]["velocity"] == false);
    ui.type("r");
    CHECK(ui.state()["overlays"]["trail"] == false);
    ui.ctrl_key(ImGuiKey_Z);
    CHECK(ui.state()["overlays"]["trail"] == true);
}

TEST_CASE("animation: the state is validated strictly and a bad document changes nothing") {
    UiHarness ui("animation");
    const Json before = ui.state();
    CHECK(before["interpolation"] == "catmull-rom");
    CHECK(before["timing"] == "uniform");
    Json good = before;
    good["interpolation"] = "natural";
    good["timing"] = "ease";
    good["duration"] = 12.5;
    good["time"] = 12.5;
    CHECK(ui.set_state(good) == "");
    CHECK(ui.state()["interpolation"] == "natural");
    CHECK(ui.state()["duration"] == 12.5);
    const Json loaded = ui.state();

    const auto with = [&](const char* field, Json value) {
        Json d = loaded;
        d[field] = std::move(value);
        return ui.set_state(d);
    };
    CHECK(with("interpolation", "cubic").find("\"interpolation\" must be one of") == 0);
    CHECK(with("timing", "constant").find("\"timing\" must be one of \"uniform\", \"arc-length\", \"ease\"") == 0);
    CHECK(with("duration", 0.1).find("\"duration\" must be a number from 0.5 to 60") == 0);
    CHECK(with("duration", 61).find("\"duration\"") == 0);
    CHECK(with("time", 13).find("\"time\" must be a number from 0 to 12.5") == 0);
    CHECK(with("points", Json{{0, 0}}) == "\"points\" needs at least 2 keys, got 1");
    CHECK(with("points", Json{{0, 0}, {1}}).find("\"points\"[1]") == 0);
    CHECK(with("speed", 2) == "unknown field \"speed\"");
    CHECK(ui.state() == loaded);
}

TEST_CASE("animation: coincident keys show a notice, keep running, draw no NaN") {
    UiHarness ui("animation");
    for (const char* interp : {"linear", "catmull-rom", "natural"})
        for (const char* timing : {"uniform", "arc-length", "ease"}) {
            REQUIRE(ui.set_state(Json{{"version", 1},
                                      {"demo", "animation"},
                                      {"points", {{1, 1}, {1, 1}, {1, 1}}},
                                      {"interpolation", interp},
                                      {"timing", timing},
                                      {"time", 1.0}}) == "");
            ui.frames(2);
            const auto p = particle_in_svg(ui);  // also checks the SVG for "nan"
            CHECK(p.size() == 1);
        }
    // Two coincident keys among others: arc length skips the standstill.
    REQUIRE(ui.set_state(Json{{"version", 1},
                              {"demo", "animation"},
                              {"points", {{0, 0}, {1, 1}, {1, 1}, {2, 0}}},
                              {"timing", "arc-length"}}) == "");
    ui.frames(3);
    CHECK(particle_in_svg(ui).size() == 1);
}

TEST_CASE("animation: declared controls (path, timing, duration, delete, play) and the key table") {
    UiHarness ui("animation");
    ui.type("i");
    CHECK(ui.state()["interpolation"] == "natural");
    ui.type("t");
    CHECK(ui.state()["timing"] == "arc-length");
    ui.type("tt");  // ease, then each key at the time it had
    CHECK(ui.state()["timing"] == "key-times");
    CHECK(ui.state()["key_times"].size() == 6);
    ui.type("t");
    CHECK(ui.state()["timing"] == "uniform");
    CHECK_FALSE(ui.state().contains("key_times"));
    // The duration keeps the time's fraction of the motion.
    const double t0 = ui.state()["time"].get<double>(), d0 = ui.state()["duration"].get<double>();
    REQUIRE(ui.app().set_control("duration", 2 * d0).ok());
    ui.frames(1);
    CHECK(ui.state()["time"].get<double>() == doctest::Approx(2 * t0));
    CHECK_FALSE(ui.app().set_control("duration", 100).ok());
    // The table lists every key with the time the particle passes it.
    ui.app().demo().tables();
    auto keys = ui.app().demo().tables().at(0);
    CHECK(keys.id == "keys");
    REQUIRE(keys.rows.size() == 6);
    CHECK(keys.rows[0] == std::vector<std::string>{"K0", "\u22124.00", "\u22121.00", "0.00 s"});
    CHECK(keys.rows[5][3] == splinelab::ui::format_cell(2 * d0, "%.2f s"));
    // Uniform timing: key i at i T / n.
    CHECK(keys.rows[2][3] == splinelab::ui::format_cell(2 * d0 * 2 / 5, "%.2f s"));
    // Delete: the last key (nothing selected), down to two keys, then greyed out.
    for (int n = 5; n >= 2; --n) {
        (void)ui.app().set_control("delete", 1);
        ui.frames(1);
        CHECK(ui.state()["points"].size() == std::size_t(n));
    }
    CHECK_FALSE(ui.app().set_control("delete", 1).ok());
    CHECK(ui.state()["points"].size() == 2);
    // Play [p] moves the time on; it is not part of the state.
    const double before = ui.state()["time"].get<double>();
    ui.type("p");
    ui.frames(10);
    ui.type("p");
    const double after = ui.state()["time"].get<double>();
    CHECK(after != before);
}

TEST_CASE("animation: every preset loads") {
    const auto presets = demo_info("animation").presets;
    CHECK(presets.size() >= 4);
    UiHarness ui("animation");
    for (const auto& p : presets) {
        const Json doc = scene_doc("animation", p.fields);
        CHECK_MESSAGE(ui.set_state(doc) == "", p.name);
        ui.frames(2);
        CHECK(ui.state()["interpolation"] == p.fields["interpolation"]);
    }
}
