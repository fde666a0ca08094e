// The custom widgets by keyboard and through the mirror, as the mouse edits
// them: the knot editor of the B-spline and NURBS demos (select, move in
// steps and fine steps, never past or onto a neighbour, a typed value, Boehm
// insertion at u), the NURBS weights, and the keyframe demo's timeline keys.
// Every refused edit leaves the scene as it was, with the app's message.
#include <doctest/doctest.h>

#include <cmath>

#include "math/bspline.hpp"
#include "math/nurbs.hpp"
#include "state/limits.hpp"
#include "ui/accessibility_model.hpp"
#include "ui_harness.hpp"

using namespace splinelab;
using namespace splinelab::test;
using Json = state::Json;

namespace {

std::vector<double> knot_values(UiHarness& ui) { return ui.state()["knots"].get<std::vector<double>>(); }

std::vector<glm::dvec2> points_of(const Json& s) {
    std::vector<glm::dvec2> out;
    for (std::size_t i = 0; i < s["points"].size(); ++i) out.push_back(point(s, i));
    return out;
}

// The curve of a state with custom knots, evaluated as the plain sum
// Σ N_i,p(u) w_i P_i / Σ N_i,p(u) w_i (not de Boor, not Boehm).
glm::dvec2 curve_at(const Json& s, double u) {
    const auto pts = points_of(s);
    const auto kv = KnotVector::from_values(s["knots"].get<std::vector<double>>(), s["degree"].get<int>(), pts.size());
    REQUIRE(kv.ok());
    if (!s.contains("weights")) {
        const auto c = BSpline<glm::dvec2>::create(pts, kv.value());
        REQUIRE(c.ok());
        return c->evaluate_basis_sum(u);
    }
    const auto c = NurbsCurve<glm::dvec2>::create(pts, s["weights"].get<std::vector<double>>(), kv.value());
    REQUIRE(c.ok());
    return c->evaluate_rational_basis(u);
}

double control_value(UiHarness& ui, const std::string& name) {
    for (const auto& c : ui.app().demo().controls())
        if (c.spec.name == name) return c.get();
    FAIL("no control " << name);
    return 0.0;
}

// A mirror command's answer ("" or the refusal).
std::string mirror(UiHarness& ui, const Json& cmd) {
    const std::string answer = ui::run_accessibility_command(ui.app(), cmd.dump());
    ui.frames(2);
    return answer;
}

}  // namespace

TEST_CASE("knot editor keys: steps and fine steps, stopped short of the neighbour by the minimum gap") {
    UiHarness ui("bspline");  // cubic, 7 points, open uniform: 0 0 0 0 .25 .5 .75 1 1 1 1
    ui.type("}}}}}");
    CHECK(control_value(ui, "knot") == 4);
    ui.type(")");
    CHECK(knot_values(ui)[4] == doctest::Approx(0.251).epsilon(1e-12));
    ui.type("..(");
    CHECK(knot_values(ui)[4] == doctest::Approx(0.27).epsilon(1e-12));
    CHECK(control_value(ui, "knot_value") == doctest::Approx(0.27).epsilon(1e-12));

    // Typed next to t5 = 0.5, then pushed into it: it stops kMinParameterGap short.
    REQUIRE(ui.app().set_control("knot_value", 0.495).ok());
    ui.frames(1);
    ui.type(".");
    std::vector<double> k = knot_values(ui);
    CHECK(k[4] < 0.5);
    CHECK(k[4] == doctest::Approx(0.5 - state::limits::kMinParameterGap).epsilon(1e-15));
    CHECK(k[5] == 0.5);
    ui.type(".");  // no room left: refused, nothing changes
    CHECK(knot_values(ui) == k);
    CHECK(ui.set_state(ui.state()) == "");  // what the keys made, a document accepts
    CHECK(knot_values(ui) == k);
}

TEST_CASE("knot editor keys: a stacked knot peels off in the direction it moves") {
    UiHarness ui("bspline");
    REQUIRE(ui.set_state(scene_doc("bspline", {{"points", {{-3, 0}, {-2, 1}, {-1, 0}, {0, 1}, {1, 0}, {2, 1}, {3, 0}}},
                                                {"degree", 3},
                                                {"knots", {0, 0, 0, 0, 0.5, 0.5, 0.5, 1, 1, 1, 1}}})) == "");
    ui.app().set_control("knot", 5);  // the middle of the triple knot
    ui.frames(1);
    ui.type(".");
    std::vector<double> k = knot_values(ui);
    CHECK(k[4] == 0.5);
    CHECK(k[5] == 0.5);
    CHECK(k[6] == doctest::Approx(0.51));  // the top copy went right
    CHECK(control_value(ui, "knot") == 6);
    ui.app().set_control("knot", 5);
    ui.frames(1);
    ui.type(",");
    k = knot_values(ui);
    CHECK(k[4] == doctest::Approx(0.49));  // the bottom copy went left
    CHECK(k[5] == 0.5);
}

TEST_CASE("knot value through the mirror: a bad value gets the state reader's message and changes nothing") {
    UiHarness ui("bspline");
    ui.type("}}}}})");  // t4 selected and moved: the knots are custom
    const Json before = ui.state();
    const std::vector<double> k = knot_values(ui);

    // Past t5: the control's range is the knot's neighbours.
    const std::string past = mirror(ui, {{"cmd", "control"}, {"name", "knot_value"}, {"value", 0.6}});
    CHECK(past == "\"knot_value\" must be between 0 and 0.5");
    CHECK(ui.app().visible_notice() == "Not changed: " + past + ".");
    CHECK(ui.state() == before);

    // Closer to t5 than the minimum gap: the message loading such knots gives.
    const double close_value = 0.5 - state::limits::kMinParameterGap / 4;
    const std::string close = mirror(ui, {{"cmd", "control"}, {"name", "knot_value"}, {"value", close_value}});
    CHECK(close.find("closer than the limit") != std::string::npos);
    CHECK(ui.app().visible_notice() == "Not changed: " + close + ".");
    CHECK(ui.state() == before);
    std::vector<double> bad = k;
    bad[4] = close_value;
    Json doc = before;
    doc["knots"] = bad;
    const std::string loaded = ui.set_state(doc);
    REQUIRE(loaded.size() >= close.size());
    CHECK(loaded.substr(loaded.size() - close.size()) == close);
    CHECK(ui.state() == before);
    CHECK(mirror(ui, {{"cmd", "control"}, {"name", "knot_value"}, {"value", "abc"}}).find("finite") != std::string::npos);

    // A good value moves it; the knot table shows it.
    CHECK(mirror(ui, {{"cmd", "control"}, {"name", "knot_value"}, {"value", 0.4}}) == "");
    CHECK(knot_values(ui)[4] == 0.4);
    const auto tables = ui.app().demo().tables();
    REQUIRE(tables.size() == 2);
    CHECK(tables[1].rows[4][1] == "0.400");

    // With no knot selected the control is not available.
    ui.app().set_control("knot", -1);
    ui.frames(1);
    CHECK(mirror(ui, {{"cmd", "control"}, {"name", "knot_value"}, {"value", 0.3}}).find("not available") !=
          std::string::npos);
}

TEST_CASE("knot insertion key: one more point, the same B-spline and the same NURBS curve") {
    for (const char* demo : {"bspline", "nurbs"}) {
        CAPTURE(demo);
        UiHarness ui(demo);
        ui.type("}}}}).");  // custom knots, so that both states name every knot
        const Json before = ui.state();
        ui.type("i");
        const Json after = ui.state();
        REQUIRE(after["points"].size() == before["points"].size() + 1);
        REQUIRE(after["knots"].size() == before["knots"].size() + 1);
        if (before.contains("weights")) CHECK(after["weights"].size() == after["points"].size());
        const std::vector<double> kb = before["knots"].get<std::vector<double>>();
        const int p = before["degree"].get<int>();
        const double u0 = kb[std::size_t(p)], u1 = kb[kb.size() - 1 - std::size_t(p)];
        for (int s = 0; s <= 40; ++s) {
            const double u = u0 + (u1 - u0) * s / 40.0;
            const glm::dvec2 a = curve_at(before, u), b = curve_at(after, u);
            CHECK(glm::length(a - b) < 1e-9);
        }
        CHECK(ui.set_state(after) == "");
    }
}

TEST_CASE("nurbs weight keys: * and / scale the selected point's weight, within the state's bounds") {
    UiHarness ui("nurbs");
    const auto weight = [&](std::size_t i) { return ui.state()["weights"][i].get<double>(); };
    const double w1 = weight(1);
    ui.type("*");  // nothing selected: nothing changes
    CHECK(weight(1) == w1);
    ui.type("]]");  // P1
    REQUIRE(ui.app().selected_handle() == 1);
    ui.type("*");
    CHECK(weight(1) == doctest::Approx(w1 * 1.25).epsilon(1e-12));
    ui.type("//");
    CHECK(weight(1) == doctest::Approx(w1 / 1.25).epsilon(1e-12));
    CHECK(weight(0) == 1.0);

    // The mirror's number control: a bad weight is refused and changes nothing.
    const Json before = ui.state();
    const std::string refused = mirror(ui, {{"cmd", "control"}, {"name", "weight"}, {"value", 0.0}});
    CHECK(refused.find("must be between") != std::string::npos);
    CHECK(ui.state() == before);
    CHECK(mirror(ui, {{"cmd", "control"}, {"name", "weight"}, {"value", state::limits::kMaxWeight}}) == "");
    ui.type("*");  // at the bound already
    CHECK(weight(1) == state::limits::kMaxWeight);
    CHECK(ui.set_state(ui.state()) == "");
}

TEST_CASE("keyframe timeline keys: { } go to the keys in time order, x deletes the selected key") {
    UiHarness ui("animation");  // 6 keys, uniform timing over 6 s: key i at 1.2 i s; the time is 3 s
    const auto time = [&] { return ui.state()["time"].get<double>(); };
    CHECK(time() == 3.0);
    ui.type("}");
    CHECK(time() == doctest::Approx(3.6));
    CHECK(ui.app().selected_handle() == 3);
    ui.type("{{");
    CHECK(time() == doctest::Approx(1.2));
    CHECK(ui.app().selected_handle() == 1);
    ui.type("{{");  // K0 at 0 s, then nothing earlier
    CHECK(time() == 0.0);
    CHECK(ui.app().selected_handle() == 0);
    const Json keys = ui.state()["points"];
    ui.type("x");
    const Json left = ui.state()["points"];
    REQUIRE(left.size() == 5);
    CHECK(left[0] == keys[1]);  // K0 is gone
    ui.type("}}}");
    CHECK(time() == doctest::Approx(3 * 6.0 / 4));  // 5 keys: 1.5 s apart
}
