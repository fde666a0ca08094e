// The exercise reader: every field typed and bounded, and each refusal
// names the field by its path, in Error::field and in the message.
#include <doctest/doctest.h>

#include <functional>
#include <string>

#include "exercise/exercise_limits.hpp"
#include "exercise_fixtures.hpp"

using namespace splinelab;
using namespace splinelab::exercise;
using splinelab::test::kTangentExercise;

namespace {

struct Case {
    const char* field;  // the path the error must name
    std::function<void(Json&)> change;
};

Json repeated(const Json& item, std::size_t n) {
    Json a = Json::array();
    for (std::size_t i = 0; i < n; ++i) a.push_back(item);
    return a;
}

Json goal(const std::string& id) { return {{"id", id}, {"check", "point_count"}, {"at_least", 1}}; }

}  // namespace

TEST_CASE("exercise reader: the shared tangent exercise reads, with every field as written") {
    auto ex = read_exercise(kTangentExercise);
    REQUIRE_MESSAGE(ex.ok(), ex.error());
    CHECK(ex->id == "test-tangent");
    CHECK(ex->demo == "bezier");
    REQUIRE(ex->vary.size() == 2);
    CHECK(ex->vary[0].name == "tx");
    CHECK(ex->vary[0].min == -3);
    CHECK(ex->vary[0].step == 1.5);
    CHECK(ex->editable == std::vector<std::string>{"points[1]"});
    REQUIRE(ex->goals.size() == 1);
    CHECK(ex->goals[0].points == 2);
    CHECK(ex->goals[0].check == Json::parse(R"({"check": "tangent", "u": 0, "equals": ["= tx", "= ty"], "tolerance": 0.15})"));
    CHECK(ex->goals[0].pass_text == "Three times P1 - P0.");
    REQUIRE(ex->questions.size() == 2);
    CHECK(ex->questions[0].kind == QuestionKind::number);
    CHECK(ex->questions[0].tolerance == 0.01);
    CHECK(ex->questions[1].kind == QuestionKind::choice);
    CHECK(ex->questions[1].options.size() == 3);
    CHECK(ex->hints[0].after == 1);
    CHECK(ex->show_solution_after == 2);
    CHECK(ex->attempts == 0);
    CHECK(ex->pass_score == -1);
    CHECK(!ex->live);
    CHECK(ex->mistakes[0].fails == std::vector<std::string>{"tangent"});
}

TEST_CASE("exercise reader: every field's bad value is refused, naming the field") {
    const std::string long_text(limits::kMaxTextLength + 1, 'a');
    const std::vector<Case> cases = {
        {"format", [](Json& d) { d.erase("format"); }},
        {"format", [](Json& d) { d["format"] = "splinelab-state"; }},
        {"version", [](Json& d) { d["version"] = 2; }},
        {"version", [](Json& d) { d["version"] = "1"; }},
        {"titel", [](Json& d) { d["titel"] = "typo"; }},
        {"id", [](Json& d) { d["id"] = "Bad_Id"; }},
        {"id", [](Json& d) { d["id"] = std::string(limits::kMaxIdLength + 1, 'a'); }},
        {"id", [](Json& d) { d["id"] = ""; }},
        {"demo", [](Json& d) { d["demo"] = "bezir"; }},
        {"demo", [](Json& d) { d.erase("demo"); }},
        {"topic", [](Json& d) { d["topic"] = 3; }},
        {"title", [](Json& d) { d.erase("title"); }},
        {"title", [](Json& d) { d["title"] = "two\nlines"; }},
        {"prompt", [long_text](Json& d) { d["prompt"] = long_text; }},
        {"vary", [](Json& d) { d["vary"] = "tx"; }},
        {"vary", [](Json& d) { d["vary"] = repeated(d["vary"][0], limits::kMaxVariables + 1); }},
        {"vary[0].name", [](Json& d) { d["vary"][0]["name"] = "pi"; }},
        {"vary[0].name", [](Json& d) { d["vary"][0]["name"] = "2x"; }},
        {"vary[1].name", [](Json& d) { d["vary"][1]["name"] = "tx"; }},
        {"vary[0].max", [](Json& d) { d["vary"][0]["max"] = -4; }},
        {"vary[0].min", [](Json& d) { d["vary"][0]["min"] = -2e6; }},
        {"vary[0].min", [](Json& d) { d["vary"][0].erase("min"); }},
        {"vary[0].step", [](Json& d) { d["vary"][0]["step"] = -1; }},
        {"vary[0].step", [](Json& d) { d["vary"][0]["step"] = 1e-12; }},
        {"vary[0].stp", [](Json& d) { d["vary"][0]["stp"] = 1; }},
        {"start", [](Json& d) { d.erase("start"); }},
        {"start", [](Json& d) { d["start"] = Json::array(); }},
        {"start.version", [](Json& d) { d["start"]["version"] = 1; }},
        {"start.points", [](Json& d) { d["start"]["points"] = "none"; }},
        {"start", [](Json& d) { d["start"]["tension"] = 1; }},  // the state reader says "unknown field \"tension\""
        {"start.points[1][0]", [](Json& d) { d["start"]["points"][1][0] = "= q"; }},
        {"editable", [](Json& d) { d["editable"] = repeated("points", limits::kMaxEditablePaths + 1); }},
        {"editable[0]", [](Json& d) { d["editable"][0] = "points[x]"; }},
        {"editable[0]", [](Json& d) { d["editable"][0] = "points[1"; }},
        {"editable[0]", [](Json& d) { d["editable"][0] = 1; }},
        {"editable[0]", [](Json& d) { d["editable"][0] = "tensoin"; }},
        {"goals", [](Json& d) { d["goals"] = repeated(goal("g"), limits::kMaxGoals + 1); }},
        {"goals", [](Json& d) {
             d["goals"] = Json::array();
             d["questions"] = Json::array();
         }},
        {"goals[0]", [](Json& d) { d["goals"][0] = 7; }},
        {"goals[0].id", [](Json& d) { d["goals"][0]["id"] = "Tangent!"; }},
        {"goals[1].id", [](Json& d) { d["goals"].push_back(goal("tangent")); }},
        {"questions[0].id", [](Json& d) { d["questions"][0]["id"] = "tangent"; }},
        {"goals[0].check", [](Json& d) { d["goals"][0].erase("check"); }},
        {"goals[0].check", [](Json& d) { d["goals"][0]["check"] = 3; }},
        {"goals[0].points", [](Json& d) { d["goals"][0]["points"] = 101; }},
        {"goals[0].points", [](Json& d) { d["goals"][0]["points"] = -1; }},
        {"goals[0].label", [](Json& d) { d["goals"][0]["label"] = 5; }},
        {"goals[0].pass", [long_text](Json& d) { d["goals"][0]["pass"] = long_text; }},
        {"goals[0].fail", [](Json& d) { d["goals"][0]["fail"] = false; }},
        {"goals[0].equals[1]", [](Json& d) { d["goals"][0]["equals"][1] = "= ty +"; }},
        {"goals[0]", [](Json& d) { d["goals"][0]["check"] = "ik_reached"; }},  // not a check of bezier
        {"questions", [](Json& d) { d["questions"] = repeated(d["questions"][0], limits::kMaxQuestions + 1); }},
        {"questions[0].kind", [](Json& d) { d["questions"][0]["kind"] = "text"; }},
        {"questions[0].kind", [](Json& d) { d["questions"][0].erase("kind"); }},
        {"questions[0].prompt", [](Json& d) { d["questions"][0].erase("prompt"); }},
        {"questions[0].answer", [](Json& d) { d["questions"][0].erase("answer"); }},
        {"questions[0].answer.measure", [](Json& d) { d["questions"][0]["answer"].erase("measure"); }},
        {"questions[0].answer", [](Json& d) { d["questions"][0]["answer"]["measure"] = "ik_residual"; }},
        {"questions[0].tolerance", [](Json& d) { d["questions"][0]["tolerance"] = -0.1; }},
        {"questions[0].options", [](Json& d) { d["questions"][0]["options"] = d["questions"][1]["options"]; }},
        {"questions[0].hint", [](Json& d) { d["questions"][0]["hint"] = "no such field"; }},
        {"questions[1].options", [](Json& d) { d["questions"][1]["options"].erase(1); d["questions"][1]["options"].erase(1); }},
        {"questions[1].options", [](Json& d) { d["questions"][1].erase("options"); }},
        {"questions[1].options", [](Json& d) {
             d["questions"][1]["options"] = repeated(d["questions"][1]["options"][0], limits::kMaxOptions + 1);
         }},
        {"questions[1].options[0].value", [](Json& d) { d["questions"][1]["options"][0].erase("value"); }},
        {"questions[1].options[0].value", [](Json& d) { d["questions"][1]["options"][0]["value"] = Json::object(); }},
        {"questions[1].options[2].text", [](Json& d) { d["questions"][1]["options"][2]["text"] = Json::array(); }},
        {"questions[1].tolerance", [](Json& d) { d["questions"][1]["tolerance"] = 0.1; }},
        {"hints", [](Json& d) { d["hints"] = repeated(d["hints"][0], limits::kMaxHints + 1); }},
        {"hints[0].after", [](Json& d) { d["hints"][0]["after"] = 0; }},
        {"hints[0].after", [](Json& d) { d["hints"][0]["after"] = 1.5; }},
        {"hints[0].text", [](Json& d) { d["hints"][0].erase("text"); }},
        {"solution", [](Json& d) { d.erase("solution"); }},
        {"solution", [](Json& d) { d["solution"] = 1; }},
        {"solution.points", [](Json& d) { d["solution"]["points"] = "none"; }},
        {"show_solution_after", [](Json& d) { d["show_solution_after"] = -1; }},
        {"show_solution_after", [](Json& d) { d["show_solution_after"] = limits::kMaxAttempts + 1; }},
        {"attempts", [](Json& d) { d["attempts"] = limits::kMaxAttempts + 1; }},
        {"attempts", [](Json& d) { d["attempts"] = "3"; }},
        {"pass_score", [](Json& d) { d["pass_score"] = 5; }},  // the maximum is 4
        {"live", [](Json& d) { d["live"] = "yes"; }},
        {"mistakes", [](Json& d) { d["mistakes"] = repeated(d["mistakes"][0], limits::kMaxMistakes + 1); }},
        {"mistakes[0].fails", [](Json& d) { d["mistakes"][0]["fails"] = Json::array(); }},
        {"mistakes[0].fails[0]", [](Json& d) { d["mistakes"][0]["fails"][0] = "nope"; }},
        {"mistakes[0].fails[0]", [](Json& d) { d["mistakes"][0]["fails"][0] = 3; }},
        {"mistakes[0].state.demo", [](Json& d) { d["mistakes"][0]["state"]["demo"] = "lagrange"; }},
        {"solution.version", [](Json& d) { d["solution"]["version"] = 1; }},
        {"mistakes[0].state", [](Json& d) { d["mistakes"][0].erase("state"); }},
        {"mistakes[0].state.points", [](Json& d) { d["mistakes"][0]["state"]["points"] = 3; }},
        {"mistakes[0].why", [](Json& d) { d["mistakes"][0]["why"] = ""; }},
    };
    for (const auto& c : cases) {
        Json doc = Json::parse(kTangentExercise);
        c.change(doc);
        const std::string field = c.field;
        CAPTURE(field);
        auto ex = read_exercise_json(doc);
        REQUIRE(!ex.ok());
        CAPTURE(ex.error());
        // The error's field is the path, or a path inside it (a check names its own field).
        const std::string got = ex.failure().field;
        CHECK((got == field || got.rfind(field + ".", 0) == 0 || got.rfind(field + "[", 0) == 0));
        CHECK(ex.error().find(field) != std::string::npos);
    }
}

TEST_CASE("exercise reader: the bounds themselves are accepted") {
    Json doc = Json::parse(kTangentExercise);
    doc["prompt"] = std::string(limits::kMaxTextLength, 'a');
    std::string accents;
    for (std::size_t i = 0; i < limits::kMaxTextLength; ++i) accents += "\xC3\xA9";  // 2000 characters, 4000 bytes
    doc["title"] = accents;
    doc["id"] = std::string(limits::kMaxIdLength, 'a');
    doc["goals"][0]["points"] = limits::kMaxItemPoints;
    doc["attempts"] = limits::kMaxAttempts;
    doc["show_solution_after"] = 0;
    doc["hints"][0]["after"] = limits::kMaxAttempts;
    doc["pass_score"] = 4;
    for (std::size_t i = 1; i < limits::kMaxGoals; ++i) doc["goals"].push_back(goal("g" + std::to_string(i)));
    doc["pass_score"] = 4 + limits::kMaxGoals - 1;
    auto ex = read_exercise_json(doc);
    CHECK_MESSAGE(ex.ok(), ex.error());
    doc["title"] = accents + "\xC3\xA9";
    CHECK(read_exercise_json(doc).error() == "\"title\" has 2001 characters, more than the limit of 2000");
}

TEST_CASE("exercise reader: read_exercise refuses large, deep and malformed text before reading a field") {
    CHECK(read_exercise("{").error() == "the exercise is not valid JSON");
    CHECK(read_exercise("[]").error() == "an exercise must be a JSON object");
    const std::string big = std::string(kTangentExercise) + std::string(limits::kMaxExerciseBytes, ' ');
    CHECK(read_exercise(big).error().find("too large") != std::string::npos);
    CHECK(read_exercise(std::string(kTangentExercise) + std::string(limits::kMaxExerciseBytes - 2000, ' ')).ok());
    const std::string deep = R"({"format": "splinelab-exercise", "x": )" + std::string(40, '[') + std::string(40, ']') + "}";
    CHECK(read_exercise(deep).error().find("levels deep, more than the limit of 32") != std::string::npos);
    const std::string at_limit = R"({"format": "splinelab-exercise", "x": )" + std::string(31, '[') + std::string(31, ']') + "}";
    CHECK(read_exercise(at_limit).error().find("nests") == std::string::npos);
}
