// A message as a template with named values, "{field} needs at least
// {count} points", so that a layer above can translate the template and
// fill in the same values (i18n::error_text) while the CLI prints English.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace splinelab {

// The name is a literal (the placeholder as the template writes it); only
// the value is built, so making an error costs one string per value.
struct MessageArg {
    const char* name;
    std::string value;
};
using MessageArgs = std::vector<MessageArg>;

// A template around another message, which it places at {message}:
// "{place}: {message}" puts a field's name before what is wrong with it.
struct MessageFrame {
    std::string text_template;
    MessageArgs args;
};

// What translating an Error needs (i18n::error_text): the innermost
// message's template and values, and the templates it was placed in,
// innermost first. Shared, not copied, as an Error travels up through
// Result<T>s: an Error stays three fields and a pointer.
struct MessageText {
    std::string text_template;  // a fixed text is its own template, without values
    MessageArgs args;
    std::vector<MessageFrame> frames;
};

// Replaces each {name} by its value; {{ and }} are literal braces. A
// placeholder with no value is left as written.
std::string fill_template(std::string_view text, const MessageArgs& args);

}  // namespace splinelab
