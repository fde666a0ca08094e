#include "check_fields.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>


namespace splinelab::exercise::checks {
namespace {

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
    if (!c.contains(field)) return make_error(ErrorCode::invalid, field, N_("missing field \"{field}\""), {{"field", field}});
    return state::read_number(c, field, 0.0, lo, hi);
}

Result<double> optional_number(const Json& c, const char* field, double fallback, double lo, double hi) {
    return state::read_number(c, field, fallback, lo, hi);
}

Result<int> required_index(const Json& c, const char* field, int lo, int hi) {
    if (!c.contains(field)) return make_error(ErrorCode::invalid, field, N_("missing field \"{field}\""), {{"field", field}});
    return state::read_int(c, field, lo, lo, hi);
}

Result<glm::dvec3> required_vector(const Json& c, const char* field, int dims) {
    if (!c.contains(field)) return make_error(ErrorCode::invalid, field, N_("missing field \"{field}\""), {{"field", field}});
    const Json& v = c[field];
    const std::string shape = dims == 3 ? "[x, y, z]" : "[x, y]";
    if (!v.is_array() || v.size() != std::size_t(dims))
        return make_error(ErrorCode::wrong_type, field, N_("\"{field}\" must be {shape}, got {value}"),
                          {{"field", field}, {"shape", shape}, {"value", state::describe(v)}});
    glm::dvec3 out(0.0);
    for (int i = 0; i < dims; ++i) {
        const Json& x = v[std::size_t(i)];
        if (!x.is_number() || !std::isfinite(x.get<double>()) || std::abs(x.get<double>()) > kMaxCheckNumber)
            return make_error(ErrorCode::wrong_type, std::string(field) + "[" + std::to_string(i) + "]",
                              N_("\"{field}\"[{index}] must be a finite number, got {value}"),
                              {{"field", field}, {"index", std::to_string(i)}, {"value", state::describe(x)}});
        out[i] = x.get<double>();
    }
    return out;
}

Result<std::string> optional_string(const Json& c, const char* field, const std::string& fallback,
                                    const std::vector<std::string>& choices) {
    if (!c.contains(field)) return fallback;
    const Json& v = c[field];
    std::string list;
    for (const auto& s : choices) list += (list.empty() ? "\"" : ", \"") + s + "\"";
    if (v.is_string() && std::find(choices.begin(), choices.end(), v.get<std::string>()) != choices.end())
        return v.get<std::string>();
    return make_error(ErrorCode::out_of_range, field, N_("\"{field}\" must be one of {choices}, got {value}"),
                      {{"field", field}, {"choices", list}, {"value", state::describe(v)}});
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
        return make_error(ErrorCode::invalid, N_("the check needs exactly one of \"equals\", \"at_least\" or \"at_most\""),
                          given == 0 ? "equals" : "at_least");
    if (out.kind == Comparison::Kind::equals) {
        if (tolerance < 0.0 && !c.contains("tolerance"))
            return make_error(ErrorCode::invalid, N_("\"equals\" needs a \"tolerance\" here"), "tolerance");
        auto t = optional_number(c, "tolerance", std::max(tolerance, 0.0), 0.0);
        if (!t) return t.failure();
        out.tolerance = t.value();
    } else if (c.contains("tolerance")) {
        return make_error(ErrorCode::invalid, N_("\"tolerance\" goes with \"equals\", not with a bound"), "tolerance");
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
        // TRANSLATORS: what a goal needs of a measured number, put in "The goal needs {needed}."
        case Comparison::Kind::at_least: return say(N_("at least {value}"), {{"value", short_number(c.value)}});
        // TRANSLATORS: what a goal needs of a measured number, put in "The goal needs {needed}."
        case Comparison::Kind::at_most: return say(N_("at most {value}"), {{"value", short_number(c.value)}});
        case Comparison::Kind::equals: break;
    }
    if (c.tolerance > 0.0)
        // TRANSLATORS: what a goal needs: a value and how far from it a measurement may be.
        return say(N_("{value} (tolerance {tolerance})"),
                   {{"value", short_number(c.value)}, {"tolerance", short_number(c.tolerance, 6)}});
    return short_number(c.value);
}

CheckResult compared(const std::string& subject, double measured, const std::string& measured_text,
                     const Comparison& c) {
    CheckResult r;
    r.pass = c.holds(measured);
    r.measured = measured;
    r.measured_text = measured_text;
    const bool bound = c.kind != Comparison::Kind::equals || c.tolerance > 0.0;
    // TRANSLATORS: {subject} is what was measured ("The degree", "The curve's length"),
    // {measured} its value, {needed} what the goal asks ("at least 3").
    r.feedback = !r.pass ? say(N_("{subject} is {measured}. The goal needs {needed}."),
                               {{"subject", subject}, {"measured", measured_text}, {"needed", comparison_text(c)}})
                 : bound ? say(N_("{subject} is {measured}, as the goal needs ({needed})."),
                               {{"subject", subject}, {"measured", measured_text}, {"needed", comparison_text(c)}})
                         : say(N_("{subject} is {measured}, as the goal needs."),
                               {{"subject", subject}, {"measured", measured_text}});
    return r;
}

Error wrong_demo(const std::string& kind, const char* demos, const std::string& demo) {
    // TRANSLATORS: {kind} is a check's name, {scenes} the scenes it fits ("a curve scene"), {demo} a demo's id.
    return compose_error(ErrorCode::invalid, "check", N_("\"{kind}\" checks {scenes}, not {demo}"),
                         {{"kind", kind}, {"demo", demo}}, {text_arg("scenes", demos)});
}

}  // namespace splinelab::exercise::checks
