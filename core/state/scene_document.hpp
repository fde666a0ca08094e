// The envelope of a scene state document (docs/state-format.md):
//   {"version": 1, "demo": "<id>", ...demo-specific fields}
// URL state, file import/export and the CLI all read it through here.
#pragma once

#include <string>

#include "json_fields.hpp"
#include "limits.hpp"

namespace splinelab::state {

inline constexpr int kStateVersion = 1;
// Documents larger than this are refused before parsing (hostile URLs/messages).
inline constexpr std::size_t kMaxStateBytes = limits::kMaxStateBytes;

struct SceneDocument {
    std::string demo;
    Json body;  // the whole object, envelope fields included
    // The source's limit on "points" of a piecewise family (limits::ReadLimits).
    std::size_t max_points = limits::kMaxPoints;
};

// Parses and checks the envelope, within the limits of the document's source.
// Never throws, never aborts.
Result<SceneDocument> parse_scene_document(const std::string& text,
                                           const limits::ReadLimits& source = limits::kSharedDocument);

// Adds the envelope to a demo's fields.
Json make_scene_document(const std::string& demo, Json fields);

}  // namespace splinelab::state
