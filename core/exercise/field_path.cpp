#include "field_path.hpp"

#include "exercise_limits.hpp"

namespace splinelab::exercise {

Result<FieldPath> parse_field_path(const std::string& text) {
    const auto fail = [&text](const std::string& what) {
        return make_error(ErrorCode::invalid, "the path \"" + text + "\" " + what);
    };
    FieldPath path;
    std::size_t i = 0;
    while (i < text.size() && ((text[i] >= 'a' && text[i] <= 'z') || text[i] == '_' ||
                               (i > 0 && text[i] >= '0' && text[i] <= '9')))
        ++i;
    if (i == 0) return fail("must begin with a field name (a-z, _)");
    path.field = text.substr(0, i);
    while (i < text.size()) {
        if (text[i] != '[') return fail("has '" + std::string(1, text[i]) + "' where '[' or the end belongs");
        std::size_t index = 0, digits = 0;
        for (++i; i < text.size() && text[i] >= '0' && text[i] <= '9'; ++i, ++digits) {
            index = index * 10 + std::size_t(text[i] - '0');
            if (index > limits::kMaxPathIndex)
                return fail("has an index above the limit of " + std::to_string(limits::kMaxPathIndex));
        }
        if (digits == 0) return fail("needs a whole number inside '[ ]'");
        if (digits > 1 && text[i - digits] == '0') return fail("has an index with a leading zero");
        if (i >= text.size() || text[i] != ']') return fail("needs ']' after the index");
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
