// Numbers written as "= expression" in an exercise (docs/exercise-format.md,
// "Numbers written as expressions"): arithmetic over the variant's
// variables, nothing more. A small recursive-descent parser with a depth and
// length bound: a document is untrusted.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "math/result.hpp"

namespace splinelab::exercise {

using Variables = std::vector<std::pair<std::string, double>>;

// `text` without the leading '='. Errors name no field; the caller adds it.
Result<double> evaluate_expression(const std::string& text, const Variables& variables);

}  // namespace splinelab::exercise
