// Reading a check's fields (private to core/exercise): typed, bounded, and
// every error names the field, as the state readers do; the comparison that
// most checks share; and numbers in words for the results.
#pragma once

#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "checks.hpp"
#include "exercise_errors.hpp"
#include "i18n/translate.hpp"
#include "math/number_text.hpp"
#include "state/json_fields.hpp"

namespace splinelab::exercise::checks {

using state::Json;

// The bound of a number a check compares: the state format's coordinates
// and parameters stay within 1e6, so a thousand times that is no limit to
// what a scene can measure and still refuses a typo of 1e300.
inline constexpr double kMaxCheckNumber = 1e9;

// Only `fields` (and "check" or "measure") may appear.
Result<void> allow_fields(const Json& c, const std::vector<std::string>& fields);

Result<double> required_number(const Json& c, const char* field, double lo = -kMaxCheckNumber,
                               double hi = kMaxCheckNumber);
Result<double> optional_number(const Json& c, const char* field, double fallback, double lo = -kMaxCheckNumber,
                               double hi = kMaxCheckNumber);
// A whole number from 1, as joints and segments are numbered.
Result<int> required_index(const Json& c, const char* field, int lo, int hi);
// [x, y] or [x, y, z] with `dims` entries.
Result<glm::dvec3> required_vector(const Json& c, const char* field, int dims);
Result<std::string> optional_string(const Json& c, const char* field, const std::string& fallback,
                                    const std::vector<std::string>& choices);

// One of "equals" (with "tolerance"), "at_least", "at_most".
struct Comparison {
    enum class Kind { equals, at_least, at_most };
    Kind kind = Kind::equals;
    double value = 0.0;
    double tolerance = 0.0;
    bool holds(double measured) const;
};
// `tolerance` is the default for "equals"; a negative one makes it required.
Result<Comparison> read_comparison(const Json& c, double tolerance);
inline const std::vector<std::string> kComparisonFields = {"equals", "at_least", "at_most", "tolerance"};

// Numbers as the panel shows them (decimal_text: a decimal point, U+2212
// for minus, no "−0"), with at most `decimals` decimals, trailing zeros dropped: "0.31", "2", "−1.5".
std::string short_number(double v, int decimals = 3);
std::string degrees_text(double degrees);  // "12.0°"
std::string point_text(const glm::dvec3& p, int dims);  // "(1, −2)"
// "at least 3", "at most 0.5", "6 (tolerance 0.1)", in the active locale
std::string comparison_text(const Comparison& c);

// The common result of a compared number: "The degree is 2. The goal needs
// at least 3." or "The degree is 3, as the goal needs (at least 3)."
// `subject` is a noun phrase in the active locale ("The degree").
CheckResult compared(const std::string& subject, double measured, const std::string& measured_text,
                     const Comparison& c);

// The demo a check does not fit: "\"knots\" checks a bspline or nurbs scene, not hermite".
// `demos` is English marked N_ ("a curve scene").
Error wrong_demo(const std::string& kind, const char* demos, const std::string& demo);

// A sentence for the student: the template (marked N_, so xgettext finds it)
// in the active locale, filled.
inline std::string say(const char* text_template, std::initializer_list<i18n::Arg> args) {
    return i18n::format(i18n::tr(text_template), args);
}

}  // namespace splinelab::exercise::checks
