// The declarative demo model, checked for every registered demo: keys are
// bound once, and every control round-trips through the mirror's interface
// (buttons press and leave a document that loads back unchanged).
#include <cmath>
#include <string>
#include <vector>

#include <doctest/doctest.h>

#include "ui_harness.hpp"

using namespace splinelab;
using splinelab::test::UiHarness;

TEST_CASE("no demo binds a key twice (shell, overlays, controls, commands)") {
    for (const auto* info : ui::DemoRegistry::instance().list()) {
        UiHarness ui(info->id);
        const ui::KeyMap keys = ui.app().key_map();
        INFO(info->id);
        for (const auto& clash : keys.clashes()) INFO(clash);
        CHECK(keys.clashes().empty());
        CHECK(keys.bindings().size() >= 9);  // the shell's own keys at least
    }
}

TEST_CASE("a key map reports a clash and keeps the first binding") {
    ui::KeyMap keys;
    int first = 0, second = 0;
    keys.add('a', "first", "overlay", [&] { ++first; });
    keys.add('A', "second", "control", [&] { ++second; });
    REQUIRE(keys.clashes().size() == 1);
    CHECK(keys.clashes()[0].find("first (overlay) and second (control)") != std::string::npos);
    CHECK(keys.dispatch('a'));
    CHECK(first == 1);
    CHECK(second == 0);
    CHECK_FALSE(keys.dispatch('z'));
}

TEST_CASE("every declared control reads back what the mirror sets, refuses bad values, and buttons press") {
    for (const auto* info : ui::DemoRegistry::instance().list()) {
        UiHarness ui(info->id);
        ui.frames(2);
        std::vector<std::string> names;
        for (const ui::Control& c : ui.app().demo().controls()) names.push_back(c.spec.name);
        CHECK(!names.empty());
        for (const std::string& name : names) {
            INFO(info->id << " control " << name);
            // Looked up again for every control: a button's round trip below
            // loads a document, which swaps the demo instance.
            ui::Control* found = ui.app().control(name);
            REQUIRE(found);
            ui::Control& c = *found;
            const auto j = state::Json::parse(ui.app().controls_json());
            REQUIRE(j.is_array());
            CHECK_FALSE(ui.app().set_control(name, std::nan("")).ok());
            if (!c.is_enabled()) {
                // Greyed out in the panel, so the mirror refuses it too and nothing changes.
                const std::string before = ui.app().state_json();
                CHECK(ui.app().set_control(name, c.spec.kind == ui::ControlKind::button ? 1 : c.get()).code() ==
                      ErrorCode::invalid);
                CHECK(ui.app().state_json() == before);
                continue;
            }
            if (c.spec.kind == ui::ControlKind::button) {
                // A press runs the action; what it leaves is a document the app loads back unchanged.
                REQUIRE(ui.app().set_control(name, 1).ok());
                ui.frames(1);
                const std::string after = ui.app().state_json();
                CHECK(ui.app().set_state_json(after).ok());
                CHECK(ui.app().state_json() == after);
                ui.frames(1);
                continue;
            }
            const ui::ControlRange r = c.current_range();
            switch (c.spec.kind) {
                case ui::ControlKind::checkbox: {
                    const double before = c.get();
                    REQUIRE(ui.app().set_control(name, before != 0 ? 0 : 1).ok());
                    CHECK(c.get() == (before != 0 ? 0 : 1));
                    break;
                }
                case ui::ControlKind::choice:
                case ui::ControlKind::menu: {
                    const double last = double(c.spec.choices.size()) - 1;
                    REQUIRE(ui.app().set_control(name, last).ok());
                    CHECK(c.get() == last);
                    CHECK(ui.app().set_control(name, last + 1).code() == ErrorCode::out_of_range);
                    break;
                }
                default: {
                    CHECK(ui.app().set_control(name, r.max + std::abs(r.max) + 1).code() == ErrorCode::out_of_range);
                    const double mid = c.spec.kind == ui::ControlKind::integer ? std::round(0.5 * (r.min + r.max))
                                                                                : 0.5 * (r.min + r.max);
                    REQUIRE(ui.app().set_control(name, mid).ok());
                    CHECK(c.get() == doctest::Approx(mid));
                }
            }
            ui.frames(1);  // the demo draws with the new value
        }
        CHECK(ui.app().set_control("no-such-control", 1).code() == ErrorCode::unknown_field);
    }
}
