#include "scene_document.hpp"

#include <algorithm>

#include "i18n/translate.hpp"

namespace splinelab::state {

Result<SceneDocument> parse_scene_document(const std::string& text, const limits::ReadLimits& source) {
    if (text.size() > source.bytes)
        return make_error(ErrorCode::invalid, {}, N_("state is too large ({size} bytes, limit {limit})"),
                          {{"size", std::to_string(text.size())}, {"limit", std::to_string(source.bytes)}});
    // allow_exceptions = false: a parse error yields a "discarded" value instead
    // of a throw, which would abort the exception-free wasm build. The
    // callback only measures the nesting.
    int depth = 0;
    const Json::parser_callback_t measure = [&depth](int d, Json::parse_event_t, Json&) {
        depth = std::max(depth, d);
        return true;
    };
    Json doc = Json::parse(text, measure, false);
    if (doc.is_discarded()) return make_error(ErrorCode::invalid, N_("state is not valid JSON"));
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

Json make_scene_document(const std::string& demo, Json fields) {
    Json doc = Json::object();
    doc["version"] = kStateVersion;
    doc["demo"] = demo;
    for (auto it = fields.begin(); it != fields.end(); ++it) doc[it.key()] = it.value();
    return doc;
}

}  // namespace splinelab::state
