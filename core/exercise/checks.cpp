// The vocabulary's table: each kind, the fields it takes and the scenes it
// fits; the function that measures it comes from the scene's support
// (scene_support_table.hpp), so this table names every kind in every build
// and links none of their math. A kind that compares one number takes the
// shared comparison ("equals", "at_least", "at_most").
#include "checks.hpp"

#include <type_traits>

#include "check_kinds.hpp"
#include "exercise_errors.hpp"
#include "scene_support_table.hpp"

namespace splinelab::exercise {
namespace {

using namespace checks;

const std::vector<std::string> kCurve = {"family"};
// The scenes a kind fits, for the error of one that does not ("\"tangent\"
// checks a curve scene, not skinning").
const char* const kCurveScene = N_("a curve scene");
const char* const kKnotScene = N_("a bspline or nurbs scene");

enum class Run { check, quantity };  // a check of its own, or a number compared

struct CheckKind {
    const char* kind;
    std::vector<std::string> fields;
    const char* fits;
    Run run = Run::check;
    const char* subject = "";     // N_("The degree"): the number in words
    int decimals = 0;             // of the number in words
    double tolerance = 0.0;       // of "equals" when none is given; negative: required
};

std::vector<std::string> with(std::vector<std::string> a, const std::vector<std::string>& b) {
    a.insert(a.end(), b.begin(), b.end());
    return a;
}

const std::vector<CheckKind>& kinds() {
    static const std::vector<CheckKind> table = {
        {"point_at", with({"u", "target", "tolerance"}, kCurve), kCurveScene},
        {"passes_through", with({"target", "tolerance"}, kCurve), kCurveScene},
        {"tangent", with({"u", "joint", "side", "direction", "angle_tolerance", "length", "equals", "at_least", "at_most",
                          "tolerance"}, kCurve),
         kCurveScene},
        {"continuity", with({"joint", "at_least", "exactly", "not", "tolerance", "angle_tolerance"}, kCurve), kCurveScene},
        {"degree", kCurve, kCurveScene, Run::quantity, N_("The degree")},
        {"point_count", {}, N_("any scene"), Run::quantity, N_("The number of points")},
        {"segment_count", kCurve, kCurveScene, Run::quantity, N_("The number of segments")},
        {"knots", {"property", "knot", "equals", "at_least", "at_most", "tolerance"}, kKnotScene},
        {"no_self_loop", with({"segment"}, kCurve), kCurveScene},
        {"inside", with({"min", "max"}, kCurve), kCurveScene},
        {"arc_length", kCurve, kCurveScene, Run::quantity, N_("The curve's length"), 4, -1.0},
        {"on_circle", with({"center", "radius", "tolerance"}, kCurve), kCurveScene},
        {"value", {"field"}, N_("any scene"), Run::quantity, "", 4, 1e-9},
        {"speed_variation", {"tolerance"}, N_("an animation scene")},
        {"camera_up", {"max_step"}, N_("a camera-path scene")},
        {"ik_reached", {"tolerance"}, N_("an inverse-kinematics scene")},
        {"area_kept", {"share", "time"}, N_("a skinning scene")},
        {"blend_weight", {"target", "time"}, N_("a blend-shapes scene"), Run::quantity, "", 3, -1.0},
        {"surface_point", {"u", "v", "target", "tolerance"}, N_("a surface scene")},
        {"surface_normal", {"u", "v", "direction", "angle_tolerance"}, N_("a surface scene")},
        {"walk_error", {}, N_("a forward-differencing scene"), Run::quantity,
         N_("The distance from the walk's last point to C(1)"), 6, -1.0},
    };
    return table;
}

struct MeasureKind {
    const char* kind;
    std::vector<std::string> fields;
    const char* fits;
    Run run = Run::check;  // a value of its own, or a number
};

const std::vector<MeasureKind>& measures() {
    static const std::vector<MeasureKind> table = {
        {"point", with({"u", "component"}, kCurve), kCurveScene},
        {"tangent", with({"u", "joint", "side", "component"}, kCurve), kCurveScene},
        {"joint_class", with({"joint", "tolerance", "angle_tolerance"}, kCurve), kCurveScene},
        {"active_points", {"u"}, kKnotScene},
        {"degree", kCurve, kCurveScene, Run::quantity},
        {"point_count", {}, N_("any scene"), Run::quantity},
        {"segment_count", kCurve, kCurveScene, Run::quantity},
        {"arc_length", kCurve, kCurveScene, Run::quantity},
        {"knot_multiplicity", {"knot"}, kKnotScene, Run::quantity},
        {"value", {"field"}, N_("any scene"), Run::quantity},
        {"blend_weight", {"target", "time"}, N_("a blend-shapes scene"), Run::quantity},
    };
    return table;
}

Result<std::string> kind_of(const Json& c, const char* key) {
    if (!c.is_object()) return make_error(ErrorCode::wrong_type, N_("a check must be a JSON object"), key);
    if (!c.contains(key) || !c[key].is_string())
        return make_error(ErrorCode::wrong_type, key, N_("missing string field \"{field}\""), {{"field", key}});
    return c[key].get<std::string>();
}

std::string list_of(const std::vector<std::string>& names) {
    std::string s;
    for (const auto& n : names) s += (s.empty() ? "" : ", ") + n;
    return s;
}

template <class Table>
std::vector<std::string> names_of(const Table& table) {
    std::vector<std::string> out;
    for (const auto& row : table) out.emplace_back(row.kind);
    return out;
}

// The subject of a comparison: its kind's, or for "value" and
// "blend_weight" made from its fields. Called once the quantity was
// measured, so the fields are known to be good.
std::string subject_of(const CheckKind& k, const Json& c, const SceneParts& parts) {
    // TRANSLATORS: the subject of "{subject} is {measured}."; {field} is a field's path ("tension", "points[1][0]").
    if (std::string(k.kind) == "value") return say(N_("The scene's {field}"), {{"field", c["field"].get<std::string>()}});
    if (std::string(k.kind) == "blend_weight") {
        const Json& t = c["target"];
        const std::string name = t.is_string() ? t.get<std::string>() : parts.blend->scene.targets[t.get<std::size_t>()].name;
        // TRANSLATORS: the subject of "{subject} is {measured}."; {name} is a blend shape's name, {time} seconds.
        return say(N_("The weight of \"{name}\" at {time} s"), {{"name", name}, {"time", short_number(c["time"].get<double>())}});
    }
    return i18n::tr(k.subject);
}

// Runs the implementation of `kind` in the scene's support, or says which
// scenes the kind fits. "value" reads the normalized document, which every
// scene has.
template <class F>
auto run_in_support(const std::vector<KindImpl<F>> SceneSupport::*list, const std::string& kind, const char* fits,
                    const Json& c, const SceneModel& scene) -> decltype(F()(c, scene.parts())) {
    F run = find_kind(scene.parts().support->*list, kind);
    if constexpr (std::is_same_v<F, Quantity>) {
        if (kind == "value") run = field_value_of;
    }
    if (!run) return wrong_demo(kind, fits, scene.demo());
    return run(c, scene.parts());
}

}  // namespace

Result<CheckResult> run_check(const Json& check, const SceneModel& scene) {
    SPLINELAB_TRY(kind, kind_of(check, "check"));
    for (const CheckKind& k : kinds()) {
        if (kind != k.kind) continue;
        const bool compares = k.run == Run::quantity;
        if (auto ok = allow_fields(check, compares ? with(k.fields, kComparisonFields) : k.fields); !ok)
            return ok.failure();
        if (!compares) return run_in_support(&SceneSupport::checks, kind, k.fits, check, scene);
        SPLINELAB_TRY(comparison, read_comparison(check, k.tolerance));
        SPLINELAB_TRY(value, run_in_support(&SceneSupport::quantities, kind, k.fits, check, scene));
        const std::string text = k.decimals == 0 ? short_number(value, 0) : short_number(value, k.decimals);
        return compared(subject_of(k, check, scene.parts()), value, text, comparison);
    }
    return make_error(ErrorCode::out_of_range, "check", N_("unknown check \"{kind}\"; the checks are {kinds}"),
                      {{"kind", kind}, {"kinds", list_of(check_kinds())}});
}

Result<state::Json> run_measure(const Json& measure, const SceneModel& scene) {
    SPLINELAB_TRY(kind, kind_of(measure, "measure"));
    for (const MeasureKind& m : measures()) {
        if (kind != m.kind) continue;
        if (auto ok = allow_fields(measure, m.fields); !ok) return ok.failure();
        if (m.run == Run::check) return run_in_support(&SceneSupport::measures, kind, m.fits, measure, scene);
        SPLINELAB_TRY(value, run_in_support(&SceneSupport::quantities, kind, m.fits, measure, scene));
        return Json(value);
    }
    return make_error(ErrorCode::out_of_range, "measure", N_("unknown measure \"{kind}\"; the measures are {kinds}"),
                      {{"kind", kind}, {"kinds", list_of(measure_kinds())}});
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
