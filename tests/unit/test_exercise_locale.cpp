// An exercise in another language: its texts come from the catalog
// (msgctxt "exercise") and get the variant's values after translation, the
// core's own sentences (check feedback, grading verdicts, lock notices) are
// translated where they are made, an error's English message stays English
// for the CLI, and with English installed again every byte is as before.
#include <string>

#include <doctest/doctest.h>

#include "exercise/grading.hpp"
#include "exercise/resolve.hpp"
#include "exercise/variant.hpp"
#include "exercise_fixtures.hpp"
#include "i18n/catalog.hpp"
#include "i18n/error_text.hpp"
#include "i18n/translate.hpp"

using namespace splinelab;

namespace {

// The fixture with a fail text that names the varied values.
std::string exercise_text() {
    std::string text = test::kTangentExercise;
    const std::string fail = "Put P1 a third of the way.";
    text.replace(text.find(fail), fail.size(), "Put P1 a third of the way to ({tx}, {ty}).");
    return text;
}

std::string catalog_json(const std::string& messages) {
    std::string plural = "[";
    for (int n = 0; n < 200; ++n) plural += n ? ",0" : "0";
    return R"({"format": "splinelab-catalog", "version": 1, "locale": "xx", "name": "Test", "plural": )" + plural +
           R"(], "messages": )" + messages + "}";
}

// Translations of the exercise's title and fail text, of the tangent
// check's sentence and of "at u = {u}", a verdict and a lock notice; the
// placeholders in another order than the English, as a translation may.
const char* const kMessages = R"({
  "exercise\u0004The tangent at the start": "Die Tangente am Anfang",
  "exercise\u0004Put P1 a third of the way to ({tx}, {ty}).": "Setze P1 auf ein Drittel von ({tx}, {ty}).",
  "The tangent {where} is {vector}, {distance} from {target} (tolerance {tolerance}).":
      "Abstand {distance} zu {target} (Toleranz {tolerance}): die Tangente {where} ist {vector}.",
  "at u = {u}": "bei u = {u}",
  "Not answered yet.": "Noch nicht beantwortet.",
  "P{index} is fixed in this exercise.": "P{index} ist in dieser Aufgabe fest."
})";

struct EnglishAfter {
    ~EnglishAfter() { i18n::install(i18n::Catalog()); }
};

std::string report_of(const exercise::Variant& v) {
    auto report = exercise::grade(v, v.start, {});
    REQUIRE_MESSAGE(report.ok(), report.error());
    return exercise::report_json(report.value()).dump();
}

}  // namespace

TEST_CASE("an exercise's texts and the core's sentences follow the installed catalog") {
    EnglishAfter english;
    i18n::install(i18n::Catalog());
    const exercise::Exercise ex = test::read_ok(exercise_text());
    const std::uint64_t seed = 3;
    auto english_variant = exercise::make_variant(ex, seed);
    REQUIRE_MESSAGE(english_variant.ok(), english_variant.error());
    const std::string english_report = report_of(english_variant.value());
    const std::string english_title = english_variant->exercise.title;
    CHECK(english_title == "The tangent at the start");

    Result<i18n::Catalog> catalog = i18n::Catalog::parse(catalog_json(kMessages));
    REQUIRE_MESSAGE(catalog.ok(), catalog.error());
    i18n::install(std::move(catalog).value());

    // The variant again, after the language changed: the same values, the texts translated.
    auto variant = exercise::relocalized(ex, english_variant.value());
    REQUIRE_MESSAGE(variant.ok(), variant.error());
    const exercise::Variant& v = variant.value();
    REQUIRE(v.values.size() == 2);
    CHECK(v.values == english_variant->values);
    const std::string tx = exercise::value_text(v.values[0].second), ty = exercise::value_text(v.values[1].second);
    CHECK(v.exercise.title == "Die Tangente am Anfang");
    CHECK(v.exercise.goals[0].fail_text == "Setze P1 auf ein Drittel von (" + tx + ", " + ty + ").");
    // A text the catalog does not know stays as written, its values put in.
    CHECK(v.exercise.hints[0].text == "Divide (" + tx + ", " + ty + ") by 3.");
    CHECK(v.exercise.goals[0].label == "p'(0) = (" + tx + ", " + ty + ")");
    // make_variant from the seed gives the same variant as relocalized.
    auto drawn = exercise::make_variant(ex, seed);
    REQUIRE(drawn.ok());
    CHECK(drawn->exercise.title == v.exercise.title);
    CHECK(drawn->exercise.goals[0].fail_text == v.exercise.goals[0].fail_text);

    // The start fails the goal: the check's sentence, then the goal's fail text, both translated.
    auto report = exercise::grade(v, v.start, {});
    REQUIRE_MESSAGE(report.ok(), report.error());
    const std::string& feedback = report->goals[0].feedback;
    INFO(feedback);
    CHECK(feedback.rfind("Abstand ", 0) == 0);
    CHECK(feedback.find(": die Tangente bei u = 0 ist (6, \xE2\x88\x92" "3). ") != std::string::npos);
    CHECK(feedback.find("(" + tx + ", " + ty + ") (Toleranz 0.15)") != std::string::npos);
    CHECK(feedback.size() > v.exercise.goals[0].fail_text.size());
    CHECK(feedback.substr(feedback.size() - v.exercise.goals[0].fail_text.size()) == v.exercise.goals[0].fail_text);
    CHECK(report->questions[0].feedback == "Noch nicht beantwortet.");

    // A refused edit: the notice translated for the page, the message English for the CLI.
    state::Json moved = v.start;
    moved["points"][0][0] = 1.0;
    auto refused = exercise::grade(v, moved, {});
    REQUIRE_FALSE(refused.ok());
    CHECK(refused.error() == "P0 is fixed in this exercise.");
    CHECK(i18n::error_text(refused.failure()) == "P0 ist in dieser Aufgabe fest.");

    // English again: byte for byte what it was.
    i18n::install(i18n::Catalog());
    auto back = exercise::relocalized(ex, v);
    REQUIRE(back.ok());
    CHECK(back->exercise.title == english_title);
    CHECK(back->exercise.goals[0].fail_text == english_variant->exercise.goals[0].fail_text);
    CHECK(report_of(back.value()) == english_report);
}
