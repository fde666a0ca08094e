#include "scene_document.hpp"

namespace splinelab::state {

Result<SceneDocument> parse_scene_document(const std::string& text, std::size_t max_bytes) {
    if (text.size() > max_bytes)
        return make_error("state is too large (" + std::to_string(text.size()) + " bytes, limit " +
                          std::to_string(max_bytes) + ")");
    // allow_exceptions = false: a parse error yields a "discarded" value instead
    // of a throw, which would abort the exception-free wasm build.
    Json doc = Json::parse(text, nullptr, false);
    if (doc.is_discarded()) return make_error("state is not valid JSON");
    if (!doc.is_object()) return make_error("state must be a JSON object");
    if (!doc.contains("version")) return make_error("missing field \"version\"");
    if (!doc["version"].is_number_integer()) return make_error("\"version\" must be an integer");
    if (doc["version"].get<long long>() != kStateVersion)
        return make_error("unsupported state version " + doc["version"].dump() + " (this build reads version " +
                          std::to_string(kStateVersion) + ")");
    if (!doc.contains("demo") || !doc["demo"].is_string()) return make_error("missing string field \"demo\"");
    return SceneDocument{doc["demo"].get<std::string>(), std::move(doc)};
}

Json make_scene_document(const std::string& demo, Json fields) {
    Json doc = Json::object();
    doc["version"] = kStateVersion;
    doc["demo"] = demo;
    for (auto it = fields.begin(); it != fields.end(); ++it) doc[it.key()] = it.value();
    return doc;
}

}  // namespace splinelab::state
