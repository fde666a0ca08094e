#include "skinning.hpp"

#include <algorithm>
#include <numeric>

#include "i18n/translate.hpp"
#include "state/overlay_names.hpp"

namespace splinelab::state {
namespace {

const std::vector<std::pair<const char*, SkinningMethod>> kMethods = {
    {"linear", SkinningMethod::LinearBlend}, {"dual-quaternion", SkinningMethod::DualQuaternion}};

}  // namespace

Result<SkinningDoc> read_skinning(const Json& fields) {
    if (auto ok = check_known_fields(fields, known_fields({"lengths", "width", "rows", "falloff", "method", "keys",
                                                           "duration"}));
        !ok)
        return ok.failure();
    if (auto ok = check_overlays("skinning", fields); !ok) return ok.failure();
    SkinningDoc doc;
    SkinningScene& s = doc.scene;
    auto lengths = read_numbers(fields, "lengths", limits::kMinLinkLength, limits::kMaxLinkLength, limits::kMaxSkinBones);
    if (!lengths) return lengths.failure();
    if (lengths->size() < limits::kMinSkinBones)
        return make_error(ErrorCode::too_few_points, "lengths", N_("\"lengths\" needs {low} or {high} bones, got {got}"),
                          {{"low", std::to_string(limits::kMinSkinBones)}, {"high", std::to_string(limits::kMaxSkinBones)},
                           {"got", std::to_string(lengths->size())}});
    s.lengths = lengths.value();
    auto width = read_number(fields, "width", 0.5, limits::kMinLinkLength, limits::kMaxLinkLength);
    if (!width) return width.failure();
    auto rows = read_int(fields, "rows", 41, limits::kMinSkinRows, limits::kMaxSkinRows);
    if (!rows) return rows.failure();
    auto falloff = read_number(fields, "falloff", 0.3, 0.0, limits::kMaxSkinFalloff);
    if (!falloff) return falloff.failure();
    auto method = read_choice(fields, "method", SkinningMethod::LinearBlend, kMethods);
    if (!method) return method.failure();
    s.width = width.value();
    s.rows = rows.value();
    s.falloff = falloff.value();
    s.method = method.value();
    auto clock = read_clock(fields, 4.0);
    if (!clock) return clock.failure();
    doc.duration = clock->duration;
    doc.time = clock->time;
    if (!fields.contains("keys")) return make_error(ErrorCode::invalid, "keys", N_("missing field {field}"), {{"field", "\"keys\""}});
    auto keys = read_keyed_poses(fields, "keys", s.lengths.size(), -limits::kMaxJointAngle, limits::kMaxJointAngle,
                                 doc.duration);
    if (!keys) return keys.failure();
    s.keys = keys.value();
    return doc;
}

Json write_skinning(const SkinningDoc& doc) {
    const SkinningScene& s = doc.scene;
    Json fields = {{"lengths", s.lengths},
                   {"width", s.width},
                   {"rows", s.rows},
                   {"falloff", s.falloff},
                   {"method", choice_name(s.method, kMethods)},
                   {"keys", write_keyed_poses(s.keys)}};
    write_clock(fields, {doc.duration, doc.time});
    return fields;
}

SkinnedStrip skinned_strip(const SkinningScene& scene) {
    const auto& lengths = scene.lengths;
    SkinnedStrip out;
    out.strip = make_strip(std::accumulate(lengths.begin(), lengths.end(), 0.0), scene.width, std::size_t(scene.rows));
    out.weights = falloff_weights(out.strip.rest, lengths, scene.falloff * *std::min_element(lengths.begin(), lengths.end()));
    out.rest_area = mesh_area(out.strip.rest, out.strip.triangles);
    return out;
}

double area_share_at(const SkinningScene& scene, const SkinnedStrip& strip, double time) {
    std::vector<double> angles = evaluate_keyed_poses(scene.keys, time);
    angles.resize(scene.lengths.size(), 0.0);  // no keys: the rest pose
    const auto motions = bone_motions(scene.lengths, to_radians(angles));
    return mesh_area(skin_vertices(strip.strip.rest, strip.weights, motions, scene.method), strip.strip.triangles) /
           strip.rest_area;
}

}  // namespace splinelab::state
