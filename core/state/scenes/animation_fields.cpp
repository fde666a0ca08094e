#include "animation_fields.hpp"

#include <cmath>
#include <cstdio>
#include <string>

#include "i18n/translate.hpp"
#include "math/number_text.hpp"
#include "state/curve_scene.hpp"

namespace splinelab::state {
namespace {

std::string quoted(const char* field) { return "\"" + std::string(field) + "\""; }

// An error inside entry `index` of `field`: the entry's place first.
Error inside(const char* field, std::size_t index, const Error& e) {
    // TRANSLATORS: {place} is where in the document, such as "keys"[2]; {message} is what is wrong there.
    return within_error(e, std::string(field) + "[" + std::to_string(index) + "]", N_("{place}: {message}"),
                        {{"place", quoted(field) + "[" + std::to_string(index) + "]"}});
}

Result<bool> check_key_time(const char* field, std::size_t index, double time, double previous, double duration) {
    if (!std::isfinite(time) || time < 0.0 || time > duration)
        return make_error(ErrorCode::out_of_range, field, N_("{field}[{index}] has time {time}, outside 0 to the duration {duration}"),
                          {{"field", quoted(field)}, {"index", std::to_string(index)}, {"time", number_text(time)},
                           {"duration", number_text(duration)}});
    if (index > 0 && !(time - previous >= limits::kMinParameterGap))
        return make_error(ErrorCode::bad_knots, field, N_("{field} times must increase: entry {index} is at {time}, not after {previous}"),
                          {{"field", quoted(field)}, {"index", std::to_string(index)}, {"time", number_text(time)},
                           {"previous", number_text(previous)}});
    return true;
}

Result<bool> check_key_count(const Json& doc, const char* field) {
    const Json& arr = doc[field];
    if (!arr.is_array()) return make_error(ErrorCode::wrong_type, field, N_("{field} must be an array"), {{"field", quoted(field)}});
    if (arr.empty())
        return make_error(ErrorCode::too_few_points, field, N_("{field} needs at least one key"), {{"field", quoted(field)}});
    if (arr.size() > limits::kMaxAnimationKeys)
        return make_error(ErrorCode::out_of_range, field, N_("{field} has {count} keys, more than the limit of {limit}"),
                          {{"field", quoted(field)}, {"count", std::to_string(arr.size())},
                           {"limit", std::to_string(limits::kMaxAnimationKeys)}});
    return true;
}

}  // namespace

Result<glm::dvec2> read_point(const Json& doc, const char* field, glm::dvec2 fallback) {
    if (!doc.contains(field)) return fallback;
    const Json wrapped = {{"p", Json::array({doc[field]})}};
    auto p = read_points<glm::dvec2>(wrapped, "p");
    if (!p)
        return make_error(p.code(), field, N_("{field} must be a point [x, y] of finite numbers within {limit}, got {value}"),
                          {{"field", quoted(field)}, {"limit", number_text(limits::kMaxCoordinate)},
                           {"value", describe(doc[field])}});
    return p->front();
}

Json write_point(glm::dvec2 p) { return Json::array({p.x, p.y}); }

Result<AnimationClock> read_clock(const Json& doc, double fallback_duration) {
    auto duration = read_number(doc, "duration", fallback_duration, limits::kMinDuration,
                                limits::kMaxDuration);
    if (!duration) return duration.failure();
    auto time = read_number(doc, "time", 0.0, 0.0, duration.value());
    if (!time) return time.failure();
    return AnimationClock{duration.value(), time.value()};
}

void write_clock(Json& fields, const AnimationClock& clock) {
    fields["duration"] = clock.duration;
    fields["time"] = clock.time;
}

Result<std::vector<KeyedPose>> read_keyed_poses(const Json& doc, const char* field, std::size_t width, double lo,
                                                double hi, double duration) {
    if (!doc.contains(field)) return std::vector<KeyedPose>{};
    if (auto ok = check_key_count(doc, field); !ok) return ok.failure();
    std::vector<KeyedPose> poses;
    const Json& arr = doc[field];
    for (std::size_t i = 0; i < arr.size(); ++i) {
        const Json& entry = arr[i];
        if (auto known = check_known_fields(entry, {"time", "angles"}); !known) return inside(field, i, known.failure());
        auto time = read_number(entry, "time", 0.0, 0.0, duration);
        if (!time) return inside(field, i, time.failure());
        if (auto ok = check_key_time(field, i, time.value(), i ? poses.back().time : 0.0, duration); !ok)
            return ok.failure();
        auto values = read_numbers(entry, "angles", lo, hi, width);
        if (!values) return inside(field, i, values.failure());
        if (values->size() != width)
            return make_error(ErrorCode::invalid, field, N_("{field}[{index}] needs {count} angles, got {got}"),
                              {{"field", quoted(field)}, {"index", std::to_string(i)}, {"count", std::to_string(width)},
                               {"got", std::to_string(values->size())}});
        poses.push_back({time.value(), values.value()});
    }
    return poses;
}

Json write_keyed_poses(const std::vector<KeyedPose>& poses) {
    Json arr = Json::array();
    for (const auto& p : poses) arr.push_back({{"time", p.time}, {"angles", p.values}});
    return arr;
}

Result<std::vector<CurveKey>> read_curve_keys(const Json& doc, const char* field, double lo, double hi,
                                              double duration) {
    if (!doc.contains(field))
        return make_error(ErrorCode::invalid, field, N_("missing field {field}"), {{"field", quoted(field)}});
    if (auto ok = check_key_count(doc, field); !ok) return ok.failure();
    std::vector<CurveKey> keys;
    const Json& arr = doc[field];
    for (std::size_t i = 0; i < arr.size(); ++i) {
        const Json& k = arr[i];
        if (!k.is_array() || k.size() != 2 || !k[0].is_number() || !k[1].is_number())
            return make_error(ErrorCode::wrong_type, field, N_("{field}[{index}] must be a pair [time, value]"),
                              {{"field", quoted(field)}, {"index", std::to_string(i)}});
        const double t = k[0].get<double>(), v = k[1].get<double>();
        if (auto ok = check_key_time(field, i, t, i ? keys.back().time : 0.0, duration); !ok) return ok.failure();
        if (!std::isfinite(v) || v < lo || v > hi)
            return make_error(ErrorCode::out_of_range, field, N_("{field}[{index}] has value {value}, outside {low} to {high}"),
                              {{"field", quoted(field)}, {"index", std::to_string(i)}, {"value", describe(k[1])},
                               {"low", number_text(lo)}, {"high", number_text(hi)}});
        keys.push_back({t, v});
    }
    return keys;
}

Json write_curve_keys(const std::vector<CurveKey>& keys) {
    Json arr = Json::array();
    for (const auto& k : keys) arr.push_back(Json::array({k.time, k.value}));
    return arr;
}

constexpr double kRadiansPerDegree = 3.14159265358979323846 / 180.0;

std::vector<double> to_radians(const std::vector<double>& degrees) {
    std::vector<double> out;
    for (double d : degrees) out.push_back(d * kRadiansPerDegree);
    return out;
}

std::vector<double> to_degrees(const std::vector<double>& radians) {
    std::vector<double> out;
    for (double r : radians) out.push_back(r / kRadiansPerDegree);
    return out;
}

std::vector<std::string> known_fields(std::vector<std::string> own) {
    own.insert(own.end(), kCommonFields.begin(), kCommonFields.end());
    own.insert(own.end(), {"duration", "time"});
    return own;
}

}  // namespace splinelab::state
