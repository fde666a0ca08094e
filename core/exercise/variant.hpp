// One seeded variant of an exercise: its variables drawn from the seed, and
// every "= expression" and {name} resolved, so the start, the goals, the
// solution and the texts are plain values.
#pragma once

#include <cstdint>

#include "exercise.hpp"
#include "expression.hpp"

namespace splinelab::exercise {

struct Variant {
    std::uint64_t seed = 0;
    Variables values;    // in the order of Exercise::vary
    Exercise exercise;   // resolved: plain numbers and texts
    Json start;          // the full state document (envelope included)
    Json solution;       // the full state document of the solution
};

Result<Variant> make_variant(const Exercise& exercise, std::uint64_t seed);
// The variant for given values of the variables (in the order of
// Exercise::vary): the reader checks an exercise with every variable at its min.
Result<Variant> make_variant_from_values(const Exercise& exercise, std::uint64_t seed, Variables values);

// The same variant (its seed's values, not drawn again) with its texts in
// the active locale, for an open exercise after the language changed:
// `exercise` is the document as read (ExerciseSession's source), `variant`
// one made from it. Nothing the student did depends on the texts, so a
// session keeps its attempts, hints and answers and only swaps the variant.
Result<Variant> relocalized(const Exercise& exercise, const Variant& variant);

// Fields merged over a full state document: each field replaces the document's.
Json merge_fields(const Json& document, const Json& fields);

}  // namespace splinelab::exercise
