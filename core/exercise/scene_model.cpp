#include "scene_model.hpp"

#include <type_traits>
#include <utility>

#include "scene_parts.hpp"

namespace splinelab::exercise {
namespace {

using state::Json;

Result<std::string> read_envelope(const Json& document) {
    if (!document.is_object()) return make_error(ErrorCode::parse, "the scene must be a JSON object");
    if (!document.contains("version") || !document["version"].is_number_integer())
        return make_error(ErrorCode::wrong_type, "the scene needs an integer \"version\"", "version");
    if (document["version"].get<long long>() != state::kStateVersion)
        return make_error(ErrorCode::out_of_range,
                          "unsupported state version " + state::describe(document["version"]) + " (this build reads version " +
                              std::to_string(state::kStateVersion) + ")",
                          "version");
    if (!document.contains("demo") || !document["demo"].is_string())
        return make_error(ErrorCode::wrong_type, "the scene needs a string \"demo\"", "demo");
    return document["demo"].get<std::string>();
}

template <class P>
Result<CurveParts<P>> read_curve(const std::string& demo, const Json& document) {
    auto read = state::parse_curve_scene<P>(state::SceneDocument{demo, document});
    if (!read) return read.failure();
    state::CurveScene<P> scene = std::move(read).value();
    // The Lagrange page's "runge" switch replaces the points by samples of
    // Runge's function: the checks measure the curve the student sees.
    if constexpr (std::is_same_v<P, glm::dvec2>) {
        if (auto* lagrange = std::get_if<state::LagrangeScene<P>>(&scene))
            if (auto runge = state::read_runge(document, *lagrange); !runge) return runge.failure();
    }
    auto curve = state::build_curve(scene);
    return CurveParts<P>{std::move(scene), std::move(curve)};
}

// Reads a scene with its core/state reader into `slot` and writes it again
// with the same core writer into `fields`.
template <class T, class Read, class Write>
Result<void> read_with(const Json& d, Read read, Write write, std::optional<T>& slot, Json& fields) {
    auto doc = read(d);
    if (!doc) return doc.failure();
    fields = write(doc.value());
    slot = std::move(doc).value();
    return {};
}

Result<void> read_other(const std::string& demo, const Json& d, SceneParts& parts, Json& fields) {
    if (demo == "compare") return read_with(d, state::compare::read_scene, state::compare::write_scene, parts.compare, fields);
    if (demo == "animation") {
        if (auto r = read_with(d, state::read_animation, state::write_animation, parts.animation, fields); !r) return r;
        const state::AnimationScene& s = parts.animation->scene;
        parts.motion = anim::KeyframeMotion::build(s.keys, s.interpolation, s.timing, s.duration, s.key_times);
        return {};
    }
    if (demo == "camera-path") {
        if (auto r = read_with(d, state::read_camera_path, state::write_camera_path, parts.camera, fields); !r) return r;
        parts.camera_path = state::build_camera_path(parts.camera->scene);
        return {};
    }
    if (demo == "inverse-kinematics")
        return read_with(d, state::read_inverse_kinematics, state::write_inverse_kinematics, parts.ik, fields);
    if (demo == "blend-shapes") return read_with(d, state::read_blend_shapes, state::write_blend_shapes, parts.blend, fields);
    if (demo == "skinning") return read_with(d, state::read_skinning, state::write_skinning, parts.skinning, fields);
    if (demo == "forward-differencing")
        return read_with(d, state::read_forward_differencing, state::write_forward_differencing, parts.forward, fields);
    if (demo == "surface") {
        const auto read = [](const Json& f) { return state::surface::read_surface(f, OrbitCamera{}); };
        if (auto r = read_with(d, read, state::surface::write_surface, parts.surface, fields); !r) return r;
        parts.patch = state::surface::surface_of(parts.surface->net);
        return {};
    }
    return make_error(ErrorCode::unknown_demo, "\"demo\" \"" + demo + "\" is not a demo of Spline Lab", "demo");
}

// Reads the demo's scene into `parts` and writes it again with the same
// core writer, so two documents that mean the same scene compare equal.
Result<void> read_scene(const std::string& demo, const Json& d, SceneParts& parts) {
    Json fields;
    if (state::is_curve_demo(demo) && state::point_dimension(d) == 3) {
        auto curve = read_curve<glm::dvec3>(demo, d);
        if (!curve) return curve.failure();
        fields = state::curve_scene_fields(curve->scene);
        parts.curve3 = std::move(curve).value();
    } else if (state::is_curve_demo(demo)) {
        auto curve = read_curve<glm::dvec2>(demo, d);
        if (!curve) return curve.failure();
        fields = state::curve_scene_fields(curve->scene);
        parts.curve2 = std::move(curve).value();
    } else if (auto read = read_other(demo, d, parts, fields); !read) {
        return read;
    }
    parts.normalized = state::make_scene_document(demo, std::move(fields));
    return {};
}

}  // namespace

const Result<PiecewiseCurve<glm::dvec2>>& SceneParts::compare_curve(state::compare::Family family) const {
    auto it = compare_curves_.find(family);
    if (it == compare_curves_.end()) {
        const std::vector<glm::dvec2> none;
        it = compare_curves_.emplace(family, state::compare::build_family(family, compare ? compare->points : none)).first;
    }
    return it->second;
}

Result<SceneModel> SceneModel::load(const state::Json& document) {
    auto demo = read_envelope(document);
    if (!demo) return demo.failure();
    auto parts = std::make_shared<SceneParts>();
    parts->demo = demo.value();
    if (auto read = read_scene(parts->demo, document, *parts); !read) return read.failure();
    SceneModel model;
    model.parts_ = std::move(parts);
    return model;
}

const std::string& SceneModel::demo() const { return parts_->demo; }

const state::Json& SceneModel::normalized() const { return parts_->normalized; }

Result<state::Json> normalize_document(const state::Json& document) {
    auto model = SceneModel::load(document);
    if (!model) return model.failure();
    return model->normalized();
}

}  // namespace splinelab::exercise
