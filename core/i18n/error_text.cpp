#include "error_text.hpp"

#include "math/message.hpp"
#include "translate.hpp"

namespace splinelab::i18n {

std::string error_text(const Error& error) {
    // The innermost message: a template with values, or a fixed text that is
    // its own key (kept as the template once the message was placed in a
    // frame, since `message` is then the composed English).
    if (!error.text) return tr(error.message);
    const MessageText& t = *error.text;
    std::string text = t.args.empty() ? tr(t.text_template) : fill_template(tr(t.text_template), t.args);
    for (const MessageFrame& frame : t.frames) {
        MessageArgs args = frame.args;
        args.push_back({"message", std::move(text)});
        text = fill_template(tr(frame.text_template), args);
    }
    return text;
}

}  // namespace splinelab::i18n
