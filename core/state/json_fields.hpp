// Typed, validated reads of state-document fields. Every error names the
// field (and the index, for arrays), and nothing here throws: the checks
// come before every nlohmann access that could.
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <glm/glm.hpp>
#include <nlohmann/json.hpp>

#include "i18n/translate.hpp"
#include "limits.hpp"
#include "math/result.hpp"

// Unwraps a Result inside a reader: on error, returns its failure (code,
// field and message) from the caller; else declares `var` with the value.
#define SPLINELAB_TRY(var, expr)                      \
    auto var##_result = (expr);                       \
    if (!var##_result) return var##_result.failure(); \
    auto var = std::move(var##_result).value()

namespace splinelab::state {

using Json = nlohmann::json;

// A document (or sub-object) may only contain these keys: a typo such as
// "tensoin" is reported rather than silently ignored.
Result<bool> check_known_fields(const Json& doc, const std::vector<std::string>& allowed);

// [[x, y], ...] for P = dvec2, [[x, y, z], ...] for P = dvec3: at most
// max_count entries, each coordinate a finite number with |c| <= bound.
template <class P>
Result<std::vector<P>> read_points(const Json& doc, const char* field, double bound = limits::kMaxCoordinate,
                                   std::size_t max_count = limits::kMaxPoints);
// What read_points says of entry `i` of `field` in `dim` dimensions (its
// numbers, then each coordinate finite and within `bound`), or nothing.
std::optional<Error> point_entry_error(const Json& p, const std::string& field, std::size_t i, int dim, double bound);
template <class P>
Json write_points(const std::vector<P>& points);

// The number of coordinates of the first entry of "points" (2 or 3), or 0.
int point_dimension(const Json& doc, const char* field = "points");

// Optional fields: absent gives the fallback.
Result<double> read_number(const Json& doc, const char* field, double fallback, double lo, double hi);
Result<int> read_int(const Json& doc, const char* field, int fallback, int lo, int hi);
Result<bool> read_bool(const Json& doc, const char* field, bool fallback);
// The most entries of a vector that follows "points" (knots, weights,
// params): one per point, and a degree's worth of knots more.
constexpr std::size_t following_count(std::size_t max_points) { return max_points + limits::kMaxDegree + 1; }

// Required; at most max_count finite numbers, each from lo to hi.
Result<std::vector<double>> read_numbers(const Json& doc, const char* field, double lo, double hi,
                                         std::size_t max_count = following_count(limits::kMaxPoints));

// Parameters or knots ("params", "knots"): at most max_count numbers (the
// points' limit and a degree's worth of knots) within +-kMaxParameter,
// distinct neighbours kMinParameterGap apart.
Result<std::vector<double>> read_parameters(const Json& doc, const char* field,
                                            std::size_t max_count = following_count(limits::kMaxPoints));
// The same for an optional field: absent gives none.
Result<std::vector<double>> optional_parameters(const Json& doc, const char* field,
                                                std::size_t max_count = following_count(limits::kMaxPoints));

// A short description of a value for messages: scalars as written (cut to a
// few dozen characters), containers by kind and size, never a deep dump.
std::string describe(const Json& value);

// A string chosen from names; the error lists the choices.
template <class E>
Result<E> read_choice(const Json& doc, const char* field, E fallback,
                      const std::vector<std::pair<const char*, E>>& names) {
    if (!doc.contains(field)) return fallback;
    const Json& v = doc[field];
    std::string choices;
    for (const auto& n : names) choices += (choices.empty() ? "" : ", ") + std::string("\"") + n.first + "\"";
    if (v.is_string()) {
        const auto s = v.get<std::string>();
        for (const auto& n : names)
            if (s == n.first) return n.second;
    }
    return make_error(ErrorCode::invalid, {}, N_("{field} must be one of {choices}, got {value}"),
                      {{"field", "\"" + std::string(field) + "\""}, {"choices", choices}, {"value", describe(v)}});
}

template <class E>
const char* choice_name(E value, const std::vector<std::pair<const char*, E>>& names) {
    for (const auto& n : names)
        if (n.second == value) return n.first;
    return "";
}

}  // namespace splinelab::state
