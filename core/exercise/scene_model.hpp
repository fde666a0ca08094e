// A state document as the checks see it: read through core/state (the same
// readers as the app and the CLI) and built once, so every check of one
// grading shares the curve, the motion or the chain it measures.
#pragma once

#include <memory>
#include <string>

#include "math/result.hpp"
#include "state/json_fields.hpp"

namespace splinelab::exercise {

struct SceneParts;  // scene_model.cpp: the demo's scene and what is built from it

class SceneModel {
public:
    // `document`: a full state document (envelope included) of any demo.
    static Result<SceneModel> load(const state::Json& document);
    const std::string& demo() const;
    // The document as the core's writer writes it (every default written out).
    const state::Json& normalized() const;
    const SceneParts& parts() const { return *parts_; }

private:
    std::shared_ptr<const SceneParts> parts_;
};

// Any demo's document read and written again by core/state: the form the
// locks compare and the CLI prints.
Result<state::Json> normalize_document(const state::Json& document);

}  // namespace splinelab::exercise
