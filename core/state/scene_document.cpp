#include "scene_document.hpp"

#include <algorithm>

#include "i18n/translate.hpp"

namespace splinelab::state {

namespace {

// allow_exceptions = false: a parse error yields a "discarded" value instead
// of a throw, which would abort the exception-free wasm build. The callback
// only measures the nesting.
bool parse_tree(const std::string& text, Json& doc, int& depth) {
    const Json::parser_callback_t measure = [&depth](int d, Json::parse_event_t, Json&) {
        depth = std::max(depth, d);
        return true;
    };
    doc = Json::parse(text, measure, false);
    return !doc.is_discarded();
}

}  // namespace

Result<bool> check_document_size(std::size_t size, const limits::ReadLimits& source) {
    if (size > source.bytes)
        return make_error(ErrorCode::invalid, {}, N_("state is too large ({size} bytes, limit {limit})"),
                          {{"size", std::to_string(size)}, {"limit", std::to_string(source.bytes)}});
    return true;
}

Result<SceneDocument> check_envelope(bool parsed, Json doc, int depth, const limits::ReadLimits& source) {
    if (!parsed) return make_error(ErrorCode::invalid, N_("state is not valid JSON"));
    if (depth > limits::kMaxNestingDepth)
        return make_error(ErrorCode::invalid, {}, N_("state nests {depth} levels deep, more than the limit of {limit}"),
                          {{"depth", std::to_string(depth)}, {"limit", std::to_string(limits::kMaxNestingDepth)}});
    if (!doc.is_object()) return make_error(ErrorCode::invalid, N_("state must be a JSON object"));
    if (!doc.contains("version")) return make_error(ErrorCode::invalid, {}, N_("missing field {field}"), {{"field", "\"version\""}});
    if (!doc["version"].is_number_integer()) return make_error(ErrorCode::invalid, N_("\"version\" must be an integer"));
    if (doc["version"].get<long long>() != kStateVersion)
        return make_error(ErrorCode::invalid, {}, N_("unsupported state version {version} (this build reads version {supported})"),
                          {{"version", describe(doc["version"])}, {"supported", std::to_string(kStateVersion)}});
    if (!doc.contains("demo") || !doc["demo"].is_string()) return make_error(ErrorCode::invalid, N_("missing string field \"demo\""));
    return SceneDocument{doc["demo"].get<std::string>(), std::move(doc), source.points};
}

Result<SceneDocument> parse_scene_document(const std::string& text, const limits::ReadLimits& source) {
    return read_scene_document(text.size(), source, [&](Json& doc, int& depth) { return parse_tree(text, doc, depth); });
}

Json make_scene_document(const std::string& demo, Json fields) {
    Json doc = Json::object();
    doc["version"] = kStateVersion;
    doc["demo"] = demo;
    for (auto it = fields.begin(); it != fields.end(); ++it) doc[it.key()] = it.value();
    return doc;
}

}  // namespace splinelab::state
