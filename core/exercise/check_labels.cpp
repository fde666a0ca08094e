// A goal's label when the exercise gives none: the check in a few words,
// made from its fields as written ("= expressions" stay as written).
#include <string>

#include "check_fields.hpp"
#include "checks.hpp"

namespace splinelab::exercise {
namespace {

std::string value_text(const state::Json& v) {
    if (v.is_number()) return checks::short_number(v.get<double>());
    if (v.is_string()) {
        const std::string s = v.get<std::string>();
        // An expression is shown as written, without its "=".
        const std::size_t start = s.find_first_not_of("= ");
        return !s.empty() && s[0] == '=' && start != std::string::npos ? s.substr(start) : s;
    }
    if (v.is_array()) {
        std::string out;
        for (const auto& x : v) out += (out.empty() ? "" : ", ") + value_text(x);
        return "(" + out + ")";
    }
    return state::describe(v);
}

std::string field_text(const state::Json& c, const char* field) { return c.contains(field) ? value_text(c[field]) : "?"; }

std::string comparison_words(const state::Json& c) {
    // TRANSLATORS: what a goal needs of a number, put in a label such as "The degree is {needed}".
    if (c.contains("at_least")) return checks::say(N_("at least {value}"), {{"value", field_text(c, "at_least")}});
    if (c.contains("at_most")) return checks::say(N_("at most {value}"), {{"value", field_text(c, "at_most")}});
    if (c.contains("equals")) return field_text(c, "equals");
    return "";
}

std::string place(const state::Json& c) {
    // TRANSLATORS: where a tangent is taken, put in "The tangent {where} is (1, 2)."
    if (c.contains("joint")) return checks::say(N_("at joint {joint}"), {{"joint", field_text(c, "joint")}});
    return checks::say(N_("at u = {u}"), {{"u", field_text(c, "u")}});
}

std::string requirement_words(const std::string& how, const std::string& cls) {
    // TRANSLATORS: a continuity goal's requirement; {class} is "C0", "G1", "C1", "G2" or "C2".
    if (how == "at_least") return checks::say(N_("at least {class}"), {{"class", cls}});
    if (how == "exactly") return checks::say(N_("exactly {class}"), {{"class", cls}});
    return checks::say(N_("not {class}"), {{"class", cls}});
}

}  // namespace

// The labels are goals' names in the panel and the report: each one whole
// template, so a translation orders the values as its language does.
std::string default_label(const state::Json& c) {
    using checks::say;
    if (!c.is_object() || !c.contains("check") || !c["check"].is_string()) return i18n::trc("goal", "Check");
    const std::string kind = c["check"].get<std::string>();
    const auto f = [&c](const char* field) { return field_text(c, field); };
    if (kind == "point_at") return "C(" + f("u") + ") = " + f("target");
    if (kind == "passes_through") return say(N_("The curve passes through {target}"), {{"target", f("target")}});
    if (kind == "tangent") {
        if (c.contains("direction"))
            // TRANSLATORS: {where} is "at u = 0.5" or "at joint 1".
            return say(N_("The tangent {where} points along {direction}"), {{"where", place(c)}, {"direction", f("direction")}});
        if (c.contains("length"))
            return say(N_("The tangent's length {where} is {needed}"), {{"where", place(c)}, {"needed", comparison_words(c)}});
        return say(N_("The tangent {where} is {vector}"), {{"where", place(c)}, {"vector", f("equals")}});
    }
    if (kind == "continuity") {
        const bool every = c.contains("joint") && c["joint"].is_string();
        for (const char* how : {"at_least", "exactly", "not"})
            if (c.contains(how)) {
                const std::string needed = requirement_words(how, f(how));
                // TRANSLATORS: {needed} is "at least G1", "exactly C1" or "not C2".
                return every ? say(N_("Every joint is {needed}"), {{"needed", needed}})
                             : say(N_("Joint {joint} is {needed}"), {{"joint", f("joint")}, {"needed", needed}});
            }
        return every ? std::string(i18n::tr("Every joint's continuity"))
                     : say(N_("Joint {joint}'s continuity"), {{"joint", f("joint")}});
    }
    // TRANSLATORS: {needed} is a number, "at least 3" or "at most 3".
    if (kind == "degree") return say(N_("The degree is {needed}"), {{"needed", comparison_words(c)}});
    if (kind == "point_count") return say(N_("The number of points is {needed}"), {{"needed", comparison_words(c)}});
    if (kind == "segment_count") return say(N_("The number of segments is {needed}"), {{"needed", comparison_words(c)}});
    if (kind == "knots") {
        const std::string property = c.contains("property") ? f("property") : "";
        if (property == "multiplicity")
            return say(N_("The knot {knot} has multiplicity {needed}"), {{"knot", f("knot")}, {"needed", comparison_words(c)}});
        if (property == "clamped") return i18n::tr("The knot vector is clamped");
        if (property == "uniform") return i18n::tr("The knot vector is uniform");
        return say(N_("The knot vector is {property}"), {{"property", property}});
    }
    if (kind == "no_self_loop")
        return c.contains("segment") ? say(N_("Segment {segment} has no loop"), {{"segment", f("segment")}})
                                     : std::string(i18n::tr("No segment loops over itself"));
    if (kind == "inside") return say(N_("The curve stays inside {min} to {max}"), {{"min", f("min")}, {"max", f("max")}});
    if (kind == "arc_length") return say(N_("The curve's length is {needed}"), {{"needed", comparison_words(c)}});
    if (kind == "on_circle")
        return say(N_("The curve lies on the circle of radius {radius} around {center}"),
                   {{"radius", f("radius")}, {"center", f("center")}});
    // TRANSLATORS: {field} is a path into the scene's document ("tension", "points[1][0]").
    if (kind == "value") return say(N_("{field} is {needed}"), {{"field", f("field")}, {"needed", comparison_words(c)}});
    if (kind == "speed_variation") return i18n::tr("The speed is nearly constant");
    if (kind == "camera_up") return i18n::tr("The camera's up vector never flips");
    if (kind == "ik_reached") return i18n::tr("The chain reaches the goal within its limits");
    // TRANSLATORS: {share} is a fraction of the area, as written in the exercise (0.9).
    if (kind == "area_kept") return say(N_("The strip keeps at least {share} of its area"), {{"share", f("share")}});
    if (kind == "blend_weight")
        // TRANSLATORS: {target} is a blend shape (a name or an index), {time} seconds.
        return say(N_("The weight of {target} at {time} s is {needed}"),
                   {{"target", f("target")}, {"time", f("time")}, {"needed", comparison_words(c)}});
    if (kind == "surface_point") return "S(" + f("u") + ", " + f("v") + ") = " + f("target");
    if (kind == "surface_normal")
        return say(N_("The normal at ({u}, {v}) points along {direction}"),
                   {{"u", f("u")}, {"v", f("v")}, {"direction", f("direction")}});
    // TRANSLATORS: {needed} is a distance, "0.01" or "at most 0.01".
    if (kind == "walk_error") return say(N_("The walk ends within {needed} of C(1)"), {{"needed", comparison_words(c)}});
    return kind;
}

}  // namespace splinelab::exercise
