#include "field_path.hpp"

#include "exercise_limits.hpp"
#include "i18n/translate.hpp"

namespace splinelab::exercise {

Result<FieldPath> parse_field_path(const std::string& text) {
    // `what` is a whole message with {path} for the text.
    const auto fail = [&text](const char* what, MessageArgs args = {}) {
        args.push_back({"path", text});
        return make_error(ErrorCode::invalid, "", what, std::move(args));
    };
    FieldPath path;
    std::size_t i = 0;
    while (i < text.size() && ((text[i] >= 'a' && text[i] <= 'z') || text[i] == '_' ||
                               (i > 0 && text[i] >= '0' && text[i] <= '9')))
        ++i;
    if (i == 0) return fail(N_("the path \"{path}\" must begin with a field name (a-z, _)"));
    path.field = text.substr(0, i);
    while (i < text.size()) {
        if (text[i] != '[') return fail(N_("the path \"{path}\" has '{character}' where '[' or the end belongs"),
                                            {{"character", std::string(1, text[i])}});
        std::size_t index = 0, digits = 0;
        for (++i; i < text.size() && text[i] >= '0' && text[i] <= '9'; ++i, ++digits) {
            index = index * 10 + std::size_t(text[i] - '0');
            if (index > limits::kMaxPathIndex)
                return fail(N_("the path \"{path}\" has an index above the limit of {limit}"),
                            {{"limit", std::to_string(limits::kMaxPathIndex)}});
        }
        if (digits == 0) return fail(N_("the path \"{path}\" needs a whole number inside '[ ]'"));
        if (digits > 1 && text[i - digits] == '0') return fail(N_("the path \"{path}\" has an index with a leading zero"));
        if (i >= text.size() || text[i] != ']') return fail(N_("the path \"{path}\" needs ']' after the index"));
        ++i;
        path.indices.push_back(index);
    }
    return path;
}

std::string path_text(const FieldPath& path) {
    std::string text = path.field;
    for (const std::size_t index : path.indices) text += "[" + std::to_string(index) + "]";
    return text;
}

bool path_within(const FieldPath& inner, const FieldPath& outer) {
    if (inner.field != outer.field || inner.indices.size() < outer.indices.size()) return false;
    for (std::size_t k = 0; k < outer.indices.size(); ++k)
        if (inner.indices[k] != outer.indices[k]) return false;
    return true;
}

}  // namespace splinelab::exercise
