// Typed, bounded reads of one field of an exercise document. Every error
// names the field by its full path ("goals[2].points") in the message and in
// Error::field; nothing here throws.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "i18n/translate.hpp"
#include "math/result.hpp"
#include "state/json_fields.hpp"

namespace splinelab::exercise::fields {

using state::Json;

// "goals[2]" and "points" -> "goals[2].points"; "goals" and 2 -> "goals[2]".
std::string at(const std::string& parent, const std::string& key);
std::string at(const std::string& parent, std::size_t index);

// The error of field `where`: "\"goals[2].points\" must be ...".
// `text_template` is the whole message, marked N_, with {field} for `where`:
// N_("\"{field}\" must be an object").
Error fail(ErrorCode code, const std::string& where, const char* text_template, MessageArgs args = {});

// The object at `where` may contain only `allowed`.
Result<void> known_fields(const Json& object, const std::string& where, const std::vector<std::string>& allowed);

// The field's value, or nullptr when absent (an error when `required`).
Result<const Json*> find(const Json& object, const std::string& parent, const std::string& key, bool required);

// Texts: at most limits::kMaxTextLength characters of UTF-8; `one_line` refuses line breaks.
Result<std::string> text(const Json& object, const std::string& parent, const std::string& key, bool required,
                         bool one_line = false);
// Ids: 1 to limits::kMaxIdLength characters of a-z, 0-9 and '-'; `where` names the value.
Result<std::string> id_value(const Json& value, const std::string& where);
Result<std::string> id(const Json& object, const std::string& parent, const std::string& key);
// A scene's fields (start, solution, a mistake's state): an object without the envelope.
Result<Json> scene_fields(const Json& object, const std::string& parent, const std::string& key);
Result<double> number(const Json& object, const std::string& parent, const std::string& key, double fallback,
                      double lo, double hi);
Result<int> integer(const Json& object, const std::string& parent, const std::string& key, int fallback, int lo,
                    int hi);
Result<bool> boolean(const Json& object, const std::string& parent, const std::string& key, bool fallback);
// An array of at most `max_count` entries (absent: an empty array, or an error when `required`).
Result<Json> array(const Json& object, const std::string& parent, const std::string& key, std::size_t max_count,
                   bool required = false);
// An object (absent: an error when `required`, else null).
Result<Json> object(const Json& object, const std::string& parent, const std::string& key, bool required);

}  // namespace splinelab::exercise::fields
