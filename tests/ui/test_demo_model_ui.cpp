// The declarative demo model, checked for every registered demo: keys are
// bound once, controls round-trip through the mirror's interface, and the
// descriptor's presets load.
#include <cmath>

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

TEST_CASE("every declared control reads back what the mirror sets, and refuses bad values") {
    for (const auto* info : ui::DemoRegistry::instance().list()) {
        UiHarness ui(info->id);
        ui.frames(2);
        for (ui::Control& c : ui.app().demo().controls()) {
            INFO(info->id << " control " << c.spec.name);
            const auto j = state::Json::parse(ui.app().controls_json());
            REQUIRE(j.is_array());
            CHECK_FALSE(ui.app().set_control(c.spec.name, std::nan("")).ok());
            if (!c.is_enabled() || c.spec.kind == ui::ControlKind::button) continue;
            const ui::ControlRange r = c.current_range();
            switch (c.spec.kind) {
                case ui::ControlKind::checkbox: {
                    const double before = c.get();
                    REQUIRE(ui.app().set_control(c.spec.name, before != 0 ? 0 : 1).ok());
                    CHECK(c.get() == (before != 0 ? 0 : 1));
                    break;
                }
                case ui::ControlKind::choice:
                case ui::ControlKind::menu: {
                    const double last = double(c.spec.choices.size()) - 1;
                    REQUIRE(ui.app().set_control(c.spec.name, last).ok());
                    CHECK(c.get() == last);
                    CHECK(ui.app().set_control(c.spec.name, last + 1).code() == ErrorCode::out_of_range);
                    break;
                }
                default: {
                    CHECK(ui.app().set_control(c.spec.name, r.max + std::abs(r.max) + 1).code() ==
                          ErrorCode::out_of_range);
                    const double mid = c.spec.kind == ui::ControlKind::integer ? std::round(0.5 * (r.min + r.max))
                                                                                : 0.5 * (r.min + r.max);
                    REQUIRE(ui.app().set_control(c.spec.name, mid).ok());
                    CHECK(c.get() == doctest::Approx(mid));
                }
            }
            ui.frames(1);  // the demo draws with the new value
        }
        CHECK(ui.app().set_control("no-such-control", 1).code() == ErrorCode::unknown_field);
    }
}
