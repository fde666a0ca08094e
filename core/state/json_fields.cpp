#include "json_fields.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

#include "i18n/translate.hpp"
#include "math/number_text.hpp"
#include "packed_points.hpp"

namespace splinelab::state {
namespace {
std::string quoted(const char* field) { return "\"" + std::string(field) + "\""; }

// The check of each coordinate of a point, in read_points and its fast path.
bool coordinate_within(double v, double bound) { return std::isfinite(v) && std::abs(v) <= bound; }

Error missing(const char* field) {
    return make_error(ErrorCode::invalid, field, N_("missing field {field}"), {{"field", quoted(field)}});
}

Error too_many(const char* field, std::size_t count, std::size_t max_count) {
    return make_error(ErrorCode::out_of_range, field, N_("{field} has {count} entries, more than the limit of {limit}"),
                      {{"field", quoted(field)}, {"count", std::to_string(count)}, {"limit", std::to_string(max_count)}});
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
            return make_error(ErrorCode::invalid, {},
                              N_("{field}[{first}] and {field}[{second}] are {gap} apart, closer than the limit of {limit}"),
                              {{"field", quoted(field)},
                               {"first", std::to_string(std::min(order[k], order[k - 1]))},
                               {"second", std::to_string(std::max(order[k], order[k - 1]))},
                               {"gap", number_text(gap)},
                               {"limit", number_text(limits::kMinParameterGap)}});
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

// The shape of a JSON value where a message quotes it, like the value
// itself: written in the format's terms.  i18n: not shown
std::string describe(const Json& value) {
    if (value.is_array()) return "an array of " + std::to_string(value.size());
    if (value.is_object()) return "an object";  // i18n: not shown
    std::string text = value.dump(-1, ' ', false, Json::error_handler_t::replace);
    constexpr std::size_t kShown = 40;
    if (text.size() > kShown) text = text.substr(0, kShown) + "...";
    return text;
}

Result<bool> check_known_fields(const Json& doc, const std::vector<std::string>& allowed) {
    if (!doc.is_object()) return make_error(ErrorCode::parse, N_("expected a JSON object"), "");
    for (auto it = doc.begin(); it != doc.end(); ++it) {
        bool known = false;
        for (const auto& a : allowed) known = known || it.key() == a;
        if (!known)
            return make_error(ErrorCode::unknown_field, it.key(), N_("unknown field {field}"),
                              {{"field", "\"" + it.key() + "\""}});
    }
    return true;
}

std::optional<Error> point_entry_error(const Json& p, const std::string& field, std::size_t i, int dim, double bound) {
    const std::string where = quoted(field.c_str()) + "[" + std::to_string(i) + "]";
    bool numbers = p.is_array() && p.size() == std::size_t(dim);
    for (std::size_t k = 0; numbers && k < std::size_t(dim); ++k) numbers = p[k].is_number();
    if (!numbers)
        return make_error(ErrorCode::wrong_type, field,
                          dim == 2 ? N_("{place} must be a pair of numbers [x, y]") : N_("{place} must be three numbers [x, y, z]"),
                          {{"place", where}});
    for (std::size_t k = 0; k < std::size_t(dim); ++k) {
        const double v = p[k].get<double>();
        if (coordinate_within(v, bound)) continue;
        if (!std::isfinite(v)) return make_error(ErrorCode::not_finite, field, N_("{place} is not finite"), {{"place", where}});
        return make_error(ErrorCode::out_of_range, field,
                          N_("{place}[{coordinate}] is {value}, outside the limit of {limit} in absolute value"),
                          {{"place", where}, {"coordinate", std::to_string(k)}, {"value", number_text(v)},
                           {"limit", number_text(bound)}});
    }
    return std::nullopt;
}

namespace {

// A packed array (packed_points.hpp) of rows of P's dimension whose every
// coordinate passes the check: what read_points would make of it unpacked.
template <class P>
std::optional<std::vector<P>> packed_points(const Json& arr, double bound) {
    constexpr int dim = P::length();
    if (packed_row_length(arr) != dim) return std::nullopt;
    std::vector<P> points(packed_row_count(arr));
    for (std::size_t i = 0; i < points.size(); ++i)
        for (int k = 0; k < dim; ++k) {
            const double v = packed_value(arr, i * std::size_t(dim) + std::size_t(k));
            if (!coordinate_within(v, bound)) return std::nullopt;
            points[i][k] = v;
        }
    return points;
}

template <class P>
Result<std::vector<P>> read_point_array(const Json& arr, const char* field, double bound, std::size_t max_count) {
    constexpr int dim = P::length();
    if (!arr.is_array())
        return make_error(ErrorCode::wrong_type, field, N_("{field} must be an array of points"), {{"field", quoted(field)}});
    if (arr.size() > max_count) return too_many(field, arr.size(), max_count);
    std::vector<P> points;
    points.reserve(arr.size());
    for (std::size_t i = 0; i < arr.size(); ++i) {
        const Json& p = arr[i];
        if (auto e = point_entry_error(p, field, i, dim, bound)) return *std::move(e);
        P v;
        for (int k = 0; k < dim; ++k) v[k] = p[std::size_t(k)].get<double>();
        points.push_back(v);
    }
    return points;
}

}  // namespace

template <class P>
Result<std::vector<P>> read_points(const Json& doc, const char* field, double bound, std::size_t max_count) {
    if (!doc.contains(field)) return missing(field);
    const Json& arr = doc[field];
    if (packed_row_length(arr) == 0) return read_point_array<P>(arr, field, bound, max_count);
    // A packed array: its count is the rows', checked before it is
    // unpacked; anything but the fast path's case reads the array as written.
    if (packed_row_count(arr) > max_count) return too_many(field, packed_row_count(arr), max_count);
    if (auto points = packed_points<P>(arr, bound)) return *std::move(points);
    return read_point_array<P>(unpack_rows(arr), field, bound, max_count);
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
    if (const int row = packed_row_length(arr)) return row;
    if (!arr.is_array() || arr.empty() || !arr[0].is_array()) return 0;
    return arr[0].size() == 3 ? 3 : arr[0].size() == 2 ? 2 : 0;
}

Result<double> read_number(const Json& doc, const char* field, double fallback, double lo, double hi) {
    if (!doc.contains(field)) return fallback;
    const Json& v = doc[field];
    if (!v.is_number()) return make_error(ErrorCode::wrong_type, field, N_("{field} must be a number"), {{"field", quoted(field)}});
    const double d = v.get<double>();
    if (!std::isfinite(d) || d < lo || d > hi)
        return make_error(ErrorCode::out_of_range, field, N_("{field} must be a number from {low} to {high}, got {value}"),
                          {{"field", quoted(field)}, {"low", number_text(lo)}, {"high", number_text(hi)},
                           {"value", describe(v)}});
    return d;
}

Result<int> read_int(const Json& doc, const char* field, int fallback, int lo, int hi) {
    if (!doc.contains(field)) return fallback;
    const Json& v = doc[field];
    if (!v.is_number_integer() || v.get<long long>() < lo || v.get<long long>() > hi)
        return make_error(ErrorCode::out_of_range, field, N_("{field} must be a whole number from {low} to {high}, got {value}"),
                          {{"field", quoted(field)}, {"low", std::to_string(lo)}, {"high", std::to_string(hi)},
                           {"value", describe(v)}});
    return static_cast<int>(v.get<long long>());
}

Result<bool> read_bool(const Json& doc, const char* field, bool fallback) {
    if (!doc.contains(field)) return fallback;
    if (!doc[field].is_boolean())
        return make_error(ErrorCode::wrong_type, field, N_("{field} must be true or false"), {{"field", quoted(field)}});
    return doc[field].get<bool>();
}

Result<std::vector<double>> read_numbers(const Json& doc, const char* field, double lo, double hi,
                                         std::size_t max_count) {
    if (!doc.contains(field)) return missing(field);
    const Json& arr = doc[field];
    if (!arr.is_array())
        return make_error(ErrorCode::wrong_type, field, N_("{field} must be an array of numbers"), {{"field", quoted(field)}});
    if (arr.size() > max_count) return too_many(field, arr.size(), max_count);
    std::vector<double> out;
    out.reserve(arr.size());
    for (std::size_t i = 0; i < arr.size(); ++i) {
        const std::string where = quoted(field) + "[" + std::to_string(i) + "]";
        if (!arr[i].is_number() || !std::isfinite(arr[i].get<double>()))
            return make_error(ErrorCode::not_finite, field, N_("{place} must be a finite number"), {{"place", where}});
        const double d = arr[i].get<double>();
        if (d < lo || d > hi)
            return make_error(ErrorCode::out_of_range, field, N_("{place} is {value}, outside the limits {low} to {high}"),
                              {{"place", where}, {"value", number_text(d)}, {"low", number_text(lo)}, {"high", number_text(hi)}});
        out.push_back(d);
    }
    return out;
}

template Result<std::vector<glm::dvec2>> read_points(const Json&, const char*, double, std::size_t);
template Result<std::vector<glm::dvec3>> read_points(const Json&, const char*, double, std::size_t);
template Json write_points(const std::vector<glm::dvec2>&);
template Json write_points(const std::vector<glm::dvec3>&);

}  // namespace splinelab::state
