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
    if (c.contains("at_least")) return "at least " + field_text(c, "at_least");
    if (c.contains("at_most")) return "at most " + field_text(c, "at_most");
    if (c.contains("equals")) return field_text(c, "equals");
    return "";
}

std::string place(const state::Json& c) {
    if (c.contains("joint")) return "at joint " + field_text(c, "joint");
    return "at u = " + field_text(c, "u");
}

}  // namespace

std::string default_label(const state::Json& c) {
    if (!c.is_object() || !c.contains("check") || !c["check"].is_string()) return "Check";
    const std::string kind = c["check"].get<std::string>();
    if (kind == "point_at") return "C(" + field_text(c, "u") + ") = " + field_text(c, "target");
    if (kind == "passes_through") return "The curve passes through " + field_text(c, "target");
    if (kind == "tangent") {
        if (c.contains("direction")) return "The tangent " + place(c) + " points along " + field_text(c, "direction");
        if (c.contains("length")) return "The tangent's length " + place(c) + " is " + comparison_words(c);
        return "The tangent " + place(c) + " is " + field_text(c, "equals");
    }
    if (kind == "continuity") {
        const std::string joint = c.contains("joint") && c["joint"].is_string() ? "Every joint" : "Joint " + field_text(c, "joint");
        for (const char* how : {"at_least", "exactly", "not"})
            if (c.contains(how)) {
                const std::string words = std::string(how) == "at_least" ? "at least" : how;
                return joint + " is " + words + " " + field_text(c, how);
            }
        return joint + "'s continuity";
    }
    if (kind == "degree") return "The degree is " + comparison_words(c);
    if (kind == "point_count") return "The number of points is " + comparison_words(c);
    if (kind == "segment_count") return "The number of segments is " + comparison_words(c);
    if (kind == "knots") {
        const std::string property = c.contains("property") ? field_text(c, "property") : "";
        if (property == "multiplicity")
            return "The knot " + field_text(c, "knot") + " has multiplicity " + comparison_words(c);
        return "The knot vector is " + property;
    }
    if (kind == "no_self_loop") return c.contains("segment") ? "Segment " + field_text(c, "segment") + " has no loop"
                                                             : "No segment loops over itself";
    if (kind == "inside") return "The curve stays inside " + field_text(c, "min") + " to " + field_text(c, "max");
    if (kind == "arc_length") return "The curve's length is " + comparison_words(c);
    if (kind == "on_circle")
        return "The curve lies on the circle of radius " + field_text(c, "radius") + " around " + field_text(c, "center");
    if (kind == "value") return field_text(c, "field") + " is " + comparison_words(c);
    if (kind == "speed_variation") return "The speed is nearly constant";
    if (kind == "camera_up") return "The camera's up vector never flips";
    if (kind == "ik_reached") return "The chain reaches the goal within its limits";
    if (kind == "area_kept") return "The strip keeps at least " + field_text(c, "share") + " of its area";
    if (kind == "blend_weight")
        return "The weight of " + field_text(c, "target") + " at " + field_text(c, "time") + " s is " + comparison_words(c);
    if (kind == "surface_point") return "S(" + field_text(c, "u") + ", " + field_text(c, "v") + ") = " + field_text(c, "target");
    if (kind == "surface_normal")
        return "The normal at (" + field_text(c, "u") + ", " + field_text(c, "v") + ") points along " + field_text(c, "direction");
    if (kind == "walk_error") return "The walk ends within " + comparison_words(c) + " of C(1)";
    return kind;
}

}  // namespace splinelab::exercise
