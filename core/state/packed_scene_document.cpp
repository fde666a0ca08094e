// Apart from scene_document.cpp so that the pages, which never call it, do
// not link the packing parse.
#include "packing_json_reader.hpp"
#include "scene_document.hpp"

namespace splinelab::state {

Result<SceneDocument> parse_scene_document_packed(const std::string& text, const limits::ReadLimits& source) {
    return read_scene_document(text, source, parse_packing_points);
}

}  // namespace splinelab::state
