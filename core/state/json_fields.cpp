#include "json_fields.hpp"

#include <cmath>

namespace splinelab::state {
namespace {
std::string quoted(const char* field) { return "\"" + std::string(field) + "\""; }
}  // namespace

Result<bool> check_known_fields(const Json& doc, const std::vector<std::string>& allowed) {
    if (!doc.is_object()) return make_error("expected a JSON object");
    for (auto it = doc.begin(); it != doc.end(); ++it) {
        bool known = false;
        for (const auto& a : allowed) known = known || it.key() == a;
        if (!known) return make_error("unknown field \"" + it.key() + "\"");
    }
    return true;
}

template <class P>
Result<std::vector<P>> read_points(const Json& doc, const char* field) {
    constexpr int dim = P::length();
    if (!doc.contains(field)) return make_error("missing field " + quoted(field));
    const Json& arr = doc[field];
    if (!arr.is_array()) return make_error(quoted(field) + " must be an array of points");
    std::vector<P> points;
    points.reserve(arr.size());
    for (std::size_t i = 0; i < arr.size(); ++i) {
        const Json& p = arr[i];
        const std::string where = quoted(field) + "[" + std::to_string(i) + "]";
        bool numbers = p.is_array() && p.size() == std::size_t(dim);
        for (std::size_t k = 0; numbers && k < std::size_t(dim); ++k) numbers = p[k].is_number();
        if (!numbers)
            return make_error(where + (dim == 2 ? " must be a pair of numbers [x, y]" : " must be three numbers [x, y, z]"));
        P v;
        for (int k = 0; k < dim; ++k) v[k] = p[std::size_t(k)].get<double>();
        for (int k = 0; k < dim; ++k)
            if (!std::isfinite(v[k])) return make_error(where + " is not finite");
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
    if (!v.is_number()) return make_error(quoted(field) + " must be a number");
    const double d = v.get<double>();
    if (!std::isfinite(d) || d < lo || d > hi) {
        char buf[160];
        std::snprintf(buf, sizeof buf, " must be a number from %g to %g, got %s", lo, hi, v.dump().c_str());
        return make_error(quoted(field) + buf);
    }
    return d;
}

Result<int> read_int(const Json& doc, const char* field, int fallback, int lo, int hi) {
    if (!doc.contains(field)) return fallback;
    const Json& v = doc[field];
    if (!v.is_number_integer() || v.get<long long>() < lo || v.get<long long>() > hi)
        return make_error(quoted(field) + " must be a whole number from " + std::to_string(lo) + " to " +
                          std::to_string(hi) + ", got " + v.dump());
    return static_cast<int>(v.get<long long>());
}

Result<bool> read_bool(const Json& doc, const char* field, bool fallback) {
    if (!doc.contains(field)) return fallback;
    if (!doc[field].is_boolean()) return make_error(quoted(field) + " must be true or false");
    return doc[field].get<bool>();
}

Result<std::vector<double>> read_numbers(const Json& doc, const char* field) {
    if (!doc.contains(field)) return make_error("missing field " + quoted(field));
    const Json& arr = doc[field];
    if (!arr.is_array()) return make_error(quoted(field) + " must be an array of numbers");
    std::vector<double> out;
    out.reserve(arr.size());
    for (std::size_t i = 0; i < arr.size(); ++i) {
        if (!arr[i].is_number() || !std::isfinite(arr[i].get<double>()))
            return make_error(quoted(field) + "[" + std::to_string(i) + "] must be a finite number");
        out.push_back(arr[i].get<double>());
    }
    return out;
}

template Result<std::vector<glm::dvec2>> read_points(const Json&, const char*);
template Result<std::vector<glm::dvec3>> read_points(const Json&, const char*);
template Json write_points(const std::vector<glm::dvec2>&);
template Json write_points(const std::vector<glm::dvec3>&);

}  // namespace splinelab::state
