#include "blend_shapes.hpp"

#include "i18n/translate.hpp"
#include "state/overlay_names.hpp"

namespace splinelab::state {
namespace {

Error inside(const std::string& where, const std::string& field, const Error& e) {
    // TRANSLATORS: {place} is where in the document, such as "targets"[2]; {message} is what is wrong there.
    return within_error(e, field, N_("{place}: {message}"), {{"place", where}});
}

Result<std::vector<ShapeStroke>> read_strokes(const Json& fields, std::size_t points) {
    if (!fields.contains("strokes")) return std::vector<ShapeStroke>{{0, points, false}};
    const Json& arr = fields["strokes"];
    if (!arr.is_array()) return make_error(ErrorCode::wrong_type, N_("\"strokes\" must be an array"), "strokes");
    if (arr.size() > limits::kMaxShapeStrokes)
        return make_error(ErrorCode::out_of_range, "strokes", N_("{field} has {count} entries, more than the limit of {limit}"),
                          {{"field", "\"strokes\""}, {"count", std::to_string(arr.size())},
                           {"limit", std::to_string(limits::kMaxShapeStrokes)}});
    std::vector<ShapeStroke> strokes;
    const int most = static_cast<int>(points);
    for (std::size_t i = 0; i < arr.size(); ++i) {
        const std::string where = "\"strokes\"[" + std::to_string(i) + "]";
        const Json& s = arr[i];
        if (auto ok = check_known_fields(s, {"start", "count", "closed"}); !ok) return inside(where, "strokes", ok.failure());
        auto start = read_int(s, "start", 0, 0, most - 1);
        if (!start) return inside(where, "strokes", start.failure());
        auto count = read_int(s, "count", most - start.value(), 1, most - start.value());
        if (!count) return inside(where, "strokes", count.failure());
        auto closed = read_bool(s, "closed", false);
        if (!closed) return inside(where, "strokes", closed.failure());
        strokes.push_back({std::size_t(start.value()), std::size_t(count.value()), closed.value()});
    }
    return strokes;
}

Result<BlendTarget> read_target(const Json& t, std::size_t index, std::size_t points, double duration) {
    const std::string where = "\"targets\"[" + std::to_string(index) + "]";
    const std::string field = "targets[" + std::to_string(index) + "]";
    if (auto ok = check_known_fields(t, {"name", "points", "keys"}); !ok) return inside(where, field, ok.failure());
    BlendTarget target;
    if (t.contains("name")) {
        if (!t["name"].is_string() || t["name"].get<std::string>().size() > 40)
            return make_error(ErrorCode::wrong_type, field, N_("{place}: \"name\" must be a string of at most 40 bytes"),
                              {{"place", where}});
        target.name = t["name"].get<std::string>();
    }
    auto pts = read_points<glm::dvec2>(t, "points", limits::kMaxCoordinate, limits::kMaxShapePoints);
    if (!pts) return inside(where, field, pts.failure());
    if (pts->size() != points)
        return make_error(ErrorCode::invalid, field, N_("{place}: \"points\" needs one point per neutral point ({count}), got {got}"),
                          {{"place", where}, {"count", std::to_string(points)}, {"got", std::to_string(pts->size())}});
    auto keys = read_curve_keys(t, "keys", limits::kMinBlendWeight, limits::kMaxBlendWeight, duration);
    if (!keys) return inside(where, field, keys.failure());
    target.points = pts.value();
    target.keys = keys.value();
    return target;
}

Json write_stroke(const ShapeStroke& s) { return {{"start", s.start}, {"count", s.count}, {"closed", s.closed}}; }

}  // namespace

Result<BlendShapesDoc> read_blend_shapes(const Json& fields) {
    if (auto ok = check_known_fields(fields, known_fields({"neutral", "strokes", "targets", "duration"})); !ok)
        return ok.failure();
    if (auto ok = check_overlays("blend-shapes", fields); !ok) return ok.failure();
    BlendShapesDoc doc;
    auto clock = read_clock(fields, 4.0);
    if (!clock) return clock.failure();
    doc.duration = clock->duration;
    doc.time = clock->time;
    auto neutral = read_points<glm::dvec2>(fields, "neutral", limits::kMaxCoordinate, limits::kMaxShapePoints);
    if (!neutral) return neutral.failure();
    if (neutral->empty()) return make_error(ErrorCode::too_few_points, N_("\"neutral\" needs at least one point"), "neutral");
    doc.scene.neutral = neutral.value();
    auto strokes = read_strokes(fields, neutral->size());
    if (!strokes) return strokes.failure();
    doc.scene.strokes = strokes.value();
    if (!fields.contains("targets")) return make_error(ErrorCode::invalid, "targets", N_("missing field {field}"), {{"field", "\"targets\""}});
    const Json& arr = fields["targets"];
    if (!arr.is_array() || arr.empty() || arr.size() > limits::kMaxBlendTargets)
        return make_error(ErrorCode::out_of_range, "targets", N_("\"targets\" must be an array of 1 to {high} targets"),
                          {{"high", std::to_string(limits::kMaxBlendTargets)}});
    for (std::size_t i = 0; i < arr.size(); ++i) {
        auto target = read_target(arr[i], i, neutral->size(), doc.duration);
        if (!target) return target.failure();
        doc.scene.targets.push_back(target.value());
    }
    return doc;
}

Json write_blend_shapes(const BlendShapesDoc& doc) {
    Json strokes = Json::array(), targets = Json::array();
    for (const auto& s : doc.scene.strokes) strokes.push_back(write_stroke(s));
    for (const auto& t : doc.scene.targets)
        targets.push_back({{"name", t.name}, {"points", write_points(t.points)}, {"keys", write_curve_keys(t.keys)}});
    Json fields = {{"neutral", write_points(doc.scene.neutral)}, {"strokes", strokes}, {"targets", targets}};
    write_clock(fields, {doc.duration, doc.time});
    return fields;
}

}  // namespace splinelab::state
