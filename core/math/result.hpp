// The one error convention of the math library.
//
// Anything that can be given invalid input (too few points, decreasing knots,
// NaN, zero weights, a singular system...) is built through a factory that
// returns Result<T>: either a valid value, or an Error whose message names the
// problem. Once a value exists it is valid, so evaluating it never fails and
// never aborts. No exceptions are thrown, because the WebAssembly build runs
// without exception support.
#pragma once

#include <string>
#include <utility>
#include <variant>

namespace splinelab {

struct Error {
    std::string message;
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

private:
    std::variant<T, Error> data_;
};

inline Error make_error(std::string message) { return Error{std::move(message)}; }

}  // namespace splinelab
