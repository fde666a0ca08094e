#include "expression.hpp"

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>

#include "exercise_limits.hpp"
#include "i18n/translate.hpp"
#include "portable_math.hpp"

namespace splinelab::exercise {
namespace {

constexpr double kPi = 3.14159265358979323846;

bool is_digit(char c) { return c >= '0' && c <= '9'; }
bool is_name_start(char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_'; }
bool is_name_char(char c) { return is_name_start(c) || is_digit(c); }

// Recursive descent over the usual grammar, lowest precedence first:
//   sum     = product (("+" | "-") product)*
//   product = unary (("*" | "/") unary)*
//   unary   = ("-" | "+") unary | power
//   power   = primary ("^" unary)?        right-associative; -2^2 is -(2^2)
//   primary = number | name | name "(" sum ("," sum)* ")" | "(" sum ")"
// Positions in messages count characters from 1.
class Parser {
public:
    Parser(const std::string& text, const Variables& variables) : text_(text), variables_(variables) {}

    Result<double> parse() {
        auto value = sum(0);
        if (!value) return value;
        skip_space();
        if (pos_ < text_.size()) return fail(N_("unexpected '{character}' at {position}"), {{"character", std::string(1, text_[pos_])}});
        return value;
    }

private:
    const std::string& text_;
    const Variables& variables_;
    std::size_t pos_ = 0;

    // `text_template` ends in "at {position}": where in the expression, from 1.
    Error fail(const char* text_template, MessageArgs args = {}) const {
        args.push_back({"position", std::to_string(pos_ + 1)});
        return make_error(ErrorCode::invalid, "", text_template, std::move(args));
    }
    void skip_space() {
        while (pos_ < text_.size() && (text_[pos_] == ' ' || text_[pos_] == '\t')) ++pos_;
    }
    bool accept(char c) {
        skip_space();
        if (pos_ < text_.size() && text_[pos_] == c) {
            ++pos_;
            return true;
        }
        return false;
    }

    // A left-associative chain of operands joined by `first` or `second`.
    template <class Operand, class Combine>
    Result<double> chain(int depth, char first, char second, Operand operand, Combine combine) {
        auto left = (this->*operand)(depth);
        if (!left) return left;
        double value = left.value();
        for (;;) {
            const bool is_first = accept(first);
            if (!is_first && !accept(second)) return value;
            auto right = (this->*operand)(depth);
            if (!right) return right;
            value = combine(is_first, value, right.value());
        }
    }

    Result<double> sum(int depth) {
        return chain(depth, '+', '-', &Parser::product, [](bool plus, double a, double b) { return plus ? a + b : a - b; });
    }

    Result<double> product(int depth) {
        return chain(depth, '*', '/', &Parser::unary, [](bool times, double a, double b) { return times ? a * b : a / b; });
    }

    Result<double> unary(int depth) {
        if (depth > limits::kMaxExpressionDepth)
            return fail(N_("the expression nests more than {limit} levels deep at {position}"),
                        {{"limit", std::to_string(limits::kMaxExpressionDepth)}});
        if (accept('-')) {
            auto inner = unary(depth + 1);
            if (!inner) return inner;
            return -inner.value();
        }
        if (accept('+')) return unary(depth + 1);
        auto base = primary(depth);
        if (!base) return base;
        if (!accept('^')) return base;
        auto exponent = unary(depth + 1);
        if (!exponent) return exponent;
        return power(base.value(), exponent.value());
    }

    Result<double> primary(int depth) {
        skip_space();
        if (pos_ >= text_.size()) return fail(N_("expected a number, a name or '(' at {position}"));
        const char c = text_[pos_];
        if (c == '(') {
            ++pos_;
            auto inner = sum(depth + 1);
            if (!inner) return inner;
            if (!accept(')')) return fail(N_("expected ')' at {position}"));
            return inner;
        }
        if (is_digit(c) || c == '.') return number();
        if (is_name_start(c)) return name(depth);
        return fail(N_("unexpected '{character}' at {position}"), {{"character", std::string(1, c)}});
    }

    // Digits, an optional fraction and exponent, read through the JSON
    // parser: it is locale-independent, unlike strtod.
    Result<double> number() {
        const std::size_t begin = pos_;
        while (pos_ < text_.size() && is_digit(text_[pos_])) ++pos_;
        std::string digits = text_.substr(begin, pos_ - begin);
        if (pos_ < text_.size() && text_[pos_] == '.') {
            ++pos_;
            const std::size_t fraction = pos_;
            while (pos_ < text_.size() && is_digit(text_[pos_])) ++pos_;
            if (digits.empty() && pos_ == fraction) return fail(N_("expected a digit at {position}"));
            digits = (digits.empty() ? "0" : digits) + "." +
                     (pos_ == fraction ? "0" : text_.substr(fraction, pos_ - fraction));
        }
        if (pos_ < text_.size() && (text_[pos_] == 'e' || text_[pos_] == 'E')) {
            std::size_t e = pos_ + 1;
            if (e < text_.size() && (text_[e] == '+' || text_[e] == '-')) ++e;
            if (e < text_.size() && is_digit(text_[e])) {
                const std::size_t exponent = pos_;
                pos_ = e;
                while (pos_ < text_.size() && is_digit(text_[pos_])) ++pos_;
                digits += text_.substr(exponent, pos_ - exponent);
            }
        }
        // JSON has no leading zeros: "007" is 7.
        std::size_t zeros = 0;
        while (zeros + 1 < digits.size() && digits[zeros] == '0' && is_digit(digits[zeros + 1])) ++zeros;
        const auto value = nlohmann::json::parse(digits.substr(zeros), nullptr, false);
        if (!value.is_number()) return fail(N_("malformed number at {position}"));
        return value.get<double>();
    }

    Result<double> name(int depth) {
        const std::size_t begin = pos_;
        while (pos_ < text_.size() && is_name_char(text_[pos_])) ++pos_;
        const std::string id = text_.substr(begin, pos_ - begin);
        skip_space();
        if (pos_ < text_.size() && text_[pos_] == '(') return call(id, begin, depth);
        if (id == "pi") return kPi;
        for (const auto& variable : variables_)
            if (variable.first == id) return variable.second;
        pos_ = begin;
        return fail(N_("unknown variable \"{name}\" at {position}"), {{"name", id}});
    }

    Result<double> call(const std::string& function, std::size_t begin, int depth) {
        struct Function {
            const char* name;
            std::size_t min_args, max_args;
        };
        static const Function functions[] = {{"sqrt", 1, 1},  {"abs", 1, 1},   {"min", 2, 16},  {"max", 2, 16},
                                             {"sin", 1, 1},   {"cos", 1, 1},   {"tan", 1, 1},   {"atan2", 2, 2},
                                             {"floor", 1, 1}, {"round", 1, 1}};
        const Function* f = nullptr;
        for (const auto& candidate : functions)
            if (function == candidate.name) f = &candidate;
        if (!f) {
            pos_ = begin;
            return fail(N_("unknown function \"{name}\" at {position}"), {{"name", function}});
        }
        ++pos_;  // '('
        std::vector<double> args;
        do {
            auto arg = sum(depth + 1);
            if (!arg) return arg;
            args.push_back(arg.value());
        } while (accept(','));
        if (!accept(')')) return fail(N_("expected ')' at {position}"));
        if (args.size() < f->min_args || args.size() > f->max_args) {
            pos_ = begin;  // the message points at the function's name
            MessageArgs values = {{"name", function}, {"min", std::to_string(f->min_args)},
                                  {"max", std::to_string(f->max_args)}, {"count", std::to_string(args.size())}};
            if (f->max_args == 1) return fail(N_("{name} takes 1 argument, got {count} at {position}"), std::move(values));
            if (f->min_args == f->max_args)
                return fail(N_("{name} takes {max} arguments, got {count} at {position}"), std::move(values));
            return fail(N_("{name} takes {min} to {max} arguments, got {count} at {position}"), std::move(values));
        }
        return apply(function, args);
    }

    // A whole exponent by repeated squaring, the same bits in every build;
    // others through pow, which glibc and emscripten's musl share (the
    // correctly rounded pow of ARM's optimized routines).
    static double power(double base, double exponent) {
        if (exponent != std::floor(exponent) || std::fabs(exponent) > 1024.0) return std::pow(base, exponent);
        double result = 1.0, square = base;
        for (auto n = static_cast<long long>(std::fabs(exponent)); n > 0; n /= 2) {
            if (n % 2) result *= square;
            square *= square;
        }
        return exponent < 0.0 ? 1.0 / result : result;
    }

    static double apply(const std::string& f, const std::vector<double>& a) {
        if (f == "sqrt") return std::sqrt(a[0]);
        if (f == "abs") return std::fabs(a[0]);
        if (f == "sin") return portable::sin(a[0]);
        if (f == "cos") return portable::cos(a[0]);
        if (f == "tan") return portable::tan(a[0]);
        if (f == "atan2") return portable::atan2(a[0], a[1]);
        if (f == "floor") return std::floor(a[0]);
        if (f == "round") return std::round(a[0]);
        double best = a[0];
        for (const double v : a) best = f == "min" ? std::min(best, v) : std::max(best, v);
        return best;
    }
};

}  // namespace

Result<double> evaluate_expression(const std::string& text, const Variables& variables) {
    if (text.size() > limits::kMaxExpressionLength)
        return make_error(ErrorCode::out_of_range, "",
                          N_("the expression is {count} characters long, more than the limit of {limit}"),
                          {{"count", std::to_string(text.size())}, {"limit", std::to_string(limits::kMaxExpressionLength)}});
    auto value = Parser(text, variables).parse();
    if (!value) return value;
    if (!std::isfinite(value.value()))
        return make_error(ErrorCode::not_finite, N_("the expression's value is not finite"));
    return value;
}

}  // namespace splinelab::exercise
