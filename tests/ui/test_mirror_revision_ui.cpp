// The mirror revision (App::mirror_revision): the page's accessible mirror
// reads the module again only when it changes, so it must change with
// everything the mirror shows, also where no state changes (a point or a
// knot selected by its key), and stay put while nothing changes.
#include <doctest/doctest.h>

#include "ui/demo.hpp"
#include "ui_harness.hpp"

using namespace splinelab;
using namespace splinelab::test;

namespace {

const ui::Control& control(UiHarness& ui, const std::string& name) {
    const ui::Control* c = ui.app().control(name);
    REQUIRE(c != nullptr);
    return *c;
}

}  // namespace

TEST_CASE("the mirror revision stays put while nothing changes, in every demo") {
    for (const auto* info : ui::DemoRegistry::instance().list()) {
        CAPTURE(info->id);
        UiHarness ui(info->id);
        ui.frames(3);
        const unsigned before = ui.app().mirror_revision();
        ui.frames(3);
        CHECK(ui.app().mirror_revision() == before);
    }
}

TEST_CASE("a knot selected by its key changes no state but the mirror revision") {
    UiHarness ui("bspline");
    ui.frames(2);
    const unsigned state_before = ui.app().state_revision();
    const unsigned mirror_before = ui.app().mirror_revision();
    REQUIRE_FALSE(control(ui, "knot_value").is_enabled());
    ui.type("}");
    ui.frames(2);
    CHECK(control(ui, "knot").get() == 0);
    CHECK(control(ui, "knot_value").is_enabled());
    CHECK(ui.app().state_revision() == state_before);  // the selection is no part of the document
    CHECK(ui.app().mirror_revision() != mirror_before);
}

TEST_CASE("a point selected by its key changes the mirror revision (NURBS: the weight follows it)") {
    UiHarness ui("nurbs");
    ui.frames(2);
    const unsigned state_before = ui.app().state_revision();
    const unsigned mirror_before = ui.app().mirror_revision();
    ui.type("]]");  // P1, a corner of the circle's square: weight 1/sqrt(2)
    ui.frames(2);
    CHECK(ui.app().selected_handle() == 1);
    CHECK(control(ui, "weight").get() == doctest::Approx(0.70710678).epsilon(1e-6));
    CHECK(ui.app().state_revision() == state_before);
    const unsigned after_select = ui.app().mirror_revision();
    CHECK(after_select != mirror_before);
    CHECK(ui.app().mirror_revision() == after_select);  // asked again with nothing new: the same
}
