// Reading and writing points in the state JSON, with errors that name the field.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>
#include <nlohmann/json.hpp>

#include "math/result.hpp"

namespace splinelab::state {

using Json = nlohmann::json;

// "points": [[x, y], ...]. Every entry must be a 2-array of finite numbers.
Result<std::vector<glm::dvec2>> read_points_2d(const Json& doc, const char* field);
Json write_points_2d(const std::vector<glm::dvec2>& points);

// An optional finite number; absent gives the fallback.
Result<double> read_number(const Json& doc, const char* field, double fallback);

}  // namespace splinelab::state
