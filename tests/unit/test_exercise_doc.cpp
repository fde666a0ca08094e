// docs/exercise-format.md is tested like the state format's doc: every
// exercise in it reads and validates, every goal and question written alone
// runs on one of the state format's example scenes, and its Limits table
// lists exactly the constants of exercise_limits.hpp with their values.
#include <doctest/doctest.h>

#include <cmath>
#include <map>
#include <regex>
#include <string>
#include <vector>

#include "exercise/checks.hpp"
#include "exercise/exercise_limits.hpp"
#include "exercise/grading.hpp"
#include "exercise/scene_model.hpp"
#include "limits_table.hpp"

using namespace splinelab;
using namespace splinelab::exercise;

using splinelab::test::read_text;

namespace {

std::vector<std::string> json_blocks(const std::string& doc) {
    std::vector<std::string> blocks;
    const std::regex block("```json\\n([\\s\\S]*?)```");
    for (std::sregex_iterator it(doc.begin(), doc.end(), block), end; it != end; ++it) blocks.push_back((*it)[1]);
    return blocks;
}

// A block holds one JSON value, or several objects one after another (the
// questions' example): each top-level object, by counting braces outside strings.
std::vector<Json> values_of(const std::string& block) {
    const Json whole = Json::parse(block, nullptr, false);
    if (!whole.is_discarded()) return {whole};
    std::vector<Json> values;
    int depth = 0;
    bool in_string = false;
    std::size_t begin = 0;
    for (std::size_t i = 0; i < block.size(); ++i) {
        const char c = block[i];
        if (in_string) {
            if (c == '\\') ++i;
            else if (c == '"') in_string = false;
            continue;
        }
        if (c == '"') in_string = true;
        if (c == '{' && depth++ == 0) begin = i;
        if (c == '}' && --depth == 0) values.push_back(Json::parse(block.substr(begin, i - begin + 1), nullptr, false));
    }
    return values;
}

bool has_expression(const Json& v) {
    if (v.is_string()) return !v.get<std::string>().empty() && v.get<std::string>()[0] == '=';
    if (!v.is_structured()) return false;  // a scalar iterates over itself
    for (const auto& item : v)
        if (has_expression(item)) return true;
    return false;
}

// The state format's examples, one scene of every demo and more.
const std::vector<SceneModel>& example_scenes() {
    static const std::vector<SceneModel> scenes = [] {
        std::vector<SceneModel> out;
        for (const auto& block : json_blocks(read_text(SPLINELAB_STATE_FORMAT_DOC)))
            for (const auto& value : values_of(block))
                if (auto scene = SceneModel::load(value)) out.push_back(std::move(scene).value());
        return out;
    }();
    return scenes;
}

}  // namespace

TEST_CASE("every exercise in docs/exercise-format.md reads and validates") {
    int exercises = 0;
    for (const auto& block : json_blocks(read_text(SPLINELAB_EXERCISE_FORMAT_DOC))) {
        const Json doc = Json::parse(block, nullptr, false);
        if (!doc.is_object() || doc.value("format", "") != kExerciseFormat) continue;
        ++exercises;
        CAPTURE(block.substr(0, 120));
        auto ex = read_exercise(block);
        REQUIRE_MESSAGE(ex.ok(), ex.error());
        for (std::uint64_t seed = 0; seed < (ex->vary.empty() ? 1u : 20u); ++seed) {
            auto v = make_variant(ex.value(), seed);
            REQUIRE_MESSAGE(v.ok(), v.error());
            auto valid = validate_variant(v.value());
            CHECK_MESSAGE(valid.ok(), valid.error());
        }
    }
    CHECK(exercises >= 1);
}

TEST_CASE("exercise doc: every goal and question written alone runs on one of the state format's examples") {
    REQUIRE(example_scenes().size() >= 17);
    int items = 0;
    for (const auto& block : json_blocks(read_text(SPLINELAB_EXERCISE_FORMAT_DOC)))
        for (const auto& value : values_of(block)) {
            if (!value.is_object() || value.contains("format") || has_expression(value)) continue;
            const bool goal = value.contains("check");
            const bool question = value.contains("answer") && value["answer"].is_object();
            if (!goal && !question) continue;
            ++items;
            Json item = goal ? value : value["answer"];
            for (const char* own : {"id", "label", "points", "pass", "fail"}) item.erase(own);
            const std::string text = value.dump();
            CAPTURE(text);
            bool runs = false;
            std::string last_error;
            for (const auto& scene : example_scenes()) {
                if (goal) {
                    auto r = run_check(item, scene);
                    runs = runs || r.ok();
                    if (!r) last_error = r.error();
                } else {
                    auto r = run_measure(item, scene);
                    runs = runs || r.ok();
                    if (!r) last_error = r.error();
                }
            }
            CHECK_MESSAGE(runs, last_error);
        }
    CHECK(items >= 2);
}

TEST_CASE("docs/exercise-format.md's limits table lists exactly the constants of exercise_limits.hpp") {
    const std::string doc = read_text(SPLINELAB_EXERCISE_FORMAT_DOC);
    const std::string header = read_text(SPLINELAB_EXERCISE_LIMITS_HEADER);
    const std::map<std::string, double> values = {
        {"kMaxExerciseBytes", double(limits::kMaxExerciseBytes)},
        {"kMaxExerciseNesting", limits::kMaxExerciseNesting},
        {"kMaxTextLength", double(limits::kMaxTextLength)},
        {"kMaxIdLength", double(limits::kMaxIdLength)},
        {"kMaxGoals", double(limits::kMaxGoals)},
        {"kMaxQuestions", double(limits::kMaxQuestions)},
        {"kMaxHints", double(limits::kMaxHints)},
        {"kMaxVariables", double(limits::kMaxVariables)},
        {"kMaxMistakes", double(limits::kMaxMistakes)},
        {"kMinOptions", double(limits::kMinOptions)},
        {"kMaxOptions", double(limits::kMaxOptions)},
        {"kMaxItemPoints", limits::kMaxItemPoints},
        {"kMaxAttempts", limits::kMaxAttempts},
        {"kMaxEditablePaths", double(limits::kMaxEditablePaths)},
        {"kMaxPathIndex", double(limits::kMaxPathIndex)},
        {"kMaxVariableValue", limits::kMaxVariableValue},
        {"kMaxVariableSteps", limits::kMaxVariableSteps},
        {"kMaxTolerance", limits::kMaxTolerance},
        {"kMaxExpressionLength", double(limits::kMaxExpressionLength)},
        {"kMaxExpressionDepth", limits::kMaxExpressionDepth},
        {"kMaxSeed", double(limits::kMaxSeed)}};

    test::check_limits_table(doc, header, values);
}
