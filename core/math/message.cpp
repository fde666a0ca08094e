#include "message.hpp"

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

}  // namespace splinelab
