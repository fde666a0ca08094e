// An exercise in the app, driven as a student would: it opens on its start,
// is solved with the mouse or through the mirror's move, and Check scores
// it; attempts run out, hints follow failed checks, the solution shows only
// where the exercise allows it, and progress resumes on a fresh app.
#include <doctest/doctest.h>

#include "exercise_fixture.hpp"
#include "exercise/seeded_random.hpp"
#include "ui/accessibility_model.hpp"

using namespace splinelab;
using namespace splinelab::test;
using Json = state::Json;

TEST_CASE("exercise: opening replaces the scene by the start, and undo stops there") {
    UiHarness ui("bezier");
    ui.drag(ui.handles()[2], ui.handles()[2] + glm::dvec2(40, 0));
    REQUIRE(ui.app().open_exercise(tangent_exercise().dump(), 0));
    ui.frames(2);
    CHECK(ui.app().has_exercise());
    CHECK(point(ui.state(), 1) == glm::dvec2(2, -1));
    CHECK(point(ui.state(), 2) == glm::dvec2(4, 1));
    CHECK_FALSE(ui.app().undo());
    const Json e = exercise_of(ui);
    CHECK(e["id"] == "ui-test-tangent");
    CHECK(e["prompt"] == "Move P₁ so that p′(0) = (3, 6): the tangent is 3(P₁ − P₀).");
    CHECK(e["attempt"] == 0);
    CHECK(e["attempts"] == 3);
    CHECK(e["checked"] == false);
    CHECK(e["max"] == 2.0);
    CHECK(e["goals"].size() == 1);
    CHECK(e["goals"][0]["pass"].is_null());
    CHECK(e["goals"][0]["live_pass"] == false);  // live: ticked from the start
    CHECK(e["hint_available"] == false);
    CHECK(e["solution_available"] == false);
}

TEST_CASE("exercise: a bad document is refused with its field named, and the scene stays") {
    UiHarness ui("bezier");
    const Json before = ui.state();
    const Result<void> opened = ui.app().open_exercise(tangent_exercise_with({{"goals", "many"}}), 0);
    CHECK_FALSE(opened);
    CHECK(opened.error().find("goals") != std::string::npos);
    CHECK_FALSE(ui.app().has_exercise());
    CHECK(ui.state() == before);
    CHECK(ui.app().exercise_json() == "null");
}

TEST_CASE("exercise: solved by dragging P1 with the mouse, Check passes with the full score and says so") {
    UiHarness ui("bezier");
    REQUIRE(ui.app().open_exercise(tangent_exercise().dump(), 0));
    ui.frames(2);
    ui.drag(ui.handles()[1], screen_of(ui, {1, 2}), 10);
    CHECK(glm::length(point(ui.state(), 1) - glm::dvec2(1, 2)) < 0.04);
    CHECK(exercise_of(ui)["goals"][0]["live_pass"] == true);
    ui.app().take_announcement();
    CHECK(command(ui, {{"action", "check"}}) == "");
    const Json e = exercise_of(ui);
    CHECK(e["passed"] == true);
    CHECK(e["score"] == 2.0);
    CHECK(e["attempt"] == 1);
    CHECK(e["goals"][0]["pass"] == true);
    CHECK(ui.app().take_announcement() == "Check 1 of 3: 2 of 2 points. Passed.");
}

TEST_CASE("exercise: solved through the mirror's move, checked by the mirror, the result in its JSON") {
    UiHarness ui("bezier");
    REQUIRE(ui.app().open_exercise(tangent_exercise().dump(), 0));
    CHECK(ui::run_accessibility_command(ui.app(), R"({"cmd": "move", "index": 1, "x": 1, "y": "2"})") == "");
    ui.frames(2);
    CHECK(point(ui.state(), 1) == glm::dvec2(1, 2));
    const unsigned revision = ui.app().exercise_revision();
    CHECK(ui::run_accessibility_command(ui.app(), R"({"cmd": "exercise", "action": "check"})") == "");
    CHECK(ui.app().exercise_revision() == revision + 1);
    const Json mirror = Json::parse(ui::accessibility_json(ui.app()));
    CHECK(mirror["exercise"]["passed"] == true);
    CHECK(mirror["exercise"]["summary"] == "Check 1 of 3: 2 of 2 points. Passed.");
    CHECK(ui::run_accessibility_command(ui.app(), R"({"cmd": "exercise", "action": "dance"})").find("dance") !=
          std::string::npos);
}

TEST_CASE("exercise: a failed check says what is off; hints come after failed checks, in order") {
    UiHarness ui("bezier");
    REQUIRE(ui.app().open_exercise(tangent_exercise().dump(), 0));
    ui.frames(1);
    CHECK(command(ui, {{"action", "hint"}}).find("after 1 failed check") != std::string::npos);
    ui.app().take_announcement();
    CHECK(command(ui, {{"action", "check"}}) == "");
    const std::string said = ui.app().take_announcement();
    CHECK(said.rfind("Check 1 of 3: 0 of 2 points.", 0) == 0);
    CHECK(said.find("Put P₁ a third of the tangent away from P₀.") != std::string::npos);
    Json e = exercise_of(ui);
    CHECK(e["goals"][0]["pass"] == false);
    CHECK(e["goals"][0]["feedback"].get<std::string>().find("Put P₁") != std::string::npos);
    CHECK(e["hint_available"] == true);
    CHECK(command(ui, {{"action", "hint"}}) == "");
    CHECK(ui.app().take_announcement() == "Hint 1: Divide the tangent by 3.");
    e = exercise_of(ui);
    CHECK(e["hints"] == Json::array({"Divide the tangent by 3."}));
    CHECK(e["hint_available"] == false);  // the second comes after two failed checks
    CHECK(command(ui, {{"action", "hint"}}) != "");
}

TEST_CASE("exercise: the attempts run out; a check then is refused and counts nothing") {
    UiHarness ui("bezier");
    REQUIRE(ui.app().open_exercise(tangent_exercise().dump(), 0));
    for (int i = 0; i < 3; ++i) CHECK(command(ui, {{"action", "check"}}) == "");
    Json e = exercise_of(ui);
    CHECK(e["attempt"] == 3);
    CHECK(e["attempts_left"] == 0);
    CHECK(e["can_check"] == false);
    ui.type("!");  // the Check key
    CHECK(exercise_of(ui)["attempt"] == 3);
    CHECK(command(ui, {{"action", "check"}}).find("No checks left") != std::string::npos);
    CHECK(exercise_of(ui)["attempt"] == 3);
}

TEST_CASE("exercise: the solution is shown only after the failed checks the exercise asks for, and passes") {
    UiHarness ui("bezier");
    REQUIRE(ui.app().open_exercise(tangent_exercise().dump(), 0));
    CHECK(command(ui, {{"action", "solution"}}).find("after 2 failed checks") != std::string::npos);
    CHECK(point(ui.state(), 1) == glm::dvec2(2, -1));
    command(ui, {{"action", "check"}});
    command(ui, {{"action", "check"}});
    CHECK(exercise_of(ui)["solution_available"] == true);
    CHECK(command(ui, {{"action", "solution"}}) == "");
    CHECK(point(ui.state(), 1) == glm::dvec2(1, 2));
    CHECK(exercise_of(ui)["goals"][0]["live_pass"] == true);
    CHECK(exercise_of(ui)["can_check"] == false);  // nothing left to check once it is shown
    CHECK(ui.app().undo());  // the student's own scene is one undo away
    CHECK(point(ui.state(), 1) == glm::dvec2(2, -1));

    UiHarness never("bezier");
    REQUIRE(never.app().open_exercise(tangent_exercise_with({{"show_solution_after", nullptr}}), 0));
    for (int i = 0; i < 3; ++i) command(never, {{"action", "check"}});
    CHECK(exercise_of(never)["solution_available"] == false);
    CHECK(command(never, {{"action", "solution"}}).find("does not show") != std::string::npos);
}

TEST_CASE("exercise: Reset returns to the start and keeps the checks made") {
    UiHarness ui("bezier");
    REQUIRE(ui.app().open_exercise(tangent_exercise().dump(), 0));
    REQUIRE(ui.app().move_handle(1, {1, 2}));
    ui.frames(2);
    command(ui, {{"action", "check"}});
    const unsigned revision = ui.app().exercise_revision();
    ui.app().reset_demo();  // the panel's Reset button
    ui.frames(1);
    CHECK(point(ui.state(), 1) == glm::dvec2(2, -1));
    CHECK(ui.app().has_exercise());
    CHECK(exercise_of(ui)["attempt"] == 1);
    CHECK(ui.app().exercise_revision() == revision + 1);
}

TEST_CASE("exercise: progress resumes on a fresh app: the scene, the checks, the hints and the result") {
    std::string progress;
    Json state;
    {
        UiHarness ui("bezier");
        REQUIRE(ui.app().open_exercise(tangent_exercise().dump(), 0));
        command(ui, {{"action", "check"}});
        command(ui, {{"action", "hint"}});
        REQUIRE(ui.app().move_handle(1, {1.5, 0.5}));
        ui.frames(2);
        progress = ui.app().exercise_progress();
        state = ui.state();
    }
    const Json p = Json::parse(progress);
    CHECK(p["exercise"] == "ui-test-tangent");
    CHECK(p["attempt"] == 1);
    CHECK(p["failed"] == 1);
    CHECK(p["hints"] == 1);
    CHECK(p["state"] == state);
    UiHarness ui("bezier");
    REQUIRE(ui.app().open_exercise(tangent_exercise().dump(), 0));
    const Result<void> resumed = ui.app().resume_exercise(progress);
    REQUIRE_MESSAGE(resumed, resumed.error());
    ui.frames(1);
    CHECK(ui.state() == state);
    const Json e = exercise_of(ui);
    CHECK(e["attempt"] == 1);
    CHECK(e["hints"].size() == 1);
    CHECK(e["checked"] == true);
    CHECK(e["goals"][0]["pass"] == false);
    CHECK_FALSE(ui.app().undo());

    // A progress that moved a locked point, or of another exercise, changes nothing.
    Json moved = p;
    moved["state"]["points"][0] = Json::array({5, 5});
    CHECK(ui.app().resume_exercise(moved.dump()).error().find("P0") != std::string::npos);
    Json other = p;
    other["exercise"] = "another";
    CHECK_FALSE(ui.app().resume_exercise(other.dump()));
    CHECK(ui.state() == state);
}

TEST_CASE("exercise: a new variant of a seeded exercise starts over on its own start") {
    UiHarness ui("bezier");
    const std::string seeded = tangent_exercise_with(
        {{"vary", Json::parse(R"([{"name": "a", "min": -3, "max": 3, "step": 0}])")},
         {"start", Json::parse(R"({"points": [[0, 0], [2, "= a"], [4, 1], [6, 0]]})")}});
    REQUIRE(ui.app().open_exercise(seeded, 7));
    ui.frames(1);
    CHECK(exercise_of(ui)["can_vary"] == true);
    const double a7 = point(ui.state(), 1).y;
    command(ui, {{"action", "check"}});
    CHECK(command(ui, {{"action", "new-variant"}}) == "");
    const Json e = exercise_of(ui);
    CHECK(e["seed"] != 7);
    CHECK(e["attempt"] == 0);
    CHECK(e["checked"] == false);
    const double drawn = point(ui.state(), 1).y;
    CHECK(drawn == point(ui.app().exercise_session()->variant().start, 1).y);
    CHECK(drawn != a7);  // any value in [-3, 3]: another seed draws another
    CHECK(drawn >= -3.0);
    CHECK(drawn <= 3.0);
    CHECK_FALSE(ui.app().undo());
    CHECK(command(ui, {{"action", "new-variant"}, {"seed", 7}}) == "");
    CHECK(point(ui.state(), 1).y == a7);  // the same seed, the same variant
}

TEST_CASE("exercise: a dropped or opened file is an exercise when it says so, else a state") {
    UiHarness ui("bezier");
    CHECK(ui.app().import_document(tangent_exercise().dump()));
    CHECK(ui.app().has_exercise());
    ui.app().close_exercise();
    const Json scene = scene_doc("bezier", Json::parse(R"({"points": [[0, 0], [1, 1], [2, 0]]})"));
    CHECK(ui.app().import_document(scene.dump()));
    CHECK_FALSE(ui.app().has_exercise());
    CHECK(ui.state()["points"].size() == 3);
    ui.app().take_requests();
    ui.app().show_notice("");
    CHECK_FALSE(ui.app().import_document("{\"format\": \"splinelab-exercise\"}"));
    CHECK(ui.app().visible_notice().rfind("Could not open the exercise", 0) == 0);
}

TEST_CASE("seed_from_option: digits are the seed, other text is hashed, as a link or a learner id gives it") {
    CHECK(ui::seed_from_option("") == 0);
    CHECK(ui::seed_from_option("42") == 42);
    CHECK(ui::seed_from_option("9007199254740991") == exercise::kMaxSeed);
    CHECK(ui::seed_from_option("9007199254740992") == exercise::seed_from_text("9007199254740992"));
    CHECK(ui::seed_from_option("learner-17") == exercise::seed_from_text("learner-17"));
    CHECK(ui::seed_from_option("learner-17") <= exercise::kMaxSeed);
}
