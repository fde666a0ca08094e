// The "value" check and measure: any number of the scene's document, as the
// core's writer writes it, so it needs no scene support of its own.
#include "check_kinds.hpp"
#include "field_path.hpp"

namespace splinelab::exercise::checks {
namespace {

// The value at a path ("points[1][0]") of the document.
Result<const Json*> follow_path(const Json& doc, const std::string& text) {
    auto path = parse_field_path(text);
    if (!path)
        return compose_error(ErrorCode::invalid, "field", N_("\"field\" {path}: {error}"), {{"path", state::describe(text)}},
                             {error_arg("error", path.failure())});
    if (!doc.contains(path->field))
        return make_error(ErrorCode::invalid, "field", N_("\"field\": the scene has no field \"{field}\""),
                          {{"field", path->field}});
    const Json* at = &doc[path->field];
    std::string where = path->field;
    for (std::size_t index : path->indices) {
        where += "[" + std::to_string(index) + "]";
        if (!at->is_array() || index >= at->size())
            return make_error(ErrorCode::out_of_range, "field", N_("\"field\": the scene has no {path}"), {{"path", where}});
        at = &(*at)[index];
    }
    return at;
}

}  // namespace

Result<double> field_value_of(const Json& c, const SceneParts& parts) {
    if (!c.contains("field") || !c["field"].is_string())
        return make_error(ErrorCode::wrong_type, N_("\"field\" must be a path into the scene, e.g. \"tension\""), "field");
    SPLINELAB_TRY(value, follow_path(parts.normalized, c["field"].get<std::string>()));
    if (value->is_boolean()) return value->get<bool>() ? 1.0 : 0.0;
    if (!value->is_number())
        return make_error(ErrorCode::wrong_type, "field", N_("\"field\": the scene's {path} is not a number but {value}"),
                          {{"path", c["field"].get<std::string>()}, {"value", state::describe(*value)}});
    return value->get<double>();
}

}  // namespace splinelab::exercise::checks
