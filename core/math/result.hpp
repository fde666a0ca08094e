// The one error convention of Spline Lab, from the math up to the pages.
//
// Anything that can be given invalid input (too few points, decreasing knots,
// NaN, zero weights, a singular system...) is built through a factory that
// returns Result<T>: either a valid value, or an Error. Once a value exists it
// is valid, so evaluating it never fails and never aborts. No exceptions are
// thrown, because the WebAssembly build runs without exception support.
//
// An Error carries a code for code to branch on, the field of the input it
// is about (for documents: "points[3]", "knots"; empty when it is about the
// whole input) and a message for people. Code never searches the message.
#pragma once

#include <memory>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include "message.hpp"

namespace splinelab {

enum class ErrorCode {
    invalid,           // anything not covered below
    parse,             // not JSON, or not the expected shape of document
    unknown_field,     // a key the format does not have
    wrong_type,        // a value of the wrong JSON type
    out_of_range,      // a number or count outside its documented bounds
    not_finite,        // NaN or infinity
    too_few_points,    // fewer points than the construction needs
    coincident_points, // points that coincide where a construction needs distinct ones
    bad_knots,         // decreasing, too many or wrongly spaced knots
    singular,          // a linear system without a unique solution
    unknown_demo,      // a document for a demo this build does not have
};

struct Error {
    std::string message;  // English, complete: what the CLI prints
    ErrorCode code = ErrorCode::invalid;
    std::string field;
    // For translation (i18n::error_text); none for a fixed text, which is
    // then its own catalog key.
    std::shared_ptr<const MessageText> text = {};
};

template <class T>
class Result {
public:
    Result(T value) : data_(std::move(value)) {}           // NOLINT: implicit by design
    Result(Error error) : data_(std::move(error)) {}       // NOLINT: implicit by design

    bool ok() const { return std::holds_alternative<T>(data_); }
    explicit operator bool() const { return ok(); }

    // Precondition: ok(). Checked by callers; value() on an error is a bug.
    const T& value() const& { return std::get<T>(data_); }
    T&& value() && { return std::get<T>(std::move(data_)); }
    const T* operator->() const { return &std::get<T>(data_); }
    const T& operator*() const { return std::get<T>(data_); }

    // The message of the error, or "" when ok().
    const std::string& error() const {
        static const std::string none;
        return ok() ? none : std::get<Error>(data_).message;
    }
    // Precondition: !ok().
    const Error& failure() const { return std::get<Error>(data_); }
    ErrorCode code() const { return ok() ? ErrorCode::invalid : std::get<Error>(data_).code; }

private:
    std::variant<T, Error> data_;
};

// Success or an Error, for operations that produce nothing (loading a scene).
template <>
class Result<void> {
public:
    Result() = default;
    Result(Error error) : error_(std::move(error)), failed_(true) {}  // NOLINT: implicit by design

    bool ok() const { return !failed_; }
    explicit operator bool() const { return ok(); }
    const std::string& error() const { return error_.message; }
    const Error& failure() const { return error_; }
    ErrorCode code() const { return error_.code; }

private:
    Error error_;
    bool failed_ = false;
};

// The factories are out of line: an error is made at hundreds of places,
// and each inlined copy of building its texts would cost the page's module.
Error make_error(std::string message);
Error make_error(ErrorCode code, std::string message, std::string field = {});
// A message built from a template (mark it N_ for the catalogs) and named
// values: `message` is the English text, and a translator's template gets
// the same values.
Error make_error(ErrorCode code, std::string field, const char* text_template, MessageArgs args);
// The same with an English message of its own, for a template whose values
// are words themselves: English in the message, as shown in `args`.
Error make_error_shown(ErrorCode code, std::string field, std::string message, std::string text_template,
                       MessageArgs args);
// `inner` placed in a template at {message} ("{place}: {message}"), so that
// the composed text translates as a whole: the inner message's own template
// and values are kept, and the frame's template is looked up too. The code
// stays the inner one's; the field is the given one.
Error within_error(Error inner, std::string field, const char* frame_template, MessageArgs args);
// The same Error with another code and field, its texts unchanged: for a
// reader that reports a helper's message under its own code.
Error recoded_error(Error error, ErrorCode code, std::string field = {});

}  // namespace splinelab
