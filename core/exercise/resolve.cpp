#include "resolve.hpp"

#include <cmath>
#include <cstdint>
#include <cstdio>

#include "exercise_errors.hpp"

namespace splinelab::exercise {

using state::Json;

Result<Json> resolve_numbers(const Json& value, const Variables& variables, const std::string& field) {
    if (value.is_string()) {
        const auto& text = value.get_ref<const std::string&>();
        if (text.empty() || text[0] != '=') return value;
        // The '=' read as a space: positions in messages count in the text as written.
        auto number = evaluate_expression(" " + text.substr(1), variables);
        if (!number) {
            const Error& e = number.failure();
            return compose_error(e.code, field, N_("{field}: {error} in \"{expression}\""),
                                 {{"field", field}, {"expression", text.substr(0, 60)}}, {error_arg("error", e)});
        }
        // A whole result is written as an integer: a field such as "steps"
        // or "degree" takes whole numbers only, and 10.0 is not one to JSON.
        const double v = number.value();
        if (std::floor(v) == v && std::fabs(v) <= 9007199254740992.0) return Json(static_cast<std::int64_t>(v));
        return Json(v);
    }
    if (value.is_array()) {
        Json out = Json::array();
        for (std::size_t i = 0; i < value.size(); ++i) {
            auto item = resolve_numbers(value[i], variables, field + "[" + std::to_string(i) + "]");
            if (!item) return item;
            out.push_back(std::move(item).value());
        }
        return out;
    }
    if (value.is_object()) {
        Json out = Json::object();
        for (auto it = value.begin(); it != value.end(); ++it) {
            auto item = resolve_numbers(it.value(), variables, field.empty() ? it.key() : field + "." + it.key());
            if (!item) return item;
            out[it.key()] = std::move(item).value();
        }
        return out;
    }
    return value;
}

std::string substitute_values(const std::string& text, const Variables& variables) {
    std::string out;
    out.reserve(text.size());
    for (std::size_t i = 0; i < text.size(); ++i) {
        bool replaced = false;
        if (text[i] == '{') {
            const std::size_t close = text.find('}', i + 1);
            if (close != std::string::npos) {
                const std::string name = text.substr(i + 1, close - i - 1);
                for (const auto& variable : variables) {
                    if (variable.first != name) continue;
                    out += value_text(variable.second);
                    i = close;
                    replaced = true;
                    break;
                }
            }
        }
        if (!replaced) out += text[i];
    }
    return out;
}

std::string value_text(double value) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.3f", value);
    std::string text = buf;
    if (text.find('.') != std::string::npos) {
        while (text.back() == '0') text.pop_back();
        if (text.back() == '.') text.pop_back();
    }
    if (text == "-0") text = "0";
    if (!text.empty() && text[0] == '-') text = "\xE2\x88\x92" + text.substr(1);
    return text;
}

}  // namespace splinelab::exercise
