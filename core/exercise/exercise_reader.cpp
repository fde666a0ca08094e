// The exercise reader: the structure of docs/exercise-format.md, field by
// field. What a field must be for the demo (a check that fits the scene, a
// start that the state format reads) is left to exercise_scenes.cpp.
#include <algorithm>

#include "exercise.hpp"
#include "exercise_demos.hpp"
#include "exercise_errors.hpp"
#include "exercise_fields.hpp"
#include "exercise_limits.hpp"
#include "exercise_scenes.hpp"
#include "field_path.hpp"

namespace splinelab::exercise {
namespace {

namespace f = fields;

const std::vector<std::string> kFields = {"format", "version", "id", "demo", "topic", "title", "prompt",
                                          "vary", "start", "editable", "goals", "questions", "hints",
                                          "solution", "show_solution_after", "attempts", "pass_score",
                                          "live", "mistakes"};
// A goal's own fields; the rest of its object belongs to its check.
const std::vector<std::string> kGoalFields = {"id", "label", "points", "pass", "fail"};
const std::vector<std::string> kQuestionFields = {"id",      "kind",      "prompt", "options", "answer",
                                                  "tolerance", "points", "pass",    "fail"};

// Names an expression gives a meaning of its own.
const std::vector<std::string> kReservedNames = {"pi",  "sqrt", "abs",   "min",   "max", "sin",
                                                 "cos", "tan",  "atan2", "floor", "round"};

Result<Variable> read_variable(const Json& v, const std::string& where) {
    if (auto ok = f::known_fields(v, where, {"name", "min", "max", "step"}); !ok) return ok.failure();
    SPLINELAB_TRY(name_value, f::find(v, where, "name", true));
    bool fits = name_value->is_string();
    const std::string name = fits ? name_value->get<std::string>() : std::string();
    fits = fits && !name.empty() && name.size() <= limits::kMaxIdLength && !(name[0] >= '0' && name[0] <= '9');
    for (const char c : name) fits = fits && ((c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_');
    if (!fits)
        return f::fail(ErrorCode::invalid, f::at(where, "name"),
                       N_("\"{field}\" must be a name of a-z, 0-9 and '_' not beginning with a digit, got {value}"),
                       {{"value", state::describe(*name_value)}});
    if (std::find(kReservedNames.begin(), kReservedNames.end(), name) != kReservedNames.end())
        return f::fail(ErrorCode::invalid, f::at(where, "name"),
                       N_("\"{field}\" \"{name}\" is a function or constant of expressions"), {{"name", name}});
    const double bound = limits::kMaxVariableValue;
    if (!v.contains("min")) return f::fail(ErrorCode::invalid, f::at(where, "min"), N_("\"{field}\" is missing"));
    if (!v.contains("max")) return f::fail(ErrorCode::invalid, f::at(where, "max"), N_("\"{field}\" is missing"));
    SPLINELAB_TRY(lo, f::number(v, where, "min", 0.0, -bound, bound));
    SPLINELAB_TRY(hi, f::number(v, where, "max", 0.0, lo, bound));
    SPLINELAB_TRY(step, f::number(v, where, "step", 0.0, 0.0, bound));
    if (step > 0.0 && (hi - lo) / step > limits::kMaxVariableSteps)
        return f::fail(ErrorCode::out_of_range, f::at(where, "step"),
                       N_("\"{field}\" gives more than {limit} values from min to max"),
                       {{"limit", std::to_string(long(limits::kMaxVariableSteps))}});
    return Variable{name, lo, hi, step};
}

Result<Goal> read_goal(const Json& g, const std::string& where) {
    if (!g.is_object()) return f::fail(ErrorCode::wrong_type, where, N_("\"{field}\" must be an object"));
    Goal goal;
    SPLINELAB_TRY(id, f::id(g, where, "id"));
    SPLINELAB_TRY(label, f::text(g, where, "label", false, true));
    SPLINELAB_TRY(points, f::number(g, where, "points", 1.0, 0.0, limits::kMaxItemPoints));
    SPLINELAB_TRY(pass, f::text(g, where, "pass", false));
    SPLINELAB_TRY(fail, f::text(g, where, "fail", false));
    SPLINELAB_TRY(kind, f::find(g, where, "check", true));
    if (!kind->is_string()) return f::fail(ErrorCode::wrong_type, f::at(where, "check"), N_("\"{field}\" must be the name of a check"));
    goal.id = id;
    goal.label = label;
    goal.points = points;
    goal.pass_text = pass;
    goal.fail_text = fail;
    goal.check = Json::object();
    for (auto it = g.begin(); it != g.end(); ++it)
        if (std::find(kGoalFields.begin(), kGoalFields.end(), it.key()) == kGoalFields.end())
            goal.check[it.key()] = it.value();
    return goal;
}

Result<Question> read_question(const Json& q, const std::string& where) {
    if (auto ok = f::known_fields(q, where, kQuestionFields); !ok) return ok.failure();
    Question question;
    SPLINELAB_TRY(id, f::id(q, where, "id"));
    SPLINELAB_TRY(kind, f::text(q, where, "kind", true));
    if (kind != "number" && kind != "choice")
        return f::fail(ErrorCode::invalid, f::at(where, "kind"), N_("\"{field}\" must be \"number\" or \"choice\", got \"{kind}\""),
                       {{"kind", kind}});
    question.id = id;
    question.kind = kind == "number" ? QuestionKind::number : QuestionKind::choice;
    SPLINELAB_TRY(prompt, f::text(q, where, "prompt", true));
    SPLINELAB_TRY(points, f::number(q, where, "points", 1.0, 0.0, limits::kMaxItemPoints));
    SPLINELAB_TRY(tolerance, f::number(q, where, "tolerance", 1e-6, 0.0, limits::kMaxTolerance));
    SPLINELAB_TRY(pass, f::text(q, where, "pass", false));
    SPLINELAB_TRY(fail, f::text(q, where, "fail", false));
    question.prompt = prompt;
    question.points = points;
    question.tolerance = tolerance;
    question.pass_text = pass;
    question.fail_text = fail;
    SPLINELAB_TRY(answer, f::object(q, where, "answer", true));
    SPLINELAB_TRY(measure, f::find(answer, f::at(where, "answer"), "measure", true));
    if (!measure->is_string())
        return f::fail(ErrorCode::wrong_type, f::at(where, "answer.measure"), N_("\"{field}\" must be the name of a measure"));
    question.answer = answer;
    const bool choice = question.kind == QuestionKind::choice;
    if (!choice && q.contains("options"))
        return f::fail(ErrorCode::invalid, f::at(where, "options"), N_("\"{field}\" belongs to a choice question only"));
    if (choice && q.contains("tolerance"))
        return f::fail(ErrorCode::invalid, f::at(where, "tolerance"), N_("\"{field}\" belongs to a number question only"));
    SPLINELAB_TRY(options, f::array(q, where, "options", limits::kMaxOptions, choice));
    if (choice && options.size() < limits::kMinOptions)
        return f::fail(ErrorCode::out_of_range, f::at(where, "options"), N_("\"{field}\" needs at least {count} options"),
                       {{"count", std::to_string(limits::kMinOptions)}});
    for (std::size_t i = 0; i < options.size(); ++i) {
        const std::string at = f::at(f::at(where, "options"), i);
        if (auto ok = f::known_fields(options[i], at, {"text", "value"}); !ok) return ok.failure();
        SPLINELAB_TRY(text, f::text(options[i], at, "text", true, true));
        SPLINELAB_TRY(value, f::find(options[i], at, "value", true));
        if (value->is_object() || value->is_null() || value->is_boolean())
            return f::fail(ErrorCode::wrong_type, f::at(at, "value"), N_("\"{field}\" must be a number, a text or an array"));
        question.options.push_back({text, *value});
    }
    return question;
}

Result<Hint> read_hint(const Json& h, const std::string& where) {
    if (auto ok = f::known_fields(h, where, {"after", "text"}); !ok) return ok.failure();
    SPLINELAB_TRY(after, f::integer(h, where, "after", 1, 1, limits::kMaxAttempts));
    SPLINELAB_TRY(text, f::text(h, where, "text", true));
    return Hint{after, text};
}

Result<Mistake> read_mistake(const Json& m, const std::string& where) {
    if (auto ok = f::known_fields(m, where, {"note", "state", "fails"}); !ok) return ok.failure();
    Mistake mistake;
    SPLINELAB_TRY(note, f::text(m, where, "note", false));
    SPLINELAB_TRY(state, f::scene_fields(m, where, "state"));
    SPLINELAB_TRY(fails, f::array(m, where, "fails", limits::kMaxGoals, true));
    if (fails.empty()) return f::fail(ErrorCode::invalid, f::at(where, "fails"), N_("\"{field}\" must name at least one goal"));
    for (std::size_t i = 0; i < fails.size(); ++i) {
        SPLINELAB_TRY(goal, f::id_value(fails[i], f::at(f::at(where, "fails"), i)));
        mistake.fails.push_back(goal);
    }
    mistake.note = note;
    mistake.state = state;
    return mistake;
}

// Reads the entries of an array field with `read`, naming each "field[i]".
template <class T, class Read>
Result<std::vector<T>> read_list(const Json& d, const char* key, std::size_t max_count, Read read) {
    SPLINELAB_TRY(entries, f::array(d, "", key, max_count));
    std::vector<T> out;
    for (std::size_t i = 0; i < entries.size(); ++i) {
        auto item = read(entries[i], f::at(key, i));
        if (!item) return item.failure();
        out.push_back(std::move(item).value());
    }
    return out;
}

Result<void> read_envelope(const Json& d, Exercise& ex) {
    if (!d.is_object()) return make_error(ErrorCode::parse, N_("an exercise must be a JSON object"));
    SPLINELAB_TRY(format, f::find(d, "", "format", true));
    if (!format->is_string() || format->get<std::string>() != kExerciseFormat)
        return f::fail(ErrorCode::parse, "format", N_("\"{field}\" must be \"{format}\""), {{"format", kExerciseFormat}});
    SPLINELAB_TRY(version, f::find(d, "", "version", true));
    if (!version->is_number_integer() || version->get<long long>() != kExerciseVersion)
        return f::fail(ErrorCode::out_of_range, "version", N_("\"{field}\" must be {version} (the version this build reads), got {value}"),
                       {{"version", std::to_string(kExerciseVersion)}, {"value", state::describe(*version)}});
    if (auto ok = f::known_fields(d, "", kFields); !ok) return ok.failure();
    SPLINELAB_TRY(id, f::id(d, "", "id"));
    SPLINELAB_TRY(demo, f::text(d, "", "demo", true));
    if (!is_known_demo(demo))
        return f::fail(ErrorCode::unknown_demo, "demo", N_("\"{field}\" names no demo of Spline Lab: \"{demo}\""),
                       {{"demo", demo.substr(0, 40)}});
    SPLINELAB_TRY(topic, f::text(d, "", "topic", false, true));
    SPLINELAB_TRY(title, f::text(d, "", "title", true, true));
    SPLINELAB_TRY(prompt, f::text(d, "", "prompt", true));
    ex.id = id;
    ex.demo = demo;
    ex.topic = topic;
    ex.title = title;
    ex.prompt = prompt;
    return {};
}

Result<void> read_scenes(const Json& d, Exercise& ex) {
    SPLINELAB_TRY(start, f::scene_fields(d, "", "start"));
    SPLINELAB_TRY(solution, f::scene_fields(d, "", "solution"));
    ex.start = start;
    ex.solution = solution;
    SPLINELAB_TRY(editable, f::array(d, "", "editable", limits::kMaxEditablePaths));
    for (std::size_t i = 0; i < editable.size(); ++i) {
        const std::string where = f::at("editable", i);
        if (!editable[i].is_string())
            return f::fail(ErrorCode::wrong_type, where, N_("\"{field}\" must be a path such as \"points[1]\""));
        auto path = parse_field_path(editable[i].get<std::string>());
        if (!path)
            return compose_error(ErrorCode::invalid, where, N_("\"{field}\": {error}"), {{"field", where}},
                                 {error_arg("error", path.failure())});
        ex.editable.push_back(editable[i].get<std::string>());
    }
    return {};
}

Result<void> read_rules(const Json& d, Exercise& ex) {
    SPLINELAB_TRY(after, f::integer(d, "", "show_solution_after", -1, 0, limits::kMaxAttempts));
    SPLINELAB_TRY(attempts, f::integer(d, "", "attempts", 0, 0, limits::kMaxAttempts));
    SPLINELAB_TRY(live, f::boolean(d, "", "live", false));
    double max_score = 0.0;
    for (const auto& g : ex.goals) max_score += g.points;
    for (const auto& q : ex.questions) max_score += q.points;
    SPLINELAB_TRY(pass_score, f::number(d, "", "pass_score", -1.0, 0.0, max_score));
    ex.show_solution_after = after;
    ex.attempts = attempts;
    ex.live = live;
    ex.pass_score = pass_score;
    return {};
}

// Ids name results and a mistake's goals: unique over goals and questions.
Result<void> check_ids(const Exercise& ex) {
    std::vector<std::pair<std::string, std::string>> seen;  // id, where
    const auto add = [&seen](const std::string& id, const std::string& where) -> Result<void> {
        for (const auto& s : seen)
            if (s.first == id)
                return f::fail(ErrorCode::invalid, where, N_("\"{field}\" \"{id}\" is already the id of {other}"),
                               {{"id", id}, {"other", s.second}});
        seen.emplace_back(id, where);
        return {};
    };
    for (std::size_t i = 0; i < ex.goals.size(); ++i)
        if (auto ok = add(ex.goals[i].id, f::at(f::at("goals", i), "id")); !ok) return ok;
    for (std::size_t i = 0; i < ex.questions.size(); ++i)
        if (auto ok = add(ex.questions[i].id, f::at(f::at("questions", i), "id")); !ok) return ok;
    for (std::size_t m = 0; m < ex.mistakes.size(); ++m)
        for (std::size_t k = 0; k < ex.mistakes[m].fails.size(); ++k) {
            const std::string& id = ex.mistakes[m].fails[k];
            const bool goal = std::any_of(ex.goals.begin(), ex.goals.end(), [&id](const Goal& g) { return g.id == id; });
            if (!goal)
                return f::fail(ErrorCode::invalid, f::at(f::at(f::at("mistakes", m), "fails"), k),
                               N_("\"{field}\" names no goal of the exercise: \"{id}\""), {{"id", id}});
        }
    for (std::size_t i = 0; i < ex.vary.size(); ++i)
        for (std::size_t j = 0; j < i; ++j)
            if (ex.vary[i].name == ex.vary[j].name)
                return f::fail(ErrorCode::invalid, f::at(f::at("vary", i), "name"),
                               N_("\"{field}\" \"{name}\" is already the name of vary[{index}]"),
                               {{"name", ex.vary[i].name}, {"index", std::to_string(j)}});
    return {};
}

}  // namespace

Result<Exercise> read_exercise(const std::string& text) {
    if (text.size() > limits::kMaxExerciseBytes)
        return make_error(ErrorCode::out_of_range, "", N_("the exercise is too large ({size} bytes, limit {limit})"),
                          {{"size", std::to_string(text.size())}, {"limit", std::to_string(limits::kMaxExerciseBytes)}});
    int depth = 0;
    const Json::parser_callback_t measure = [&depth](int d, Json::parse_event_t, Json&) {
        depth = std::max(depth, d);
        return true;
    };
    const Json doc = Json::parse(text, measure, false);
    if (doc.is_discarded()) return make_error(ErrorCode::parse, N_("the exercise is not valid JSON"));
    if (depth > limits::kMaxExerciseNesting)
        return make_error(ErrorCode::out_of_range, "", N_("the exercise nests {depth} levels deep, more than the limit of {limit}"),
                          {{"depth", std::to_string(depth)}, {"limit", std::to_string(limits::kMaxExerciseNesting)}});
    return read_exercise_json(doc);
}

Result<Exercise> read_exercise_json(const Json& d) {
    Exercise ex;
    if (auto ok = read_envelope(d, ex); !ok) return ok.failure();
    SPLINELAB_TRY(vary, read_list<Variable>(d, "vary", limits::kMaxVariables, read_variable));
    SPLINELAB_TRY(goals, read_list<Goal>(d, "goals", limits::kMaxGoals, read_goal));
    SPLINELAB_TRY(questions, read_list<Question>(d, "questions", limits::kMaxQuestions, read_question));
    SPLINELAB_TRY(hints, read_list<Hint>(d, "hints", limits::kMaxHints, read_hint));
    SPLINELAB_TRY(mistakes, read_list<Mistake>(d, "mistakes", limits::kMaxMistakes, read_mistake));
    ex.vary = std::move(vary);
    ex.goals = std::move(goals);
    ex.questions = std::move(questions);
    ex.hints = std::move(hints);
    ex.mistakes = std::move(mistakes);
    if (ex.goals.empty() && ex.questions.empty())
        return make_error(ErrorCode::invalid, N_("\"goals\" and \"questions\" are empty: an exercise needs at least one of them"),
                          "goals");
    if (auto ok = read_scenes(d, ex); !ok) return ok.failure();
    if (auto ok = read_rules(d, ex); !ok) return ok.failure();
    if (auto ok = check_ids(ex); !ok) return ok.failure();
    if (auto ok = check_scenes(ex); !ok) return ok.failure();
    return ex;
}

}  // namespace splinelab::exercise
