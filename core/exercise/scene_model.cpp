#include "scene_model.hpp"

#include <utility>

#include "exercise_demos.hpp"
#include "i18n/translate.hpp"
#include "scene_parts.hpp"
#include "scene_support_table.hpp"

namespace splinelab::exercise {
namespace {

using state::Json;

Result<std::string> read_envelope(const Json& document) {
    if (!document.is_object()) return make_error(ErrorCode::parse, N_("the scene must be a JSON object"));
    if (!document.contains("version") || !document["version"].is_number_integer())
        return make_error(ErrorCode::wrong_type, N_("the scene needs an integer \"version\""), "version");
    if (document["version"].get<long long>() != state::kStateVersion)
        return make_error(ErrorCode::out_of_range, "version",
                          N_("unsupported state version {value} (this build reads version {version})"),
                          {{"value", state::describe(document["version"])}, {"version", std::to_string(state::kStateVersion)}});
    if (!document.contains("demo") || !document["demo"].is_string())
        return make_error(ErrorCode::wrong_type, N_("the scene needs a string \"demo\""), "demo");
    return document["demo"].get<std::string>();
}

// A demo this build's exercise code does not read: a page module carries
// only its own demo's scene support (scene_support.hpp), and a curve page
// only the plane's curves, which its demo draws.
Error missing_support(const std::string& demo, const Json& document) {
    if (!is_known_demo(demo))
        return make_error(ErrorCode::unknown_demo, "demo", N_("\"demo\" \"{demo}\" is not a demo of Spline Lab"),
                          {{"demo", demo}});
    if (state::point_dimension(document) == 3)
        return make_error(ErrorCode::unknown_demo, "points",
                          // TRANSLATORS: {demo} is a demo's id ("bezier"); "splinelab" is the command-line tool's name.
                          N_("exercises on 3D {demo} scenes are not part of this page; the splinelab tool grades them"),
                          {{"demo", demo}});
    return make_error(ErrorCode::unknown_demo, "demo",
                      N_("exercises on the {demo} demo are not part of this page; open them on the {demo} page"),
                      {{"demo", demo}});
}

}  // namespace

Result<SceneModel> SceneModel::load(const state::Json& document) {
    auto demo = read_envelope(document);
    if (!demo) return demo.failure();
    auto parts = std::make_shared<SceneParts>();
    parts->demo = demo.value();
    parts->support = find_scene_support(parts->demo, document);
    if (!parts->support) return missing_support(parts->demo, document);
    // Read and written again by the same core writer, so two documents that
    // mean the same scene compare equal.
    SPLINELAB_TRY(fields, parts->support->load(parts->demo, document, *parts));
    parts->normalized = state::make_scene_document(parts->demo, std::move(fields));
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
