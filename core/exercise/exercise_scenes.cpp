#include "exercise_scenes.hpp"

#include <vector>

#include "checks.hpp"
#include "exercise_errors.hpp"
#include "field_path.hpp"
#include "scene_model.hpp"
#include "variant.hpp"

namespace splinelab::exercise {
namespace {

// A scene's or check's error, placed under the exercise's field.
Error inside(const std::string& where, const Error& e) {
    const std::string field = e.field.empty() ? where
                              : e.field.rfind(where, 0) == 0 ? e.field
                                                              : where + "." + e.field;
    return prefixed_error(Error{e.message, e.code, field, e.text}, field);
}

std::string at(const char* list, std::size_t i) { return std::string(list) + "[" + std::to_string(i) + "]"; }

}  // namespace

Result<void> check_scenes(const Exercise& exercise) {
    Variables at_min;
    for (const auto& v : exercise.vary) at_min.emplace_back(v.name, v.min);
    auto variant = make_variant_from_values(exercise, 0, at_min);
    if (!variant) return variant.failure();
    const Exercise& ex = variant->exercise;

    auto start = SceneModel::load(variant->start);
    if (!start) return inside("start", start.failure());
    // The checks run on the solution, which must pass them all: a check may
    // be about what the student builds (a joint of a curve closed later), so
    // the start need not have it; grading such a start fails that goal with
    // the reason.
    auto solution = SceneModel::load(variant->solution);
    if (!solution) return inside("solution", solution.failure());
    for (std::size_t i = 0; i < ex.goals.size(); ++i)
        if (auto r = run_check(ex.goals[i].check, solution.value()); !r) return inside(at("goals", i), r.failure());
    for (std::size_t i = 0; i < ex.questions.size(); ++i)
        if (auto r = run_measure(ex.questions[i].answer, solution.value()); !r)
            return inside(at("questions", i) + ".answer", r.failure());

    for (std::size_t i = 0; i < ex.mistakes.size(); ++i)
        if (auto m = SceneModel::load(merge_fields(variant->start, ex.mistakes[i].state)); !m)
            return inside(at("mistakes", i) + ".state", m.failure());

    // An editable path names a field the demo's documents have: a typo such
    // as "tensoin" would otherwise lock everything without a word. A field
    // that only a choice writes (the four-point tension, animation key times)
    // may be absent from the start, so the solution's and the mistakes'
    // scenes count too.
    std::vector<Json> scenes{start->normalized()};
    scenes.push_back(solution->normalized());
    for (const auto& m : ex.mistakes)
        if (auto mistake = normalize_document(merge_fields(variant->start, m.state))) scenes.push_back(std::move(mistake).value());
    const auto has_field = [&scenes](const std::string& field) {
        for (const Json& scene : scenes)
            if (scene.contains(field)) return true;
        return false;
    };
    for (std::size_t i = 0; i < ex.editable.size(); ++i) {
        const auto path = parse_field_path(ex.editable[i]);
        if (path && !has_field(path->field))
            return make_error(ErrorCode::unknown_field, at("editable", i),
                              N_("\"{path}\": the {demo} scene has no field \"{field}\""),
                              {{"path", at("editable", i)}, {"demo", ex.demo}, {"field", path->field}});
    }
    return {};
}

}  // namespace splinelab::exercise
