// The "value" check and measure: any number of the scene's document, as the
// core's writer writes it, so it needs no scene support of its own.
#include "check_kinds.hpp"
#include "field_path.hpp"

namespace splinelab::exercise::checks {
namespace {

// The value at a path ("points[1][0]") of the document.
Result<const Json*> follow_path(const Json& doc, const std::string& text) {
    auto path = parse_field_path(text);
    if (!path) return make_error(ErrorCode::invalid, "\"field\" " + state::describe(text) + ": " + path.error(), "field");
    if (!doc.contains(path->field))
        return make_error(ErrorCode::invalid, "\"field\": the scene has no field \"" + path->field + "\"", "field");
    const Json* at = &doc[path->field];
    std::string where = path->field;
    for (std::size_t index : path->indices) {
        where += "[" + std::to_string(index) + "]";
        if (!at->is_array() || index >= at->size())
            return make_error(ErrorCode::out_of_range, "\"field\": the scene has no " + where, "field");
        at = &(*at)[index];
    }
    return at;
}

}  // namespace

Result<double> field_value_of(const Json& c, const SceneParts& parts) {
    if (!c.contains("field") || !c["field"].is_string())
        return make_error(ErrorCode::wrong_type, "\"field\" must be a path into the scene, e.g. \"tension\"", "field");
    SPLINELAB_TRY(value, follow_path(parts.normalized, c["field"].get<std::string>()));
    if (value->is_boolean()) return value->get<bool>() ? 1.0 : 0.0;
    if (!value->is_number())
        return make_error(ErrorCode::wrong_type, "\"field\": the scene's " + c["field"].get<std::string>() +
                                                     " is not a number but " + state::describe(*value),
                          "field");
    return value->get<double>();
}

}  // namespace splinelab::exercise::checks
