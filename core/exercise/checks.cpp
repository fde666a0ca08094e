// The vocabulary's table: each kind, the fields it takes, and the function
// that measures it (check_kinds.hpp). A kind that compares one number takes
// the shared comparison ("equals", "at_least", "at_most").
#include "checks.hpp"

#include "check_kinds.hpp"

namespace splinelab::exercise {
namespace {

using namespace checks;

const std::vector<std::string> kCurve = {"family"};

struct CheckKind {
    const char* kind;
    std::vector<std::string> fields;
    Check check = nullptr;        // a check of its own
    Quantity quantity = nullptr;  // or a number compared
    const char* subject = "";     // "The degree": the number in words
    int decimals = 0;             // of the number in words
    double tolerance = 0.0;       // of "equals" when none is given; negative: required
};

std::vector<std::string> with(std::vector<std::string> a, const std::vector<std::string>& b) {
    a.insert(a.end(), b.begin(), b.end());
    return a;
}

const std::vector<CheckKind>& kinds() {
    static const std::vector<CheckKind> table = {
        {"point_at", with({"u", "target", "tolerance"}, kCurve), point_at},
        {"passes_through", with({"target", "tolerance"}, kCurve), passes_through},
        {"tangent", with({"u", "joint", "side", "direction", "angle_tolerance", "length", "equals", "at_least", "at_most",
                          "tolerance"}, kCurve),
         tangent},
        {"continuity", with({"joint", "at_least", "exactly", "not", "tolerance", "angle_tolerance"}, kCurve), continuity},
        {"degree", kCurve, nullptr, degree_of, "The degree"},
        {"point_count", {}, nullptr, point_count_of, "The number of points"},
        {"segment_count", kCurve, nullptr, segment_count_of, "The number of segments"},
        {"knots", {"property", "knot", "equals", "at_least", "at_most", "tolerance"}, knots},
        {"no_self_loop", with({"segment"}, kCurve), no_self_loop},
        {"inside", with({"min", "max"}, kCurve), inside},
        {"arc_length", kCurve, nullptr, arc_length_of, "The curve's length", 4, -1.0},
        {"on_circle", with({"center", "radius", "tolerance"}, kCurve), on_circle},
        {"value", {"field"}, nullptr, field_value_of, "", 4, 1e-9},
        {"speed_variation", {"tolerance"}, speed_variation},
        {"camera_up", {"max_step"}, camera_up},
        {"ik_reached", {"tolerance"}, ik_reached},
        {"area_kept", {"share", "time"}, area_kept},
        {"blend_weight", {"target", "time"}, nullptr, blend_weight_of, "", 3, -1.0},
        {"surface_point", {"u", "v", "target", "tolerance"}, surface_point},
        {"surface_normal", {"u", "v", "direction", "angle_tolerance"}, surface_normal},
        {"walk_error", {}, nullptr, walk_error_of, "The distance from the walk's last point to C(1)", 6, -1.0},
    };
    return table;
}

struct MeasureKind {
    const char* kind;
    std::vector<std::string> fields;
    Measure measure = nullptr;
    Quantity quantity = nullptr;
};

const std::vector<MeasureKind>& measures() {
    static const std::vector<MeasureKind> table = {
        {"point", with({"u", "component"}, kCurve), measure_point},
        {"tangent", with({"u", "joint", "side", "component"}, kCurve), measure_tangent},
        {"joint_class", with({"joint", "tolerance", "angle_tolerance"}, kCurve), measure_joint_class},
        {"active_points", {"u"}, measure_active_points},
        {"degree", kCurve, nullptr, degree_of},
        {"point_count", {}, nullptr, point_count_of},
        {"segment_count", kCurve, nullptr, segment_count_of},
        {"arc_length", kCurve, nullptr, arc_length_of},
        {"knot_multiplicity", {"knot"}, nullptr, knot_multiplicity_of},
        {"value", {"field"}, nullptr, field_value_of},
        {"blend_weight", {"target", "time"}, nullptr, blend_weight_of},
    };
    return table;
}

Result<std::string> kind_of(const Json& c, const char* key) {
    if (!c.is_object()) return make_error(ErrorCode::wrong_type, "a check must be a JSON object", key);
    if (!c.contains(key) || !c[key].is_string())
        return make_error(ErrorCode::wrong_type, "missing string field \"" + std::string(key) + "\"", key);
    return c[key].get<std::string>();
}

std::string list_of(const std::vector<std::string>& names) {
    std::string s;
    for (const auto& n : names) s += (s.empty() ? "" : ", ") + n;
    return s;
}

// The subject of a "value" or "blend_weight" comparison, from its fields.
template <class Table>
std::vector<std::string> names_of(const Table& table) {
    std::vector<std::string> out;
    for (const auto& row : table) out.emplace_back(row.kind);
    return out;
}

// Called once the quantity was measured, so the fields are known to be good.
std::string subject_of(const CheckKind& k, const Json& c, const SceneParts& parts) {
    if (std::string(k.kind) == "value") return "The scene's " + c["field"].get<std::string>();
    if (std::string(k.kind) == "blend_weight") {
        const Json& t = c["target"];
        const std::string name = t.is_string() ? t.get<std::string>() : parts.blend->scene.targets[t.get<std::size_t>()].name;
        return "The weight of \"" + name + "\" at " + short_number(c["time"].get<double>()) + " s";
    }
    return k.subject;
}

}  // namespace

Result<CheckResult> run_check(const Json& check, const SceneModel& scene) {
    SPLINELAB_TRY(kind, kind_of(check, "check"));
    for (const CheckKind& k : kinds()) {
        if (kind != k.kind) continue;
        if (auto ok = allow_fields(check, k.quantity ? with(k.fields, kComparisonFields) : k.fields); !ok)
            return ok.failure();
        if (k.check) return k.check(check, scene.parts());
        SPLINELAB_TRY(comparison, read_comparison(check, k.tolerance));
        SPLINELAB_TRY(value, k.quantity(check, scene.parts()));
        const std::string text = k.decimals == 0 ? short_number(value, 0) : short_number(value, k.decimals);
        return compared(subject_of(k, check, scene.parts()), value, text, comparison);
    }
    return make_error(ErrorCode::out_of_range, "unknown check \"" + kind + "\"; the checks are " + list_of(check_kinds()),
                      "check");
}

Result<state::Json> run_measure(const Json& measure, const SceneModel& scene) {
    SPLINELAB_TRY(kind, kind_of(measure, "measure"));
    for (const MeasureKind& m : measures()) {
        if (kind != m.kind) continue;
        if (auto ok = allow_fields(measure, m.fields); !ok) return ok.failure();
        if (m.measure) return m.measure(measure, scene.parts());
        SPLINELAB_TRY(value, m.quantity(measure, scene.parts()));
        return Json(value);
    }
    return make_error(ErrorCode::out_of_range,
                      "unknown measure \"" + kind + "\"; the measures are " + list_of(measure_kinds()), "measure");
}

const std::vector<std::string>& check_kinds() {
    static const std::vector<std::string> names = names_of(kinds());
    return names;
}

const std::vector<std::string>& measure_kinds() {
    static const std::vector<std::string> names = names_of(measures());
    return names;
}

}  // namespace splinelab::exercise
