// A path into a state document, as `editable` and the `value` check write
// it: a field name followed by indices, "points[1][0]", "tension",
// "weights[2]". The locks compare documents along such paths.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "math/result.hpp"

namespace splinelab::exercise {

struct FieldPath {
    std::string field;                 // the top-level field of the document
    std::vector<std::size_t> indices;  // into its arrays, outermost first
};

// Errors say what is wrong with the text ("expected ']' after the index").
Result<FieldPath> parse_field_path(const std::string& text);
std::string path_text(const FieldPath& path);

// Whether `inner` is `outer` or lies inside it ("points[1][0]" inside "points").
bool path_within(const FieldPath& inner, const FieldPath& outer);

}  // namespace splinelab::exercise
