// Seeded variants: the values drawn from the seed, every "= expression"
// resolved, {name} in the texts, and the full documents.
#include <doctest/doctest.h>

#include <set>

#include "exercise/resolve.hpp"
#include "exercise/seeded_random.hpp"
#include "exercise/variant.hpp"
#include "exercise_fixtures.hpp"

using namespace splinelab;
using namespace splinelab::exercise;
using splinelab::test::kTangentExercise;
using splinelab::test::read_ok;

TEST_CASE("exercise variants: a seed draws each variable in the order of vary, on its steps") {
    const Exercise ex = read_ok(kTangentExercise);
    // Independently: SplitMix64(1234567) gives units 0.35008 and 0.17364;
    // floor(0.35008 * 5) = 1 step of 1.5 above -3, floor(0.17364 * 3) = 0 above 3.
    auto v = make_variant(ex, 1234567);
    REQUIRE(v.ok());
    CHECK(v->seed == 1234567);
    CHECK(v->values == Variables{{"tx", -1.5}, {"ty", 3.0}});
    // SplitMix64(0): units 0.88331 and 0.43153 -> k = 4 and 1.
    CHECK(make_variant(ex, 0)->values == Variables{{"tx", 3.0}, {"ty", 4.5}});
    CHECK(make_variant(ex, 42)->values == Variables{{"tx", 1.5}, {"ty", 3.0}});

    std::set<std::pair<double, double>> seen;
    for (std::uint64_t seed = 0; seed < 300; ++seed) {
        auto w = make_variant(ex, seed);
        REQUIRE(w.ok());
        REQUIRE(w->values == make_variant(ex, seed)->values);  // the same seed, the same variant
        seen.insert({w->values[0].second, w->values[1].second});
    }
    CHECK(seen.size() == 15);  // every one of the 5 x 3 combinations comes up
}

TEST_CASE("exercise variants: expressions are resolved in the documents, the goals and the mistakes") {
    const Exercise ex = read_ok(kTangentExercise);
    auto v = make_variant(ex, 1234567);  // tx = -1.5, ty = 3
    REQUIRE(v.ok());
    CHECK(v->start == Json::parse(R"({"version": 1, "demo": "bezier", "points": [[0, 0], [2, -1], [4, 1], [6, 0]]})"));
    CHECK(v->solution == Json::parse(R"({"version": 1, "demo": "bezier", "points": [[0, 0], [-0.5, 1], [4, 1], [6, 0]]})"));
    CHECK(v->exercise.goals[0].check["equals"] == Json::parse("[-1.5, 3]"));
    CHECK(v->exercise.mistakes[0].state["points"][1] == Json::parse("[-1.5, 3]"));
    // The exercise read stays as written.
    CHECK(ex.goals[0].check["equals"][0] == "= tx");
}

TEST_CASE("exercise variants: {name} in texts becomes the value, with U+2212 for minus and at most 3 decimals") {
    const Exercise ex = read_ok(kTangentExercise);
    auto v = make_variant(ex, 1234567);
    REQUIRE(v.ok());
    CHECK(v->exercise.prompt == "Move $P_{1}$ so that p'(0) is (\xE2\x88\x92" "1.5, 3).");  // P_{1} is math, not a variable
    CHECK(v->exercise.goals[0].label == "p'(0) = (\xE2\x88\x92" "1.5, 3)");
    CHECK(v->exercise.hints[0].text == "Divide (\xE2\x88\x92" "1.5, 3) by 3.");

    CHECK(value_text(-1.5) == "\xE2\x88\x92" "1.5");
    CHECK(value_text(2) == "2");
    CHECK(value_text(1.0 / 3.0) == "0.333");
    CHECK(value_text(2.0 / 3.0) == "0.667");
    CHECK(value_text(-0.0001) == "0");
    CHECK(value_text(1234.5) == "1234.5");
    CHECK(substitute_values("{a}{b} {c} {}", {{"a", 1}, {"b", -2}}) == "1\xE2\x88\x92" "2 {c} {}");
}

TEST_CASE("exercise variants: without vary every seed gives the same variant; a seed past 2^53 - 1 is refused") {
    std::string text = kTangentExercise;
    const Json doc = Json::parse(text);
    Json fixed = doc;
    fixed.erase("vary");
    fixed["goals"][0]["equals"] = Json::array({1, 3});
    fixed["goals"][0]["label"] = "";
    fixed["solution"]["points"][1] = Json::array({1.0 / 3.0, 1});
    fixed["mistakes"][0]["state"]["points"][1] = Json::array({1, 3});
    fixed["prompt"] = "Make p'(0) (1, 3).";
    fixed["hints"][0]["text"] = "Divide by 3.";
    fixed["goals"][0].erase("label");
    auto ex = read_exercise_json(fixed);
    REQUIRE_MESSAGE(ex.ok(), ex.error());
    auto a = make_variant(ex.value(), 0), b = make_variant(ex.value(), 987654321);
    REQUIRE(a.ok());
    REQUIRE(b.ok());
    CHECK(a->values.empty());
    CHECK(a->start == b->start);
    CHECK(a->solution == b->solution);
    CHECK(!a->exercise.goals[0].label.empty());  // made from the check

    auto past = make_variant(ex.value(), kMaxSeed + 1);
    REQUIRE(!past.ok());
    CHECK(past.failure().field == "seed");
    CHECK(make_variant(ex.value(), kMaxSeed).ok());
}

TEST_CASE("exercise variants: merge_fields replaces the document's fields by the given ones") {
    const Json doc = Json::parse(R"({"version": 1, "demo": "bezier", "points": [[0, 0]], "t": 0.5})");
    const Json merged = merge_fields(doc, Json::parse(R"({"points": [[1, 1], [2, 2]], "overlays": {"hull": true}})"));
    CHECK(merged == Json::parse(R"({"version": 1, "demo": "bezier", "points": [[1, 1], [2, 2]], "t": 0.5,
                                    "overlays": {"hull": true}})"));
    CHECK(merge_fields(doc, Json()) == doc);
}
