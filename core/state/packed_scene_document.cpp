// Apart from scene_document.cpp so that the pages, which never call it, do
// not link the packing parse.
#include "packing_json_reader.hpp"
#include "scene_document.hpp"

namespace splinelab::state {

Result<SceneDocument> parse_scene_document_packed(const std::string& text, const limits::ReadLimits& source) {
    return read_scene_document(text.size(), source,
                               [&](Json& doc, int& depth) { return parse_packing_points(text, doc, depth); });
}

Result<SceneDocument> parse_scene_document_packed(std::istream& in, std::size_t size, const limits::ReadLimits& source) {
    return read_scene_document(size, source, [&](Json& doc, int& depth) { return parse_packing_points(in, doc, depth); });
}

}  // namespace splinelab::state
