// The envelope of a scene state document (docs/state-format.md):
//   {"version": 1, "demo": "<id>", ...demo-specific fields}
// URL state, file import/export and the CLI all read it through here.
#pragma once

#include <iosfwd>
#include <string>
#include <utility>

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

// The same packed parse of a text read from `in` as it is parsed, so that a
// large file is never held whole beside its points; `size` is its length in
// bytes (the file's), checked against the limit before anything is read.
Result<SceneDocument> parse_scene_document_packed(std::istream& in, std::size_t size,
                                                  const limits::ReadLimits& source = limits::kLocalFile);

// The envelope's checks around one JSON parse of a text of `size` bytes:
// parse(doc, depth) fills doc and the nesting measure, or returns false for
// invalid JSON. It is not called on a text over the size limit.
Result<bool> check_document_size(std::size_t size, const limits::ReadLimits& source);
Result<SceneDocument> check_envelope(bool parsed, Json doc, int depth, const limits::ReadLimits& source);
template <class Parse>
Result<SceneDocument> read_scene_document(std::size_t size, const limits::ReadLimits& source, Parse&& parse) {
    if (auto fits = check_document_size(size, source); !fits) return fits.failure();
    Json doc;
    int depth = 0;
    const bool parsed = parse(doc, depth);
    return check_envelope(parsed, std::move(doc), depth, source);
}

// Adds the envelope to a demo's fields.
Json make_scene_document(const std::string& demo, Json fields);

}  // namespace splinelab::state
