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
// The limit for a local file the user chose to read (the CLI): 10^6 points fit.
inline constexpr std::size_t kMaxLocalFileBytes = 256u << 20;

struct SceneDocument {
    std::string demo;
    Json body;  // the whole object, envelope fields included
};

// Parses and checks the envelope. Never throws, never aborts.
Result<SceneDocument> parse_scene_document(const std::string& text, std::size_t max_bytes = kMaxStateBytes);

// Adds the envelope to a demo's fields.
Json make_scene_document(const std::string& demo, Json fields);

}  // namespace splinelab::state
