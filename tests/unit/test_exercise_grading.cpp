// Grading a scene against a variant: the locks, the goals and questions,
// the score, the report, and what validate_variant requires.
#include <doctest/doctest.h>

#include <cmath>

#include "exercise/grading.hpp"
#include "exercise_fixtures.hpp"

using namespace splinelab;
using namespace splinelab::exercise;
using splinelab::test::kTangentExercise;
using splinelab::test::read_ok;

namespace {

Json with_points(const Json& doc, const char* points) {
    Json d = doc;
    d["points"] = Json::parse(points);
    return d;
}

// The tangent exercise with `change` applied to its document.
template <class Change>
Exercise changed(Change change) {
    Json doc = Json::parse(kTangentExercise);
    change(doc);
    auto ex = read_exercise_json(doc);
    REQUIRE_MESSAGE(ex.ok(), ex.error());
    return ex.value();
}

}  // namespace

TEST_CASE("exercise grading: locks: a moved locked point is refused in the demo's words, an editable one is allowed") {
    const Exercise ex = read_ok(kTangentExercise);
    const Json start = make_variant(ex, 1234567)->start;

    auto moved_p0 = check_locks(ex, start, with_points(start, "[[0.5, 0], [2, -1], [4, 1], [6, 0]]"));
    REQUIRE(!moved_p0.ok());
    CHECK(moved_p0.error() == "P0 is fixed in this exercise.");
    CHECK(moved_p0.failure().field == "points[0][0]");  // the coordinate that moved
    auto moved_p3 = check_locks(ex, start, with_points(start, "[[0, 0], [2, -1], [4, 1], [6, 0.25]]"));
    CHECK(moved_p3.error() == "P3 is fixed in this exercise.");

    CHECK(check_locks(ex, start, with_points(start, "[[0, 0], [-7, 3.5], [4, 1], [6, 0]]")).ok());
    CHECK(check_locks(ex, start, start).ok());
}

TEST_CASE("exercise grading: locks: the count of points is fixed unless the whole array is editable") {
    const Exercise one_point = read_ok(kTangentExercise);
    const Json start = make_variant(one_point, 3)->start;
    const Json added = with_points(start, "[[0, 0], [2, -1], [4, 1], [6, 0], [8, 1]]");
    auto refused = check_locks(one_point, start, added);
    REQUIRE(!refused.ok());
    CHECK(refused.error() == "The number of points is fixed in this exercise.");
    CHECK(refused.failure().field == "points");

    const Exercise whole = changed([](Json& d) { d["editable"] = Json::array({"points"}); });
    CHECK(check_locks(whole, start, added).ok());
    CHECK(check_locks(whole, start, with_points(start, "[[9, 9], [2, -1]]")).ok());

    // Only y of P1: its x stays.
    const Exercise only_y = changed([](Json& d) { d["editable"] = Json::array({"points[1][1]"}); });
    CHECK(check_locks(only_y, start, with_points(start, "[[0, 0], [2, 5], [4, 1], [6, 0]]")).ok());
    CHECK(check_locks(only_y, start, with_points(start, "[[0, 0], [3, -1], [4, 1], [6, 0]]")).error() ==
          "P1 is fixed in this exercise.");
}

TEST_CASE("exercise grading: locks: presentation fields are free, settings are named, another demo's scene is refused") {
    const Exercise ex = read_ok(kTangentExercise);
    const Json start = make_variant(ex, 3)->start;
    Json shown = start;
    shown["t"] = 0.75;
    shown["overlays"] = {{"hull", true}, {"construction", false}};
    CHECK(check_locks(ex, start, shown).ok());

    Json other = start;
    other["demo"] = "catmull-rom";
    auto refused = check_locks(ex, start, other);
    REQUIRE(!refused.ok());
    CHECK(refused.failure().field == "demo");
    CHECK(refused.error() == "The answer is a scene of the catmull-rom demo; this exercise is on bezier.");

    // A setting of the scene: a cardinal spline's tension.
    Json doc = Json::parse(R"({"format": "splinelab-exercise", "version": 1, "id": "tension", "demo": "catmull-rom",
        "title": "T", "prompt": "P", "start": {"points": [[0, 0], [1, 1], [2, 0], [3, 1]]},
        "editable": ["points[1]"], "goals": [{"id": "g", "check": "point_count", "at_least": 5}],
        "solution": {"points": [[0, 0], [1, 1], [2, 0], [3, 1], [4, 0]]}})");
    auto cr = read_exercise_json(doc);
    REQUIRE_MESSAGE(cr.ok(), cr.error());
    const Json cr_start = make_variant(cr.value(), 0)->start;
    Json tense = cr_start;
    tense["tension"] = 1.0;
    CHECK(check_locks(cr.value(), cr_start, tense).error() == "The tension is fixed in this exercise.");
    // The lagrange page's "runge" switch, a presentation field of its own (state::presentation_fields).
    Json lagrange = Json::parse(R"({"version": 1, "demo": "lagrange", "points": [[0, 0], [1, 1], [2, 0]]})");
    Exercise la = cr.value();
    la.demo = "lagrange";
    Json runge = lagrange;
    runge["runge"] = false;
    CHECK(check_locks(la, lagrange, runge).ok());
}

TEST_CASE("exercise grading: grade: the score, the feedback, the questions and the report") {
    const Exercise ex = read_ok(kTangentExercise);
    auto v = make_variant(ex, 1234567);  // tx = -1.5, ty = 3: P1 = (-0.5, 1)
    REQUIRE(v.ok());
    // C(0.5) of a cubic Bezier is (P0 + 3 P1 + 3 P2 + P3) / 8: x = (0 - 1.5 + 12 + 6) / 8.
    const double x_half = (0.0 + 3 * -0.5 + 3 * 4.0 + 6.0) / 8.0;
    auto solved = grade(v.value(), v->solution, {{"x-half", x_half + 0.005}, {"degree", 1}});
    REQUIRE_MESSAGE(solved.ok(), solved.error());
    CHECK(solved->max_score == 4);
    CHECK(solved->score == 4);
    CHECK(solved->passed);
    REQUIRE(solved->goals.size() == 1);
    CHECK(solved->goals[0].label == "p'(0) = (\xE2\x88\x92" "1.5, 3)");
    CHECK(solved->goals[0].points == 2);
    CHECK(solved->goals[0].measured <= 0.15);
    CHECK(solved->goals[0].feedback.find("Three times P1 - P0.") != std::string::npos);
    CHECK(solved->questions[0].pass);
    CHECK(solved->questions[0].measured == doctest::Approx(x_half));
    CHECK(solved->questions[1].pass);
    CHECK(solved->questions[1].measured == 1);  // the index of the option "3"
    CHECK(solved->questions[1].measured_text == "3");

    auto wrong = grade(v.value(), v->solution, {{"x-half", x_half + 0.02}, {"degree", 0}});
    REQUIRE(wrong.ok());
    CHECK(wrong->score == 2);
    CHECK(!wrong->passed);
    CHECK(!wrong->questions[0].pass);
    CHECK(!wrong->questions[1].pass);
    auto unanswered = grade(v.value(), v->solution, {});
    CHECK(unanswered->questions[0].feedback == "Not answered yet.");

    auto start = grade(v.value(), v->start, {{"x-half", 0}, {"degree", 1}});
    REQUIRE(start.ok());
    CHECK(!start->goals[0].pass);
    CHECK(start->goals[0].points == 0);
    CHECK(start->goals[0].feedback.find("Put P1 a third of the way.") != std::string::npos);

    const Json report = report_json(solved.value());
    CHECK(report["score"] == 4);
    CHECK(report["max"] == 4);
    CHECK(report["passed"] == true);
    CHECK(report["goals"][0]["id"] == "tangent");
    for (const char* key : {"id", "label", "pass", "points", "max", "measured", "measured_text", "feedback"})
        CHECK(report["goals"][0].contains(key));
    CHECK(report["questions"].size() == 2);

    // pass_score: passed below the maximum.
    const Exercise lenient = changed([](Json& d) { d["pass_score"] = 2; });
    auto lv = make_variant(lenient, 1234567);
    CHECK(grade(lv.value(), lv->solution, {})->passed);
    CHECK(!grade(lv.value(), lv->start, {{"degree", 1}})->passed);

    // A moved locked point is refused, not graded.
    auto locked = grade(v.value(), with_points(v->solution, "[[1, 0], [-0.5, 1], [4, 1], [6, 0]]"), {});
    REQUIRE(!locked.ok());
    CHECK(locked.error() == "P0 is fixed in this exercise.");
}

TEST_CASE("exercise grading: validate_variant: the solution passes, the start fails, each mistake fails its goals") {
    const Exercise ex = read_ok(kTangentExercise);
    for (std::uint64_t seed = 0; seed < 20; ++seed) {
        auto v = make_variant(ex, seed);
        REQUIRE(v.ok());
        auto ok = validate_variant(v.value());
        CHECK_MESSAGE(ok.ok(), ok.error());
    }

    const Exercise bad_solution = changed([](Json& d) { d["solution"]["points"][1] = Json::array({"= tx / 3 + 1", "= ty / 3"}); });
    auto e1 = validate_variant(make_variant(bad_solution, 1).value());
    REQUIRE(!e1.ok());
    CHECK(e1.error().find("the solution (seed 1) fails \"tangent\"") == 0);

    const Exercise passing_start = changed([](Json& d) {
        d["start"]["points"][1] = Json::array({"= tx / 3", "= ty / 3"});
        d["questions"] = Json::array();
    });
    auto e2 = validate_variant(make_variant(passing_start, 1).value());
    REQUIRE(!e2.ok());
    CHECK(e2.error().find("the start (seed 1) already passes") == 0);

    const Exercise bad_mistake = changed([](Json& d) { d["mistakes"][0]["state"] = d["solution"]; });
    auto e3 = validate_variant(make_variant(bad_mistake, 1).value());
    REQUIRE(!e3.ok());
    CHECK(e3.error().find("mistake 0 (P1 at the tangent itself) (seed 1) passes goal \"tangent\"") == 0);

    const Exercise locked_solution = changed([](Json& d) { d["solution"]["points"][0] = Json::array({0.5, 0}); });
    auto e4 = validate_variant(make_variant(locked_solution, 1).value());
    REQUIRE(!e4.ok());
    CHECK(e4.error().find("P0 is fixed in this exercise.") != std::string::npos);

    const Exercise no_option = changed([](Json& d) { d["questions"][1]["options"][1]["value"] = 5; });
    auto e5 = validate_variant(make_variant(no_option, 1).value());
    REQUIRE(!e5.ok());
    CHECK(e5.error().find("question \"degree\"") == 0);
}
