// Interactive description (WCAG 1.1.1, a text alternative) for every demo: what its idea is
// in words, computed from the state and the math. The expected numbers come
// from the state document and closed forms written here (Bernstein and
// Hermite bases, knot counts, subdivision point counts), not from the
// describers.
#include <cmath>
#include <cstdio>
#include <set>

#include <doctest/doctest.h>

#include "ui/description.hpp"
#include "ui_harness.hpp"

using namespace splinelab;
using splinelab::test::point;
using splinelab::test::scene_doc;
using splinelab::test::UiHarness;
using splinelab::test::vec2;

namespace {

std::string scene_sentences(UiHarness& ui) {
    return ui.app().demo().scene_sentences(ui.app().overlay_values(), ui.app().demo_id());
}

bool has(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

std::string spoken(glm::dvec2 p) { return ui::spoken_point(p); }

}  // namespace

TEST_CASE("every demo says what its idea is, beyond the generic sentences") {
    for (const auto* info : ui::DemoRegistry::instance().list()) {
        INFO(info->id);
        UiHarness ui(info->id);
        const std::string scene = scene_sentences(ui);
        CHECK(scene.size() > 20);
        CHECK(has(ui.app().demo().describe(ui.app().overlay_values(), info->id), scene));
    }
}

TEST_CASE("every demo's description counts its points, and follows a moved point and a changed scene") {
    for (const auto* info : ui::DemoRegistry::instance().list()) {
        INFO(info->id);
        UiHarness ui(info->id);
        const auto h = ui.app().handle_infos();
        REQUIRE_FALSE(h.empty());
        std::size_t first_group = 0;
        while (first_group < h.size() && h[first_group].role == h[0].role) ++first_group;
        const std::string before = ui.app().describe();
        // One point of a role is named in place: "A goal (goal0) at (1.50, 2.50), a base ...".
        if (first_group == 1) CHECK((has(before, "A " + h[0].role + " (") || has(before, "An " + h[0].role + " (")));
        else CHECK(has(before, ui::counted(first_group, h[0].role)));
        REQUIRE(ui.app().move_handle(0, h[0].world + glm::dvec2(0.5, 0.25)).ok());
        ui.frames(40);  // the description is rebuilt at least twice a second
        CHECK(ui.app().describe() != before);
        // Computed, not canned: the presets do not all read alike.
        std::set<std::string> seen;
        for (const auto& preset : info->presets) {
            REQUIRE(ui.set_state(scene_doc(info->id, preset.fields)).empty());
            seen.insert(scene_sentences(ui));
        }
        if (info->presets.size() > 1) CHECK(seen.size() > 1);
    }
}

TEST_CASE("B-spline: degree, knots, segments, the continuity each multiplicity gives, and local control") {
    UiHarness ui("bspline");
    const std::size_t n = ui.state()["points"].size();
    std::string text = scene_sentences(ui);
    INFO(text);
    // Open uniform, degree 3: n + p + 1 knots, n - p segments, C2 at the simple interior knots.
    CHECK(has(text, "Cubic B-spline of degree 3 on an open-uniform (clamped) knot vector of " +
                        std::to_string(n + 4) + " knots"));
    CHECK(has(text, std::to_string(n - 3) + " polynomial segments; the knots guarantee C2 at every interior knot (multiplicity 1)."));
    CHECK(has(text, "It starts at P0 and ends at P" + std::to_string(n - 1) + "."));
    // u = 0.3 lies in [1/4, 1/2): the span of P1..P4.
    CHECK(has(text, "Near u = 0.30 only P1 to P4 act (p + 1 = 4 points)."));
    const auto& presets = ui::DemoRegistry::instance().find("bspline")->presets;
    for (const auto& p : presets)
        if (p.name.find("Double knot") == 0) REQUIRE(ui.set_state(scene_doc("bspline", p.fields)).empty());
    text = scene_sentences(ui);
    CHECK(has(text, "C2 at u = 0.25, 0.75 (multiplicity 1), C1 at u = 0.5 (multiplicity 2)"));
    REQUIRE(ui.app().set_control("degree", 2).ok());
    CHECK(has(scene_sentences(ui), "Quadratic B-spline of degree 2"));
}

TEST_CASE("NURBS: the weights and which point is heaviest") {
    UiHarness ui("nurbs");
    const auto s = ui.state();
    double lo = 1e9, hi = 0;
    for (const auto& w : s["weights"]) lo = std::min(lo, w.get<double>()), hi = std::max(hi, w.get<double>());
    const std::string text = scene_sentences(ui);
    INFO(text);
    CHECK(has(text, "NURBS curve of degree " + std::to_string(s["degree"].get<int>())));
    if (lo == hi) CHECK(has(text, "so it is the plain B-spline"));
    else CHECK(has(text, "Weights from " + ui::spoken_number(lo)));
}

TEST_CASE("Catmull-Rom: tension, knot spacing, ends, and the knot intervals of centripetal spacing") {
    UiHarness ui("catmull-rom");
    CHECK(has(scene_sentences(ui), "Catmull-Rom spline (tension s = 0.50) on uniform knots (α = 0)"));
    REQUIRE(ui.app().set_control("spacing", 1).ok());  // centripetal
    const auto s = ui.state();
    double lo = 1e9, hi = 0;
    for (std::size_t i = 1; i < s["points"].size(); ++i) {
        const double d = std::sqrt(glm::length(point(s, i) - point(s, i - 1)));
        lo = std::min(lo, d), hi = std::max(hi, d);
    }
    const std::string text = scene_sentences(ui);
    INFO(text);
    CHECK(has(text, "centripetal knots (α = 0.5)"));
    CHECK(has(text, "run from " + ui::spoken_number(lo) + " to " + ui::spoken_number(hi) + "."));
    REQUIRE(ui.app().set_control("tension", 0.2).ok());
    CHECK(has(scene_sentences(ui), "Cardinal spline (tension s = 0.20)"));
}

TEST_CASE("natural cubic: the end condition, the parameters and the segment count, open and closed") {
    UiHarness open("natural-cubic");
    const std::size_t n = open.state()["points"].size();
    CHECK(has(scene_sentences(open), std::to_string(n - 1) + " cubic segments"));
    CHECK(has(scene_sentences(open), "natural ends (p'' = 0 at both ends)"));
    UiHarness closed("natural-cubic-closed");
    const std::size_t m = closed.state()["points"].size();
    CHECK(has(scene_sentences(closed), "closed into a loop"));
    CHECK(has(scene_sentences(closed), std::to_string(m) + " cubic segments"));
}

TEST_CASE("Hermite: the tangents, and the velocity at t by the derivative of the Hermite basis") {
    UiHarness ui("hermite");
    const auto s = ui.state();
    const double t = s["t"];
    const std::size_t i = std::min<std::size_t>(std::size_t(t), s["points"].size() - 2);
    const double u = t - double(i);
    const glm::dvec2 v = (6 * u * u - 6 * u) * point(s, i) + (3 * u * u - 4 * u + 1) * vec2(s["tangents"][i]) +
                         (-6 * u * u + 6 * u) * point(s, i + 1) + (3 * u * u - 2 * u) * vec2(s["tangents"][i + 1]);
    const std::string text = scene_sentences(ui);
    INFO(text);
    CHECK(has(text, "m0 " + spoken(vec2(s["tangents"][0]))));
    CHECK(has(text, "the velocity p'(t) is " + spoken(v) + "."));
}

TEST_CASE("subdivision: the point count after each level, by the scheme's refinement count") {
    UiHarness ui("subdivision");
    const auto& presets = ui::DemoRegistry::instance().find("subdivision")->presets;
    REQUIRE(ui.set_state(scene_doc("subdivision", presets.front().fields)).empty());  // Chaikin, closed square, 3 levels
    const std::string text = scene_sentences(ui);
    INFO(text);
    CHECK(has(text, "Chaikin subdivision of a closed polygon of 4 points: after 3 levels it has 32 points."));  // 4·2³
    CHECK(has(text, "approximating"));
    REQUIRE(ui.set_state(scene_doc("subdivision", presets[2].fields)).empty());  // four-point
    CHECK(has(scene_sentences(ui), "interpolating"));
}

TEST_CASE("animation: the keys, the timing, and constant speed L/T with arc-length timing") {
    UiHarness ui("animation");
    REQUIRE(ui.app().set_control("timing", 1).ok());  // arc length
    const std::string text = scene_sentences(ui);
    INFO(text);
    CHECK(has(text, ui::counted(ui.state()["points"].size(), "key")));
    double length = 0, duration = 0, speed = 0;
    REQUIRE(std::sscanf(text.c_str() + text.find("length "), "length %lf", &length) == 1);
    REQUIRE(std::sscanf(text.c_str() + text.find(" over "), " over %lf", &duration) == 1);
    REQUIRE(std::sscanf(text.c_str() + text.rfind(", speed "), ", speed %lf", &speed) == 1);
    CHECK(speed == doctest::Approx(length / duration).epsilon(0.02));
}

TEST_CASE("compare: the families shown and their measured desiderata") {
    UiHarness ui("compare");
    const auto s = ui.state();
    const std::string text = scene_sentences(ui);
    INFO(text);
    CHECK(has(text, ui::counted(s["families"].size(), "spline family") + " on the same " +
                        ui::counted(s["points"].size(), "point")));
    CHECK(has(text, "through "));
    CHECK(has(text, "local "));
}

TEST_CASE("forward differencing: the walk lands on the Bernstein form of the segment") {
    UiHarness ui("forward-differencing");
    const auto s = ui.state();
    const int n = s["steps"];
    const double t = s.value("t", 0.0);
    const int k = static_cast<int>(std::lround(t * n));
    glm::dvec2 p(0.0);
    const double b[4] = {std::pow(1 - t, 3), 3 * std::pow(1 - t, 2) * t, 3 * (1 - t) * t * t, t * t * t};
    for (std::size_t i = 0; i < 4; ++i) p += b[i] * point(s, i);
    const std::string text = scene_sentences(ui);
    INFO(text);
    CHECK(has(text, "in N = " + std::to_string(n) + " steps"));
    CHECK(has(text, "Step " + std::to_string(k) + " of " + std::to_string(n)));
    CHECK(has(text, "the walk is at " + spoken(p)));
}

TEST_CASE("surface: the point S(u, v) by the tensor-product Bernstein sum") {
    UiHarness ui("surface");
    const auto s = ui.state();
    const double u = s["u"], v = s["v"];
    const auto bern = [](int i, double x) {
        const double c[4] = {1, 3, 3, 1};
        return c[i] * std::pow(x, i) * std::pow(1 - x, 3 - i);
    };
    glm::dvec3 p(0.0);
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) {
            const auto& q = s["net"][std::size_t(i)][std::size_t(j)];
            p += bern(i, u) * bern(j, v) * glm::dvec3(q[0].get<double>(), q[1].get<double>(), q[2].get<double>());
        }
    const std::string text = scene_sentences(ui);
    INFO(text);
    CHECK(has(text, "the surface point is (" + ui::spoken_number(p.x) + ", " + ui::spoken_number(p.y) + ", " +
                        ui::spoken_number(p.z) + ")"));
}
