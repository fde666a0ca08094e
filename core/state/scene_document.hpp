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

// The same verdicts, messages and scenes, but each array of points of the
// top-level object is held packed (packed_points.hpp) while it is rows of 2
// or 3 numbers: for the CLI's local files, whose 10^6 points would take
// about 86 bytes each as a JSON tree. Only read_points and point_dimension
// look into a packed array, so the result is for the curve scene readers
// (parse_curve_scene, read_camera_path), not for dumping or editing.
// Defined in packed_scene_document.cpp, apart from the pages' parse.
Result<SceneDocument> parse_scene_document_packed(const std::string& text,
                                                  const limits::ReadLimits& source = limits::kLocalFile);

// The envelope's checks around one JSON parse: parse(text, doc, depth)
// fills doc and the nesting measure, or returns false for invalid JSON.
using JsonParse = bool (*)(const std::string& text, Json& doc, int& depth);
Result<SceneDocument> read_scene_document(const std::string& text, const limits::ReadLimits& source, JsonParse parse);

// Adds the envelope to a demo's fields.
Json make_scene_document(const std::string& demo, Json fields);

}  // namespace splinelab::state
