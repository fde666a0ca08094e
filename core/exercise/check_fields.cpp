#include "check_fields.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>


namespace splinelab::exercise::checks {
namespace {

std::string quoted(const std::string& field) { return "\"" + field + "\""; }

// Rounding of what was measured must not fail a goal set exactly at the
// boundary ("at least 0.9" of an area measured 0.8999999999999999).
double slack(double value) { return 1e-12 * std::max(1.0, std::abs(value)); }

}  // namespace

Result<void> allow_fields(const Json& c, const std::vector<std::string>& fields) {
    std::vector<std::string> known = fields;
    known.emplace_back("check");
    known.emplace_back("measure");
    if (auto ok = state::check_known_fields(c, known); !ok) return ok.failure();
    return {};
}

Result<double> required_number(const Json& c, const char* field, double lo, double hi) {
    if (!c.contains(field)) return make_error(ErrorCode::invalid, "missing field " + quoted(field), field);
    return state::read_number(c, field, 0.0, lo, hi);
}

Result<double> optional_number(const Json& c, const char* field, double fallback, double lo, double hi) {
    return state::read_number(c, field, fallback, lo, hi);
}

Result<int> required_index(const Json& c, const char* field, int lo, int hi) {
    if (!c.contains(field)) return make_error(ErrorCode::invalid, "missing field " + quoted(field), field);
    return state::read_int(c, field, lo, lo, hi);
}

Result<glm::dvec3> required_vector(const Json& c, const char* field, int dims) {
    if (!c.contains(field)) return make_error(ErrorCode::invalid, "missing field " + quoted(field), field);
    const Json& v = c[field];
    const std::string shape = dims == 3 ? "[x, y, z]" : "[x, y]";
    if (!v.is_array() || v.size() != std::size_t(dims))
        return make_error(ErrorCode::wrong_type, quoted(field) + " must be " + shape + ", got " + state::describe(v),
                          field);
    glm::dvec3 out(0.0);
    for (int i = 0; i < dims; ++i) {
        const Json& x = v[std::size_t(i)];
        if (!x.is_number() || !std::isfinite(x.get<double>()) || std::abs(x.get<double>()) > kMaxCheckNumber)
            return make_error(ErrorCode::wrong_type,
                              quoted(field) + "[" + std::to_string(i) + "] must be a finite number, got " +
                                  state::describe(x),
                              std::string(field) + "[" + std::to_string(i) + "]");
        out[i] = x.get<double>();
    }
    return out;
}

Result<std::string> optional_string(const Json& c, const char* field, const std::string& fallback,
                                    const std::vector<std::string>& choices) {
    if (!c.contains(field)) return fallback;
    const Json& v = c[field];
    std::string list;
    for (const auto& s : choices) list += (list.empty() ? "" : ", ") + quoted(s);
    if (v.is_string() && std::find(choices.begin(), choices.end(), v.get<std::string>()) != choices.end())
        return v.get<std::string>();
    return make_error(ErrorCode::out_of_range, quoted(field) + " must be one of " + list + ", got " + state::describe(v),
                      field);
}

bool Comparison::holds(double measured) const {
    if (!std::isfinite(measured)) return false;
    switch (kind) {
        case Kind::equals: return std::abs(measured - value) <= tolerance + slack(value);
        case Kind::at_least: return measured >= value - slack(value);
        case Kind::at_most: return measured <= value + slack(value);
    }
    return false;
}

Result<Comparison> read_comparison(const Json& c, double tolerance) {
    int given = 0;
    Comparison out;
    const std::pair<const char*, Comparison::Kind> kinds[] = {{"equals", Comparison::Kind::equals},
                                                              {"at_least", Comparison::Kind::at_least},
                                                              {"at_most", Comparison::Kind::at_most}};
    for (const auto& [name, kind] : kinds) {
        if (!c.contains(name)) continue;
        ++given;
        auto value = required_number(c, name);
        if (!value) return value.failure();
        out.kind = kind;
        out.value = value.value();
    }
    if (given != 1)
        return make_error(ErrorCode::invalid, "the check needs exactly one of \"equals\", \"at_least\" or \"at_most\"",
                          given == 0 ? "equals" : "at_least");
    if (out.kind == Comparison::Kind::equals) {
        if (tolerance < 0.0 && !c.contains("tolerance"))
            return make_error(ErrorCode::invalid, "\"equals\" needs a \"tolerance\" here", "tolerance");
        auto t = optional_number(c, "tolerance", std::max(tolerance, 0.0), 0.0);
        if (!t) return t.failure();
        out.tolerance = t.value();
    } else if (c.contains("tolerance")) {
        return make_error(ErrorCode::invalid, "\"tolerance\" goes with \"equals\", not with a bound", "tolerance");
    }
    return out;
}

std::string short_number(double v, int decimals) {
    std::string s = decimal_text(v, decimals);
    if (s.find('.') == std::string::npos) return s;
    while (s.back() == '0') s.pop_back();
    if (s.back() == '.') s.pop_back();
    return s;
}

std::string degrees_text(double degrees) { return decimal_text(degrees, 1) + "\u00b0"; }

std::string point_text(const glm::dvec3& p, int dims) {
    std::string s = "(" + short_number(p.x) + ", " + short_number(p.y);
    if (dims == 3) s += ", " + short_number(p.z);
    return s + ")";
}

std::string comparison_text(const Comparison& c) {
    switch (c.kind) {
        case Comparison::Kind::at_least: return "at least " + short_number(c.value);
        case Comparison::Kind::at_most: return "at most " + short_number(c.value);
        case Comparison::Kind::equals: break;
    }
    if (c.tolerance > 0.0) return short_number(c.value) + " (tolerance " + short_number(c.tolerance, 6) + ")";
    return short_number(c.value);
}

CheckResult compared(const std::string& subject, double measured, const std::string& measured_text,
                     const Comparison& c) {
    CheckResult r;
    r.pass = c.holds(measured);
    r.measured = measured;
    r.measured_text = measured_text;
    const bool bound = c.kind != Comparison::Kind::equals || c.tolerance > 0.0;
    r.feedback = !r.pass ? subject + " is " + measured_text + ". The goal needs " + comparison_text(c) + "."
                 : bound ? subject + " is " + measured_text + ", as the goal needs (" + comparison_text(c) + ")."
                         : subject + " is " + measured_text + ", as the goal needs.";
    return r;
}

Error wrong_demo(const std::string& kind, const std::string& demos, const std::string& demo) {
    return make_error(ErrorCode::invalid, quoted(kind) + " checks " + demos + ", not " + demo, "check");
}

}  // namespace splinelab::exercise::checks
