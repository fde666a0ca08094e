#include "error_text.hpp"

#include "math/message.hpp"
#include "translate.hpp"

namespace splinelab::i18n {

std::string error_text(const Error& error) {
    // The innermost message: a template with values, or a fixed text that is
    // its own key (kept in text_template once the message was placed in a
    // frame, since `message` is then the composed English).
    std::string text;
    if (error.text_template.empty())
        text = tr(error.message);
    else if (error.text_args.empty())
        text = tr(error.text_template);
    else
        text = fill_template(tr(error.text_template), error.text_args);
    for (const MessageFrame& frame : error.frames) {
        MessageArgs args = frame.args;
        args.push_back({"message", std::move(text)});
        text = fill_template(tr(frame.text_template), args);
    }
    return text;
}

}  // namespace splinelab::i18n
