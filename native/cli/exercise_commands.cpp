#include "exercise_commands.hpp"

#include <initializer_list>
#include <utility>

#include <nlohmann/json.hpp>

#include "answer_document.hpp"
#include "exercise/checks.hpp"
#include "exercise/exercise.hpp"
#include "exercise/grading.hpp"
#include "exercise/scene_model.hpp"
#include "exercise/variant.hpp"

namespace splinelab::cli {
namespace {

using exercise::Json;
using OrderedJson = nlohmann::ordered_json;

// The error of a document, with the name of its file in front.
Error in_file(const std::string& name, const Error& error) {
    Error e = error;
    e.message = name + ": " + error.message;
    return e;
}

Result<exercise::Exercise> read_exercise_file(const NamedText& file) {
    auto ex = exercise::read_exercise(file.text);
    if (!ex) return in_file(file.name, ex.failure());
    return ex;
}

Result<exercise::Variant> variant_of(const NamedText& file, const exercise::Exercise& ex, std::uint64_t seed) {
    auto variant = exercise::make_variant(ex, seed);
    if (!variant)
        return in_file(file.name, Error{"seed " + std::to_string(seed) + ": " + variant.error(), variant.code(),
                                        variant.failure().field});
    return variant;
}

// An object with `first` keys in that order, then the rest: the grade reads
// score first, and a goal its id first.
OrderedJson ordered(const Json& object, std::initializer_list<const char*> first) {
    OrderedJson out = OrderedJson::object();
    for (const char* key : first)
        if (object.contains(key)) out[key] = OrderedJson(object[key]);
    for (auto it = object.begin(); it != object.end(); ++it)
        if (!out.contains(it.key())) out[it.key()] = OrderedJson(it.value());
    return out;
}

// The grade as `check` prints it: the exercise and seed, then the report.
// `locked`: the lock's words when a locked value was changed, else null.
OrderedJson check_json(const exercise::Variant& variant, const exercise::GradeReport& report, const Json& locked) {
    const Json r = exercise::report_json(report);
    OrderedJson j;
    j["exercise"] = variant.exercise.id;
    j["seed"] = variant.seed;
    const OrderedJson head = ordered(r, {"score", "max", "passed"});
    for (auto it = head.begin(); it != head.end(); ++it)
        if (it.key() != "goals" && it.key() != "questions") j[it.key()] = it.value();
    j["locked"] = OrderedJson(locked);
    for (const char* list : {"goals", "questions"}) {
        OrderedJson items = OrderedJson::array();
        if (r.contains(list) && r[list].is_array())
            for (const Json& item : r[list])
                items.push_back(
                    ordered(item, {"id", "label", "pass", "points", "max", "measured", "measured_text", "feedback"}));
        j[list] = std::move(items);
    }
    return j;
}

// A scene that changes a locked value is not measured: every goal and
// question fails with the lock's words, and scores nothing.
exercise::GradeReport locked_report(const exercise::Exercise& ex, const std::string& message) {
    exercise::GradeReport report;
    auto not_checked = [&](const std::string& id, const std::string& label, double points) {
        exercise::ItemResult item;
        item.id = id;
        item.label = label;
        item.max_points = points;
        item.feedback = "Not checked: " + message;
        report.max_score += points;
        return item;
    };
    for (const auto& goal : ex.goals)
        report.goals.push_back(
            not_checked(goal.id, goal.label.empty() ? exercise::default_label(goal.check) : goal.label, goal.points));
    for (const auto& question : ex.questions)
        report.questions.push_back(not_checked(question.id, question.prompt, question.points));
    return report;
}

OrderedJson without_measured(OrderedJson j) {
    for (const char* list : {"goals", "questions"})
        for (auto& item : j[list]) {
            item["measured"] = nullptr;
            item["measured_text"] = "";
        }
    return j;
}

// Each answer names a question of the exercise.
Result<bool> check_answer_ids(const exercise::Exercise& ex, const exercise::Answers& answers) {
    for (const auto& answer : answers) {
        bool known = false;
        std::string ids;
        for (const auto& q : ex.questions) {
            known = known || q.id == answer.first;
            ids += (ids.empty() ? "\"" : ", \"") + q.id + "\"";
        }
        if (!known)
            return make_error(ErrorCode::unknown_field,
                              "\"answers\" has \"" + answer.first + "\", which is not a question of exercise \"" +
                                  ex.id + "\" (" + (ids.empty() ? "it has no questions" : "its questions: " + ids) +
                                  ")",
                              "answers");
    }
    return true;
}

bool all_pass(const exercise::GradeReport& report) {
    for (const auto* list : {&report.goals, &report.questions})
        for (const auto& item : *list)
            if (!item.pass) return false;
    return true;
}

void print_json(const OrderedJson& j, std::FILE* out) {
    std::fprintf(out, "%s\n", j.dump(2, ' ', false, nlohmann::json::error_handler_t::replace).c_str());
}

}  // namespace

Result<int> run_check(const NamedText& exercise_file, const NamedText& answer, std::optional<std::uint64_t> seed,
                      std::FILE* out) {
    SPLINELAB_TRY(ex, read_exercise_file(exercise_file));
    auto handed = read_handed_in(answer.text);
    if (!handed) return in_file(answer.name, handed.failure());
    const HandedIn& h = handed.value();
    if (h.answer_document && h.exercise != ex.id)
        return make_error(answer.name + ": the answer is for exercise \"" + h.exercise + "\", not \"" + ex.id + "\"");
    if (h.demo != ex.demo)
        return make_error(answer.name + ": the answer is " + (h.demo.empty() ? "a" : "a " + h.demo) +
                          " scene, the exercise is for " + ex.demo);
    auto ids = check_answer_ids(ex, h.answers);
    if (!ids) return in_file(answer.name, ids.failure());

    // --seed wins over the answer's own seed: a grader may regrade any variant.
    SPLINELAB_TRY(variant, variant_of(exercise_file, ex, seed ? *seed : h.seed.value_or(0)));
    auto baseline = exercise::normalize_document(variant.start);
    if (!baseline) return in_file(exercise_file.name, baseline.failure());
    // Inside an answer document, an error of the scene says so.
    const std::string in_answer = answer.name + (h.answer_document ? ": \"state\"" : "");
    auto candidate = exercise::normalize_document(h.state);
    if (!candidate) return in_file(in_answer, candidate.failure());
    auto locks = exercise::check_locks(variant.exercise, baseline.value(), candidate.value());
    if (!locks) {
        print_json(without_measured(check_json(variant, locked_report(variant.exercise, locks.error()), locks.error())),
                   out);
        return 1;
    }
    auto report = exercise::grade(variant, h.state, h.answers);
    if (!report) return in_file(in_answer, report.failure());
    print_json(check_json(variant, report.value(), nullptr), out);
    return all_pass(report.value()) ? 0 : 1;
}

Result<bool> run_validate(const NamedText& exercise_file, std::optional<std::uint64_t> seed, std::FILE* out) {
    SPLINELAB_TRY(ex, read_exercise_file(exercise_file));
    const std::uint64_t first = seed ? *seed : 0;
    const std::uint64_t last = seed ? *seed : ex.vary.empty() ? 0 : kValidateSeeds - 1;
    for (std::uint64_t s = first; s <= last; ++s) {
        SPLINELAB_TRY(variant, variant_of(exercise_file, ex, s));
        auto valid = exercise::validate_variant(variant);  // its messages name the seed
        if (!valid) return in_file(exercise_file.name, valid.failure());
    }
    OrderedJson j;
    j["exercise"] = ex.id;
    j["valid"] = true;
    j["seeds"] = {{"from", first}, {"to", last}};
    print_json(j, out);
    return true;
}

Result<bool> run_exercise(const NamedText& exercise_file, std::optional<std::uint64_t> seed, std::FILE* out) {
    SPLINELAB_TRY(ex, read_exercise_file(exercise_file));
    SPLINELAB_TRY(variant, variant_of(exercise_file, ex, seed.value_or(0)));
    auto start = exercise::normalize_document(variant.start);
    if (!start) return in_file(exercise_file.name, start.failure());
    print_json(ordered(start.value(), {"version", "demo"}), out);
    return true;
}

}  // namespace splinelab::cli
