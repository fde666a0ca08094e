// Shared input checks, so every family words its errors the same way.
#pragma once

#include <cmath>
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "result.hpp"

namespace splinelab {

inline bool is_finite(double v) { return std::isfinite(v); }
inline bool is_finite(const glm::dvec2& p) { return std::isfinite(p.x) && std::isfinite(p.y); }
inline bool is_finite(const glm::dvec3& p) {
    return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z);
}
inline bool is_finite(const glm::dvec4& p) {
    return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z) && std::isfinite(p.w);
}

// "what" names the input in the message, e.g. "control points".
template <class P>
std::optional<Error> check_finite(const std::vector<P>& values, const char* what) {
    for (std::size_t i = 0; i < values.size(); ++i) {
        if (!is_finite(values[i])) {
            return make_error(std::string(what) + "[" + std::to_string(i) + "] is not a finite number");
        }
    }
    return std::nullopt;
}

template <class P>
std::optional<Error> check_count(const std::vector<P>& values, std::size_t at_least, const char* what,
                                 const std::string& reason = {}) {
    if (values.size() >= at_least) return std::nullopt;
    std::string msg = "need at least " + std::to_string(at_least) + " " + what + ", got " +
                      std::to_string(values.size());
    if (!reason.empty()) msg += " (" + reason + ")";
    return make_error(msg);
}

// True when every point equals the first: such input has no shape to fit.
template <class P>
bool all_coincident(const std::vector<P>& points, double tolerance = 0.0) {
    for (const P& p : points) {
        if (glm::length(p - points.front()) > tolerance) return false;
    }
    return true;
}

}  // namespace splinelab
