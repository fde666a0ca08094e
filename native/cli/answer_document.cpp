#include "answer_document.hpp"

#include <algorithm>
#include <cmath>

#include "exercise/exercise.hpp"
#include "exercise/seeded_random.hpp"
#include "state/limits.hpp"

namespace splinelab::cli {
namespace {

using state::Json;

const std::vector<std::string> kAnswerFields = {"format", "version", "exercise", "seed", "state", "answers"};

// The answer document wraps a state document, one level deeper than the
// state format's own nesting limit.
constexpr int kMaxAnswerNesting = state::limits::kMaxNestingDepth + 1;

Result<Json> parse_bounded(const std::string& text) {
    int depth = 0;
    const Json::parser_callback_t measure = [&depth](int d, Json::parse_event_t, Json&) {
        depth = std::max(depth, d);
        return true;
    };
    Json doc = Json::parse(text, measure, false);
    if (doc.is_discarded()) return make_error(ErrorCode::parse, "the answer is not valid JSON");
    if (depth > kMaxAnswerNesting)
        return make_error(ErrorCode::out_of_range, "the answer nests " + std::to_string(depth) +
                                                       " levels deep, more than the limit of " +
                                                       std::to_string(kMaxAnswerNesting));
    if (!doc.is_object()) return make_error(ErrorCode::parse, "the answer must be a JSON object");
    return doc;
}

// `where`: "" for a bare state document, "\"state\" " inside an answer document.
Result<std::string> state_demo(const Json& state, const std::string& where) {
    if (!state.is_object())
        return make_error(ErrorCode::wrong_type, where + "must be a state document (a JSON object)");
    if (!state.contains("demo") || !state["demo"].is_string())
        return make_error(ErrorCode::invalid, where + "has no string field \"demo\": a state document names its demo");
    return state["demo"].get<std::string>();
}

Result<exercise::Answers> read_answers(const Json& doc) {
    exercise::Answers answers;
    if (!doc.contains("answers")) return answers;
    const Json& a = doc["answers"];
    if (!a.is_object())
        return make_error(ErrorCode::wrong_type, "\"answers\" must be an object {\"question-id\": number}", "answers");
    for (auto it = a.begin(); it != a.end(); ++it) {
        const std::string field = "\"answers\".\"" + it.key() + "\"";
        if (!it.value().is_number() || !std::isfinite(it.value().get<double>()))
            return make_error(
                ErrorCode::wrong_type,
                field + " must be a number (a choice's option index from 0), got " + state::describe(it.value()),
                "answers");
        answers.emplace_back(it.key(), it.value().get<double>());
    }
    return answers;
}

Result<HandedIn> read_answer_document(const Json& doc) {
    SPLINELAB_TRY(known, state::check_known_fields(doc, kAnswerFields));
    (void)known;
    if (!doc.contains("version") || !doc["version"].is_number_integer())
        return make_error(ErrorCode::invalid, "an answer document needs \"version\": " + std::to_string(kAnswerVersion),
                          "version");
    if (doc["version"].get<long long>() != kAnswerVersion)
        return make_error(ErrorCode::out_of_range,
                          "unsupported answer version " + state::describe(doc["version"]) +
                              " (this build reads version " + std::to_string(kAnswerVersion) + ")",
                          "version");
    if (!doc.contains("exercise") || !doc["exercise"].is_string())
        return make_error(ErrorCode::invalid,
                          "an answer document needs \"exercise\": the id of the exercise it answers", "exercise");
    HandedIn h;
    h.answer_document = true;
    h.exercise = doc["exercise"].get<std::string>();
    if (doc.contains("seed")) {
        const Json& s = doc["seed"];
        // The parser gives a whole number from 0 up as unsigned; anything else is refused.
        if (!s.is_number_unsigned() || s.get<std::uint64_t>() > exercise::kMaxSeed)
            return make_error(ErrorCode::out_of_range,
                              "\"seed\" must be a whole number from 0 to " + std::to_string(exercise::kMaxSeed) +
                                  ", got " + state::describe(s),
                              "seed");
        h.seed = s.get<std::uint64_t>();
    }
    if (!doc.contains("state"))
        return make_error(ErrorCode::invalid, "an answer document needs \"state\": the scene handed in", "state");
    SPLINELAB_TRY(demo, state_demo(doc["state"], "\"state\" "));
    h.demo = demo;
    h.state = doc["state"];
    SPLINELAB_TRY(answers, read_answers(doc));
    h.answers = std::move(answers);
    return h;
}

}  // namespace

Result<HandedIn> read_handed_in(const std::string& text) {
    SPLINELAB_TRY(doc, parse_bounded(text));
    if (doc.contains("format")) {
        const Json& format = doc["format"];
        if (format == kAnswerFormat) return read_answer_document(doc);
        if (format == exercise::kExerciseFormat)
            return make_error(ErrorCode::parse,
                              "this is an exercise, not an answer (the exercise comes first: splinelab check "
                              "EXERCISE.json ANSWER.json)",
                              "format");
        return make_error(ErrorCode::parse,
                          "\"format\" must be \"" + std::string(kAnswerFormat) +
                              "\" (or absent, for a state document), got " + state::describe(format),
                          "format");
    }
    HandedIn h;
    SPLINELAB_TRY(demo, state_demo(doc, "the answer "));
    h.demo = demo;
    h.state = std::move(doc);
    return h;
}

}  // namespace splinelab::cli
