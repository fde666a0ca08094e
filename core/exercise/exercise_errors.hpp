// Errors of the exercise core whose values are themselves words: a scene
// kind ("a curve scene"), another error's message. The Error's message, what
// the CLI prints, has them in English; what i18n::error_text shows has them
// in the locale active when the error was made, so a translated template
// never quotes an English sentence.
#pragma once

#include <string>
#include <vector>

#include "i18n/error_text.hpp"
#include "i18n/translate.hpp"
#include "math/result.hpp"

namespace splinelab::exercise {

struct TextArg {
    const char* name;
    std::string english, shown;
};

// A text marked N_ where it is declared, for a {name} of a message.
inline TextArg text_arg(const char* name, const char* english) { return {name, english, i18n::tr(english)}; }
// Another error's message, for a {name} of a message that quotes it.
inline TextArg error_arg(const char* name, const Error& inner) { return {name, inner.message, i18n::error_text(inner)}; }

inline Error compose_error(ErrorCode code, std::string field, const char* text_template, MessageArgs args,
                           const std::vector<TextArg>& texts) {
    MessageArgs english = args;
    for (const TextArg& t : texts) {
        english.push_back({t.name, t.english});
        args.push_back({t.name, t.shown});
    }
    return make_error_shown(code, std::move(field), fill_template(text_template, english), text_template, std::move(args));
}

// The same error with "field: " put before its message, in both languages.
inline Error prefixed_error(const Error& inner, const std::string& prefix_field) {
    return compose_error(inner.code, inner.field, "{field}: {error}", {{"field", prefix_field}}, {error_arg("error", inner)});
}

}  // namespace splinelab::exercise
