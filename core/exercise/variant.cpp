#include "variant.hpp"

#include "checks.hpp"
#include "i18n/translate.hpp"
#include "resolve.hpp"
#include "seeded_random.hpp"
#include "state/scene_document.hpp"

namespace splinelab::exercise {
namespace {

std::string at(const char* list, std::size_t i) { return std::string(list) + "[" + std::to_string(i) + "]"; }

// The texts a student reads, in the active locale and with {name} replaced.
// A shipped exercise's texts are in the catalogs (msgctxt "exercise", made by
// scripts/i18n/extract_exercises.mjs); a translation is looked up before the
// values are put in, so it gets this variant's values. A text no catalog
// knows (an instructor's own exercise) stays as written.
void substitute_texts(Exercise& ex, const Variables& values) {
    const auto sub = [&values](std::string& text) {
        if (!text.empty()) text = substitute_values(i18n::trc("exercise", text), values);
    };
    sub(ex.topic);
    sub(ex.title);
    sub(ex.prompt);
    for (auto& g : ex.goals) {
        sub(g.label);
        sub(g.pass_text);
        sub(g.fail_text);
    }
    for (auto& q : ex.questions) {
        sub(q.prompt);
        sub(q.pass_text);
        sub(q.fail_text);
        for (auto& o : q.options) sub(o.text);
    }
    for (auto& h : ex.hints) sub(h.text);
    // Authors' notes: never shown to a student, so not translated.
    for (auto& m : ex.mistakes) m.note = substitute_values(m.note, values);
}

// Every "= expression" of the documents, the checks and the measures.
Result<void> resolve_values(Exercise& ex, const Variables& values) {
    const auto resolve = [&values](Json& value, const std::string& field) -> Result<void> {
        auto resolved = resolve_numbers(value, values, field);
        if (!resolved) return resolved.failure();
        value = std::move(resolved).value();
        return {};
    };
    if (auto ok = resolve(ex.start, "start"); !ok) return ok;
    if (auto ok = resolve(ex.solution, "solution"); !ok) return ok;
    for (std::size_t i = 0; i < ex.goals.size(); ++i)
        if (auto ok = resolve(ex.goals[i].check, at("goals", i)); !ok) return ok;
    for (std::size_t i = 0; i < ex.questions.size(); ++i) {
        Question& q = ex.questions[i];
        if (auto ok = resolve(q.answer, at("questions", i) + ".answer"); !ok) return ok;
        for (std::size_t k = 0; k < q.options.size(); ++k)
            if (auto ok = resolve(q.options[k].value, at("questions", i) + at(".options", k) + ".value"); !ok)
                return ok;
    }
    for (std::size_t i = 0; i < ex.mistakes.size(); ++i)
        if (auto ok = resolve(ex.mistakes[i].state, at("mistakes", i) + ".state"); !ok) return ok;
    return {};
}

}  // namespace

Result<Variant> make_variant_from_values(const Exercise& exercise, std::uint64_t seed, Variables values) {
    Variant variant;
    variant.seed = seed;
    variant.exercise = exercise;
    Exercise& ex = variant.exercise;
    if (auto ok = resolve_values(ex, values); !ok) return ok.failure();
    substitute_texts(ex, values);
    for (auto& g : ex.goals)
        if (g.label.empty()) g.label = default_label(g.check);
    variant.values = std::move(values);
    variant.start = state::make_scene_document(ex.demo, ex.start);
    variant.solution = merge_fields(variant.start, ex.solution);
    return variant;
}

Result<Variant> make_variant(const Exercise& exercise, std::uint64_t seed) {
    if (seed > kMaxSeed)
        return make_error(ErrorCode::out_of_range, "seed", N_("the seed {seed} is above the limit of 2^53 - 1"),
                          {{"seed", std::to_string(seed)}});
    // One generator drawn in the order of `vary`: a variable's value depends
    // only on the seed and its place, the same natively and in wasm.
    SeededRandom random(seed);
    Variables values;
    for (const auto& v : exercise.vary) values.emplace_back(v.name, random.in_steps(v.min, v.max, v.step));
    return make_variant_from_values(exercise, seed, std::move(values));
}

Result<Variant> relocalized(const Exercise& exercise, const Variant& variant) {
    return make_variant_from_values(exercise, variant.seed, variant.values);
}

Json merge_fields(const Json& document, const Json& fields) {
    Json merged = document;
    if (!fields.is_object()) return merged;
    for (auto it = fields.begin(); it != fields.end(); ++it) merged[it.key()] = it.value();
    return merged;
}

}  // namespace splinelab::exercise
