#include "json_points.hpp"

#include <cmath>

namespace splinelab::state {

Result<std::vector<glm::dvec2>> read_points_2d(const Json& doc, const char* field) {
    const std::string name = field;
    if (!doc.contains(field)) return make_error("missing field \"" + name + "\"");
    const Json& arr = doc.at(field);
    if (!arr.is_array()) return make_error("\"" + name + "\" must be an array of [x, y] pairs");
    std::vector<glm::dvec2> points;
    points.reserve(arr.size());
    for (std::size_t i = 0; i < arr.size(); ++i) {
        const Json& p = arr[i];
        const std::string where = "\"" + name + "\"[" + std::to_string(i) + "]";
        if (!p.is_array() || p.size() != 2 || !p[0].is_number() || !p[1].is_number())
            return make_error(where + " must be a pair of numbers [x, y]");
        const glm::dvec2 v{p[0].get<double>(), p[1].get<double>()};
        if (!std::isfinite(v.x) || !std::isfinite(v.y)) return make_error(where + " is not finite");
        points.push_back(v);
    }
    return points;
}

Json write_points_2d(const std::vector<glm::dvec2>& points) {
    Json arr = Json::array();
    for (const auto& p : points) arr.push_back({p.x, p.y});
    return arr;
}

Result<double> read_number(const Json& doc, const char* field, double fallback) {
    if (!doc.contains(field)) return fallback;
    const Json& v = doc.at(field);
    if (!v.is_number()) return make_error("\"" + std::string(field) + "\" must be a number");
    const double d = v.get<double>();
    if (!std::isfinite(d)) return make_error("\"" + std::string(field) + "\" is not finite");
    return d;
}

}  // namespace splinelab::state
