#include "json_fields.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>

#include "math/number_text.hpp"

namespace splinelab::state {
namespace {
std::string quoted(const char* field) { return "\"" + std::string(field) + "\""; }

std::string too_many(const char* field, std::size_t count, std::size_t max_count) {
    return quoted(field) + " has " + std::to_string(count) + " entries, more than the limit of " +
           std::to_string(max_count);
}
// Neighbouring distinct values (in increasing order) at least
// kMinParameterGap apart; equal ones are left to the family's own checks
// (a repeated knot is a multiplicity, a repeated parameter an error).
std::optional<Error> check_gaps(const std::vector<double>& values, const char* field) {
    std::vector<std::size_t> order(values.size());
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
    std::stable_sort(order.begin(), order.end(), [&](std::size_t i, std::size_t j) { return values[i] < values[j]; });
    for (std::size_t k = 1; k < order.size(); ++k) {
        const double gap = values[order[k]] - values[order[k - 1]];
        if (gap > 0.0 && gap < limits::kMinParameterGap) {
            char buf[200];
            std::snprintf(buf, sizeof buf, "\"%s\"[%zu] and \"%s\"[%zu] are %g apart, closer than the limit of %g",
                          field, std::min(order[k], order[k - 1]), field, std::max(order[k], order[k - 1]), gap,
                          limits::kMinParameterGap);
            return make_error(buf);
        }
    }
    return std::nullopt;
}
}  // namespace

Result<std::vector<double>> read_parameters(const Json& doc, const char* field, std::size_t max_count) {
    SPLINELAB_TRY(values, read_numbers(doc, field, -limits::kMaxParameter, limits::kMaxParameter, max_count));
    if (auto e = check_gaps(values, field)) return *e;
    return values;
}

Result<std::vector<double>> optional_parameters(const Json& doc, const char* field, std::size_t max_count) {
    if (!doc.contains(field)) return std::vector<double>{};
    return read_parameters(doc, field, max_count);
}

std::string describe(const Json& value) {
    if (value.is_array()) return "an array of " + std::to_string(value.size());
    if (value.is_object()) return "an object";
    std::string text = value.dump(-1, ' ', false, Json::error_handler_t::replace);
    constexpr std::size_t kShown = 40;
    if (text.size() > kShown) text = text.substr(0, kShown) + "...";
    return text;
}

Result<bool> check_known_fields(const Json& doc, const std::vector<std::string>& allowed) {
    if (!doc.is_object()) return make_error(ErrorCode::parse, "expected a JSON object", "");
    for (auto it = doc.begin(); it != doc.end(); ++it) {
        bool known = false;
        for (const auto& a : allowed) known = known || it.key() == a;
        if (!known) return make_error(ErrorCode::unknown_field, "unknown field \"" + it.key() + "\"", it.key());
    }
    return true;
}

template <class P>
Result<std::vector<P>> read_points(const Json& doc, const char* field, double bound, std::size_t max_count) {
    constexpr int dim = P::length();
    if (!doc.contains(field)) return make_error(ErrorCode::invalid, "missing field " + quoted(field), field);
    const Json& arr = doc[field];
    if (!arr.is_array()) return make_error(ErrorCode::wrong_type, quoted(field) + " must be an array of points", field);
    if (arr.size() > max_count) return make_error(ErrorCode::out_of_range, too_many(field, arr.size(), max_count), field);
    std::vector<P> points;
    points.reserve(arr.size());
    for (std::size_t i = 0; i < arr.size(); ++i) {
        const Json& p = arr[i];
        const std::string where = quoted(field) + "[" + std::to_string(i) + "]";
        bool numbers = p.is_array() && p.size() == std::size_t(dim);
        for (std::size_t k = 0; numbers && k < std::size_t(dim); ++k) numbers = p[k].is_number();
        if (!numbers)
            return make_error(ErrorCode::wrong_type, where + (dim == 2 ? " must be a pair of numbers [x, y]" : " must be three numbers [x, y, z]"), field);
        P v;
        for (int k = 0; k < dim; ++k) v[k] = p[std::size_t(k)].get<double>();
        for (int k = 0; k < dim; ++k) {
            if (!std::isfinite(v[k])) return make_error(ErrorCode::not_finite, where + " is not finite", field);
            if (std::abs(v[k]) > bound)
                return make_error(ErrorCode::out_of_range, where + "[" + std::to_string(k) + "] is " + number_text(v[k]) +
                                  ", outside the limit of " + number_text(bound) + " in absolute value", field);
        }
        points.push_back(v);
    }
    return points;
}

template <class P>
Json write_points(const std::vector<P>& points) {
    Json arr = Json::array();
    for (const auto& p : points) {
        Json q = Json::array();
        for (int k = 0; k < P::length(); ++k) q.push_back(p[k]);
        arr.push_back(std::move(q));
    }
    return arr;
}

int point_dimension(const Json& doc, const char* field) {
    if (!doc.is_object() || !doc.contains(field)) return 0;
    const Json& arr = doc[field];
    if (!arr.is_array() || arr.empty() || !arr[0].is_array()) return 0;
    return arr[0].size() == 3 ? 3 : arr[0].size() == 2 ? 2 : 0;
}

Result<double> read_number(const Json& doc, const char* field, double fallback, double lo, double hi) {
    if (!doc.contains(field)) return fallback;
    const Json& v = doc[field];
    if (!v.is_number()) return make_error(ErrorCode::wrong_type, quoted(field) + " must be a number", field);
    const double d = v.get<double>();
    if (!std::isfinite(d) || d < lo || d > hi) {
        char buf[160];
        std::snprintf(buf, sizeof buf, " must be a number from %g to %g, got %s", lo, hi, describe(v).c_str());
        return make_error(ErrorCode::out_of_range, quoted(field) + buf, field);
    }
    return d;
}

Result<int> read_int(const Json& doc, const char* field, int fallback, int lo, int hi) {
    if (!doc.contains(field)) return fallback;
    const Json& v = doc[field];
    if (!v.is_number_integer() || v.get<long long>() < lo || v.get<long long>() > hi)
        return make_error(ErrorCode::out_of_range, quoted(field) + " must be a whole number from " + std::to_string(lo) + " to " +
                          std::to_string(hi) + ", got " + describe(v), field);
    return static_cast<int>(v.get<long long>());
}

Result<bool> read_bool(const Json& doc, const char* field, bool fallback) {
    if (!doc.contains(field)) return fallback;
    if (!doc[field].is_boolean()) return make_error(ErrorCode::wrong_type, quoted(field) + " must be true or false", field);
    return doc[field].get<bool>();
}

Result<std::vector<double>> read_numbers(const Json& doc, const char* field, double lo, double hi,
                                         std::size_t max_count) {
    if (!doc.contains(field)) return make_error(ErrorCode::invalid, "missing field " + quoted(field), field);
    const Json& arr = doc[field];
    if (!arr.is_array()) return make_error(ErrorCode::wrong_type, quoted(field) + " must be an array of numbers", field);
    if (arr.size() > max_count) return make_error(ErrorCode::out_of_range, too_many(field, arr.size(), max_count), field);
    std::vector<double> out;
    out.reserve(arr.size());
    for (std::size_t i = 0; i < arr.size(); ++i) {
        const std::string where = quoted(field) + "[" + std::to_string(i) + "]";
        if (!arr[i].is_number() || !std::isfinite(arr[i].get<double>()))
            return make_error(ErrorCode::not_finite, where + " must be a finite number", field);
        const double d = arr[i].get<double>();
        if (d < lo || d > hi)
            return make_error(ErrorCode::out_of_range, where + " is " + number_text(d) + ", outside the limits " + number_text(lo) + " to " +
                              number_text(hi), field);
        out.push_back(d);
    }
    return out;
}

template Result<std::vector<glm::dvec2>> read_points(const Json&, const char*, double, std::size_t);
template Result<std::vector<glm::dvec3>> read_points(const Json&, const char*, double, std::size_t);
template Json write_points(const std::vector<glm::dvec2>&);
template Json write_points(const std::vector<glm::dvec3>&);

}  // namespace splinelab::state
