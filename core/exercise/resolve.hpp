// A variant's values put into an exercise: numbers written as
// "= expression" (docs/exercise-format.md, "Numbers written as
// expressions") and {name} in texts.
#pragma once

#include <string>

#include "expression.hpp"
#include "state/json_fields.hpp"

namespace splinelab::exercise {

// Every string beginning with '=' inside `value`, replaced by its value. An
// error names the place: `field` and the path below it ("start.points[1][0]").
Result<state::Json> resolve_numbers(const state::Json& value, const Variables& variables, const std::string& field);

// {name} of a variable replaced by value_text of its value; other braces
// (inline math such as P_{1}) are left as written.
std::string substitute_values(const std::string& text, const Variables& variables);

// A value as the panel shows it: at most 3 decimals, trailing zeros
// trimmed, U+2212 for minus ("−1.5", "2", "0.333").
std::string value_text(double value);

}  // namespace splinelab::exercise
