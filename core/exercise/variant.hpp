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

// Fields merged over a full state document: each field replaces the document's.
Json merge_fields(const Json& document, const Json& fields);

}  // namespace splinelab::exercise
