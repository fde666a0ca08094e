#include "message.hpp"

#include "result.hpp"

namespace splinelab {

std::string fill_template(std::string_view text, const MessageArgs& args) {
    std::string out;
    out.reserve(text.size() + 16);
    for (std::size_t i = 0; i < text.size(); ++i) {
        const char c = text[i];
        if ((c == '{' || c == '}') && i + 1 < text.size() && text[i + 1] == c) {
            out += c;
            ++i;
            continue;
        }
        if (c == '{') {
            const std::size_t end = text.find('}', i + 1);
            if (end != std::string_view::npos) {
                const std::string_view name = text.substr(i + 1, end - i - 1);
                const MessageArg* found = nullptr;
                for (const MessageArg& a : args)
                    if (a.name == name) found = &a;
                if (found) {
                    out += found->value;
                    i = end;
                    continue;
                }
            }
        }
        out += c;
    }
    return out;
}

Error make_error(std::string message) { return Error{std::move(message), ErrorCode::invalid, {}, {}}; }

Error make_error(ErrorCode code, std::string message, std::string field) {
    return Error{std::move(message), code, std::move(field), {}};
}

Error make_error(ErrorCode code, std::string field, const char* text_template, MessageArgs args) {
    std::string message = fill_template(text_template, args);
    return Error{std::move(message), code, std::move(field),
                 std::make_shared<const MessageText>(MessageText{text_template, std::move(args), {}})};
}

Error make_error_shown(ErrorCode code, std::string field, std::string message, std::string text_template,
                       MessageArgs args) {
    return Error{std::move(message), code, std::move(field),
                 std::make_shared<const MessageText>(MessageText{std::move(text_template), std::move(args), {}})};
}

Error within_error(Error inner, std::string field, const char* frame_template, MessageArgs args) {
    // A fixed inner text becomes a template without values: the same key.
    MessageText text = inner.text ? *inner.text : MessageText{inner.message, {}, {}};
    MessageArgs filled = args;
    filled.push_back({"message", std::move(inner.message)});
    inner.message = fill_template(frame_template, filled);
    text.frames.push_back({frame_template, std::move(args)});
    inner.text = std::make_shared<const MessageText>(std::move(text));
    inner.field = std::move(field);
    return inner;
}

Error recoded_error(Error error, ErrorCode code, std::string field) {
    error.code = code;
    error.field = std::move(field);
    return error;
}

}  // namespace splinelab
