// Per-key times in the keyframe animation ("timing": "key-times"): the
// format's field (round trip; bad values refused with a message naming
// "key_times"), the motion between keys against u = i + (t − tᵢ)/(tᵢ₊₁ − tᵢ),
// and the timeline keys , and . that move the selected key's time.
#include <doctest/doctest.h>

#include <string>

#include "math/keyframe_motion.hpp"
#include "state/limits.hpp"
#include "state/scenes/animation.hpp"
#include "ui/accessibility_model.hpp"
#include "ui_harness.hpp"

using namespace splinelab;
using namespace splinelab::test;
using Json = state::Json;

namespace {

Json keyed_fields() {
    return {{"points", {{-4, -1}, {-2, 1.5}, {0, -1}, {2, 1.5}, {4, -1}}},
            {"interpolation", "catmull-rom"},
            {"timing", "key-times"},
            {"key_times", {0, 2.5, 3.5, 4.2, 4.5}},
            {"duration", 5},
            {"time", 1}};
}

// The reader's message for `fields`, "" when it reads.
std::string refusal(const Json& fields) {
    const auto doc = state::read_animation(fields);
    return doc ? std::string() : doc.error() + " [" + doc.failure().field + "]";
}

bool mentions(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

std::vector<double> key_times(UiHarness& ui) { return ui.state()["key_times"].get<std::vector<double>>(); }

// Everything said after typing `keys` (the command's words and the notice it shows).
std::string said_after(UiHarness& ui, const std::string& keys) {
    ui.app().take_announcement();
    ui.type(keys);
    std::string all = ui.app().take_announcement();
    for (const std::string& a : ui.announcements(5)) all += " " + a;
    return all;
}

}  // namespace

TEST_CASE("key times: read, written back the same, and the motion passes each key at its time") {
    const auto doc = state::read_animation(keyed_fields());
    REQUIRE(doc.ok());
    CHECK(doc->scene.timing == anim::Timing::KeyTimes);
    CHECK(state::write_animation(doc.value()) == keyed_fields());
    const state::AnimationScene& s = doc->scene;
    const auto m = anim::KeyframeMotion::build(s.keys, s.interpolation, s.timing, s.duration, s.key_times);
    REQUIRE(m.ok());
    const auto path = anim::keyframe_path(s.keys, s.interpolation).value();
    const std::vector<double> t = {0, 2.5, 3.5, 4.2, 4.5};
    for (std::size_t i = 0; i < t.size(); ++i) CHECK(m->key_time(i) == t[i]);
    // Between keys i and i + 1, u = i + (time − tᵢ)/(tᵢ₊₁ − tᵢ) and u̇ = 1/(tᵢ₊₁ − tᵢ).
    for (double time : {0.7, 2.5, 3.0, 4.3}) {
        std::size_t i = 0;
        while (i + 2 < t.size() && time >= t[i + 1]) ++i;
        const double u = double(i) + (time - t[i]) / (t[i + 1] - t[i]);
        CAPTURE(time);
        CHECK(m->parameter_at(time) == doctest::Approx(u).epsilon(1e-12));
        const glm::dvec2 v = m->exact_at(time).velocity, want = path.evaluate(u).first / (t[i + 1] - t[i]);
        CHECK(v.x == doctest::Approx(want.x).epsilon(1e-9));
        CHECK(v.y == doctest::Approx(want.y).epsilon(1e-9));
    }
    // After the last key's time the particle rests there.
    CHECK(m->parameter_at(4.8) == 4.0);
    CHECK(glm::length(m->exact_at(4.8).velocity) == 0.0);
}

TEST_CASE("key times: bad values are refused with a message naming \"key_times\"") {
    const auto with = [](const char* field, Json value) {
        Json f = keyed_fields();
        f[field] = std::move(value);
        return refusal(f);
    };
    CHECK(refusal(keyed_fields()).empty());
    for (const std::string& message :
         {with("key_times", {0, 2.5, 3.5, 4.2}), with("key_times", {0, 2.5, 2.5, 4.2, 4.5}),
          with("key_times", {0, 3.5, 2.5, 4.2, 4.5}), with("key_times", {0, 2.5, 3.5, 4.2, 5.5}),
          with("key_times", {-0.1, 2.5, 3.5, 4.2, 4.5}), with("key_times", {0, 2.5, "x", 4.2, 4.5}),
          with("key_times", {0, 2.5, 2.505, 4.2, 4.5}), with("key_times", "soon"), with("timing", "uniform")}) {
        CAPTURE(message);
        CHECK(mentions(message, "\"key_times\""));
        CHECK(mentions(message, "[key_times]"));
    }
    CHECK(mentions(with("key_times", {0, 2.5, 2.505, 4.2, 4.5}), "0.01 s or more after 2.5"));
    CHECK(mentions(with("key_times", {0, 2.5, 3.5, 4.2}), "4 times for 5 keys"));
    Json none = keyed_fields();
    none.erase("key_times");
    CHECK(mentions(refusal(none), "needs \"key_times\""));
    // A duration that leaves the last key out: the time bound follows the document's own duration.
    CHECK(mentions(with("duration", 4.4), "\"key_times\"[4] is 4.5, outside 0 to the duration 4.4"));
}

TEST_CASE("key times: , and . move the selected key's time on the timeline, stopped by its neighbours") {
    UiHarness ui("animation");  // 6 keys, uniform over 6 s: key i at 1.2 i s
    ui.type("]]]");             // K2
    REQUIRE(ui.app().selected_handle() == 2);
    ui.type(".");
    CHECK(ui.state()["timing"] == "key-times");
    std::vector<double> t = key_times(ui);
    REQUIRE(t.size() == 6);
    CHECK(t[2] == doctest::Approx(2.4 + 0.05));
    CHECK(t[1] == doctest::Approx(1.2));  // the others keep the times they had
    CHECK(t[3] == doctest::Approx(3.6));
    ui.type(",,,");
    CHECK(key_times(ui)[2] == doctest::Approx(2.4 - 0.1));
    // Up against K1: it stops kMinKeyTimeGap after it, and says so when it cannot go on.
    const double earliest = 1.2 + state::limits::kMinKeyTimeGap;
    for (int i = 0; i < 40 && key_times(ui)[2] > earliest + 1e-12; ++i) ui.type(",");
    CHECK(key_times(ui)[2] == doctest::Approx(earliest));
    CHECK(mentions(said_after(ui, ","), "K2 is as early as its neighbours and the duration allow."));
    CHECK(key_times(ui)[2] == doctest::Approx(earliest));

    // The particle passes K2 at its new time: the key table says so.
    const auto table = ui.app().demo().tables().at(0);
    CHECK(table.rows[2][3] == ui::format_cell(earliest, "%.2f s"));

    // The mirror's number input: a value past a neighbour is refused with the reader's message.
    const Json before = ui.state();
    const std::string refused = ui::run_accessibility_command(ui.app(), R"({"cmd": "control", "name": "key_time", "value": 4.0})");
    ui.frames(2);
    CHECK(mentions(refused, "key_time"));
    CHECK(ui.state() == before);
    CHECK(ui::run_accessibility_command(ui.app(), R"({"cmd": "control", "name": "key_time", "value": 2.0})").empty());
    ui.frames(2);
    CHECK(key_times(ui)[2] == doctest::Approx(2.0));
}

TEST_CASE("key times: adding and deleting keys keeps one time per key; no key selected, , says so") {
    UiHarness ui("animation", {1280, 800}, scene_doc("animation", keyed_fields()).dump());
    CHECK(mentions(said_after(ui, "."), "Select a key first"));  // nothing selected
    CHECK(key_times(ui) == std::vector<double>{0, 2.5, 3.5, 4.2, 4.5});
    ui.type("]]");  // K1
    ui.key(ImGuiKey_Insert);  // a key after K1, halfway to K2 in time
    ui.frames(2);
    REQUIRE(ui.state()["points"].size() == 6);
    CHECK(key_times(ui) == std::vector<double>{0, 2.5, 3.0, 3.5, 4.2, 4.5});
    ui.key(ImGuiKey_Delete);
    ui.frames(2);
    REQUIRE(ui.state()["points"].size() == 5);
    CHECK(key_times(ui).size() == 5);
}
