// A change of language while an exercise is open: its texts and the last
// check's feedback follow the new catalog at once, and the check's score,
// the attempt count and the scene stay as they were.
#include <string>

#include <doctest/doctest.h>

#include "exercise_fixture.hpp"
#include "i18n/catalog.hpp"
#include "state/json_fields.hpp"
#include "test_catalog.hpp"
#include "ui_harness.hpp"

using namespace splinelab;
using splinelab::test::UiHarness;

TEST_CASE("switching the language re-words an open exercise and its last feedback, and keeps its progress") {
    UiHarness ui("bezier");
    ui::App& app = ui.app();
    REQUIRE(app.open_exercise(test::tangent_exercise().dump(), 7).ok());
    ui.frames(2);
    REQUIRE(app.exercise_command(R"({"action": "check"})").ok());
    const state::Json before = state::Json::parse(app.exercise_json());
    REQUIRE(before["attempt"] == 1);
    REQUIRE(before["passed"] == false);
    const std::string catalog = std::string(R"({"format": "splinelab-catalog", "version": 1, "locale": "xx-relocalize",
        "name": "Test", "plural": )") + test::zero_plural_table() + R"(, "messages": {
        "exercise\u0004The tangent at the start": "Die Tangente am Anfang",
        "exercise\u0004Put P₁ a third of the tangent away from P₀.": "P₁ ein Drittel der Tangente von P₀ entfernt setzen."}})";
    const std::string scene = app.state_json();
    REQUIRE(app.set_locale(catalog, {}).ok());
    ui.frames(2);
    const state::Json after = state::Json::parse(app.exercise_json());
    CHECK(after["title"] == "Die Tangente am Anfang");
    CHECK(after["goals"][0]["feedback"].get<std::string>().find("Drittel") != std::string::npos);
    CHECK(after["attempt"] == before["attempt"]);
    CHECK(after["score"] == before["score"]);
    CHECK(app.state_json() == scene);
    REQUIRE(app.set_locale({}, {}).ok());
    ui.frames(1);
    const state::Json english = state::Json::parse(app.exercise_json());
    CHECK(english["title"] == before["title"]);
    CHECK(english["goals"][0]["feedback"] == before["goals"][0]["feedback"]);
}
