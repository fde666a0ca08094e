// Shared input checks, so every family words its errors the same way.
#pragma once

#include <cmath>
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "i18n/translate.hpp"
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

// `text_template` is the whole message with {index} for the entry that is
// not finite, e.g. N_("control point[{index}] is not a finite number"), so
// that each input's sentence is translated as a whole.
template <class P>
std::optional<Error> check_finite(const std::vector<P>& values, const char* text_template, MessageArgs args = {}) {
    for (std::size_t i = 0; i < values.size(); ++i) {
        if (!is_finite(values[i])) {
            args.push_back({"index", std::to_string(i)});
            return make_error(ErrorCode::invalid, {}, text_template, std::move(args));
        }
    }
    return std::nullopt;
}

// `text_template` has {count} for at_least and {got} for the size, e.g.
// N_("need at least {count} points, got {got} (a segment joins two points)").
template <class P>
std::optional<Error> check_count(const std::vector<P>& values, std::size_t at_least, const char* text_template,
                                 MessageArgs args = {}) {
    if (values.size() >= at_least) return std::nullopt;
    args.push_back({"count", std::to_string(at_least)});
    args.push_back({"got", std::to_string(values.size())});
    return make_error(ErrorCode::invalid, {}, text_template, std::move(args));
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
