#include "exercise_fields.hpp"

#include "exercise_limits.hpp"
#include "math/number_text.hpp"

namespace splinelab::exercise::fields {

std::string at(const std::string& parent, const std::string& key) { return parent.empty() ? key : parent + "." + key; }
std::string at(const std::string& parent, std::size_t index) { return parent + "[" + std::to_string(index) + "]"; }

Error fail(ErrorCode code, const std::string& where, const char* text_template, MessageArgs args) {
    args.insert(args.begin(), MessageArg{"field", where});
    return make_error(code, where, text_template, std::move(args));
}

Result<void> known_fields(const Json& object, const std::string& where, const std::vector<std::string>& allowed) {
    if (!object.is_object()) return fail(ErrorCode::wrong_type, where, N_("\"{field}\" must be an object"));
    for (auto it = object.begin(); it != object.end(); ++it) {
        bool known = false;
        for (const auto& name : allowed) known = known || it.key() == name;
        if (!known) {
            const std::string field = at(where, it.key());
            return make_error(ErrorCode::unknown_field, field, N_("unknown field \"{field}\""), {{"field", field}});
        }
    }
    return {};
}

Result<const Json*> find(const Json& object, const std::string& parent, const std::string& key, bool required) {
    const auto it = object.find(key);
    if (it != object.end()) return &*it;
    if (required) return make_error(ErrorCode::invalid, at(parent, key), N_("missing field \"{field}\""), {{"field", at(parent, key)}});
    return static_cast<const Json*>(nullptr);
}

Result<std::string> text(const Json& object, const std::string& parent, const std::string& key, bool required,
                         bool one_line) {
    SPLINELAB_TRY(value, find(object, parent, key, required));
    if (!value) return std::string();
    const std::string where = at(parent, key);
    if (!value->is_string()) return fail(ErrorCode::wrong_type, where, N_("\"{field}\" must be a text, got {value}"), {{"value", state::describe(*value)}});
    const auto& s = value->get_ref<const std::string&>();
    std::size_t characters = 0;  // UTF-8: every byte but the continuation bytes 10xxxxxx starts one
    for (const char c : s) characters += (static_cast<unsigned char>(c) & 0xC0u) != 0x80u;
    if (characters > limits::kMaxTextLength)
        return fail(ErrorCode::out_of_range, where, N_("\"{field}\" has {count} characters, more than the limit of {limit}"),
                    {{"count", std::to_string(characters)}, {"limit", std::to_string(limits::kMaxTextLength)}});
    if (one_line && s.find_first_of("\r\n") != std::string::npos)
        return fail(ErrorCode::invalid, where, N_("\"{field}\" must be one line"));
    return s;
}

Result<std::string> id_value(const Json& value, const std::string& where) {
    bool fits = value.is_string();
    const std::string s = fits ? value.get<std::string>() : std::string();
    fits = fits && !s.empty() && s.size() <= limits::kMaxIdLength;
    for (const char c : s) fits = fits && ((c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '-');
    if (!fits)
        return fail(ErrorCode::invalid, where, N_("\"{field}\" must be 1 to {limit} characters of a-z, 0-9 and '-', got {value}"),
                    {{"limit", std::to_string(limits::kMaxIdLength)}, {"value", state::describe(value)}});
    return s;
}

Result<std::string> id(const Json& object, const std::string& parent, const std::string& key) {
    SPLINELAB_TRY(value, find(object, parent, key, true));
    return id_value(*value, at(parent, key));
}

Result<Json> scene_fields(const Json& object, const std::string& parent, const std::string& key) {
    SPLINELAB_TRY(fields, fields::object(object, parent, key, true));
    for (const char* envelope : {"version", "demo"})
        if (fields.contains(envelope))
            return fail(ErrorCode::invalid, at(at(parent, key), envelope),
                        N_("\"{field}\" belongs to the exercise, not to a scene in it"));
    return fields;
}

Result<double> number(const Json& object, const std::string& parent, const std::string& key, double fallback,
                      double lo, double hi) {
    SPLINELAB_TRY(value, find(object, parent, key, false));
    if (!value) return fallback;
    if (value->is_number()) {
        const double v = value->get<double>();
        if (v >= lo && v <= hi) return v;
    }
    return fail(value->is_number() ? ErrorCode::out_of_range : ErrorCode::wrong_type, at(parent, key),
                N_("\"{field}\" must be a number from {min} to {max}, got {value}"),
                {{"min", number_text(lo)}, {"max", number_text(hi)}, {"value", state::describe(*value)}});
}

Result<int> integer(const Json& object, const std::string& parent, const std::string& key, int fallback, int lo,
                    int hi) {
    SPLINELAB_TRY(value, find(object, parent, key, false));
    if (!value) return fallback;
    if (value->is_number_integer()) {
        const auto v = value->get<long long>();
        if (v >= lo && v <= hi) return int(v);
    }
    return fail(value->is_number_integer() ? ErrorCode::out_of_range : ErrorCode::wrong_type, at(parent, key),
                N_("\"{field}\" must be a whole number from {min} to {max}, got {value}"),
                {{"min", std::to_string(lo)}, {"max", std::to_string(hi)}, {"value", state::describe(*value)}});
}

Result<bool> boolean(const Json& object, const std::string& parent, const std::string& key, bool fallback) {
    SPLINELAB_TRY(value, find(object, parent, key, false));
    if (!value) return fallback;
    if (!value->is_boolean())
        return fail(ErrorCode::wrong_type, at(parent, key), N_("\"{field}\" must be true or false, got {value}"),
                    {{"value", state::describe(*value)}});
    return value->get<bool>();
}

Result<Json> array(const Json& object, const std::string& parent, const std::string& key, std::size_t max_count,
                   bool required) {
    SPLINELAB_TRY(value, find(object, parent, key, required));
    if (!value) return Json::array();
    const std::string where = at(parent, key);
    if (!value->is_array())
        return fail(ErrorCode::wrong_type, where, N_("\"{field}\" must be an array, got {value}"), {{"value", state::describe(*value)}});
    if (value->size() > max_count)
        return fail(ErrorCode::out_of_range, where, N_("\"{field}\" has {count} entries, more than the limit of {limit}"),
                    {{"count", std::to_string(value->size())}, {"limit", std::to_string(max_count)}});
    return *value;
}

Result<Json> object(const Json& object, const std::string& parent, const std::string& key, bool required) {
    SPLINELAB_TRY(value, find(object, parent, key, required));
    if (!value) return Json();
    if (!value->is_object())
        return fail(ErrorCode::wrong_type, at(parent, key), N_("\"{field}\" must be an object, got {value}"),
                    {{"value", state::describe(*value)}});
    return *value;
}

}  // namespace splinelab::exercise::fields
