// What a scene support is (private to core/exercise): the demos whose
// documents it reads, its reader, and the implementations of the check and
// measure kinds that need its parts. The kinds' names, fields and the demos
// they fit stay in checks.cpp for every build, so a check that names a kind
// this support lacks still gets its usual words ("\"knots\" checks a bspline
// or nurbs scene, not hermite").
#pragma once

#include <string>
#include <vector>

#include "check_kinds.hpp"
#include "scene_support.hpp"

namespace splinelab::exercise {

template <class F>
struct KindImpl {
    const char* kind;
    F run;
};

struct SceneSupport {
    std::vector<std::string> demos;
    // Reads `document` (a state document of one of `demos`) with its
    // core/state reader into `parts`, builds what the checks measure once,
    // and returns the scene's fields as the same core writer writes them.
    Result<state::Json> (*load)(const std::string& demo, const state::Json& document, SceneParts& parts) = nullptr;
    std::vector<KindImpl<checks::Check>> checks;
    // Numbers, each serving the check and the measure of its name ("degree").
    std::vector<KindImpl<checks::Quantity>> quantities;
    std::vector<KindImpl<checks::Measure>> measures;
    // 3: only documents whose points are 3D; 2: only the others; 0: any.
    int dimension = 0;
};

// The registered support that reads `document` of `demo`, or null when this
// build has none.
const SceneSupport* find_scene_support(const std::string& demo, const state::Json& document);

template <class F>
F find_kind(const std::vector<KindImpl<F>>& kinds, const std::string& kind) {
    for (const auto& k : kinds)
        if (kind == k.kind) return k.run;
    return nullptr;
}

// Reads a scene with its core/state reader into `slot` and returns it as the
// same core writer writes it: most supports' `load`.
template <class T, class Read, class Write>
Result<state::Json> read_with(const state::Json& document, Read read, Write write, std::optional<T>& slot) {
    auto doc = read(document);
    if (!doc) return doc.failure();
    state::Json fields = write(doc.value());
    slot = std::move(doc).value();
    return fields;
}

}  // namespace splinelab::exercise
