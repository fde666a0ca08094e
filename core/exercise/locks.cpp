// The locks (docs/exercise-format.md, "Locks"): a candidate document may
// differ from the baseline only under an editable path or in a field that
// only presents the scene. Both documents are compared as the core's writer
// writes them, so a default written out on one side and left out on the
// other is no change.
#include <algorithm>
#include <optional>

#include "exercise_errors.hpp"
#include "field_path.hpp"
#include "grading.hpp"
#include "scene_model.hpp"
#include "state/curve_scene.hpp"

namespace splinelab::exercise {
namespace {

// Fields that never change the scene a check measures: the envelope, the
// marker and the overlays, a curve page's presentation switches, the
// surface's view, and the clock of the animated scenes.
std::vector<std::string> free_fields(const std::string& demo) {
    std::vector<std::string> fields = {"version", "demo", "t", "overlays", "time"};
    const auto& presentation = state::presentation_fields(demo);
    fields.insert(fields.end(), presentation.begin(), presentation.end());
    if (demo == "surface") fields.insert(fields.end(), {"camera", "mode", "u", "v", "lines"});
    return fields;
}

std::string words(const std::string& field) {
    std::string text = field;
    std::replace(text.begin(), text.end(), '_', ' ');
    return text;
}

// What a refused edit says, in the demo's words: points are named as the
// canvas labels them (P0, P1, ...), settings by their name. {index} is the
// point's number as its label shows it.
Error locked_error(const std::string& demo, const FieldPath& path, bool count, std::string field) {
    const bool curve = state::is_curve_demo(demo) || demo == "compare" || demo == "forward-differencing";
    const auto& i = path.indices;
    const char* text = nullptr;
    MessageArgs args;
    if (!i.empty()) args.push_back({"index", std::to_string(i[0])});
    if (path.field == "points") {
        if (count || i.empty()) {
            text = N_("The number of points is fixed in this exercise.");
        } else if (curve) {
            text = N_("P{index} is fixed in this exercise.");
        } else {
            text = N_("Point {number} is fixed in this exercise.");
            args.push_back({"number", std::to_string(i[0] + 1)});
        }
    } else if (path.field == "net" && i.size() >= 2 && !count) {
        // TRANSLATORS: {row} and {column} are a net point's indices, shown as P{row}{column} (P03).
        text = N_("Net point P{row}{column} is fixed in this exercise.");
        args.push_back({"row", std::to_string(i[0])});
        args.push_back({"column", std::to_string(i[1])});
    } else if (path.field == "weights" && !i.empty() && !count) {
        text = N_("The weight of P{index} is fixed in this exercise.");
    } else if (path.field == "tangents" && !i.empty() && !count) {
        text = N_("The tangent at P{index} is fixed in this exercise.");
    } else if (path.field == "knots") {
        text = N_("The knot vector is fixed in this exercise.");
    } else if (path.field == "closed") {
        text = N_("Whether the curve is closed is fixed in this exercise.");
    } else {
        // TRANSLATORS: {setting} is a field of the scene's document in words ("tension", "key times").
        text = count                      ? N_("The number of entries of {setting} is fixed in this exercise.")
               : path.field.back() == 's' ? N_("The {setting} are fixed in this exercise.")
                                          : N_("The {setting} is fixed in this exercise.");
        args.push_back({"setting", words(path.field)});
    }
    return make_error(ErrorCode::invalid, std::move(field), text, std::move(args));
}

class LockCheck {
public:
    LockCheck(std::string demo, std::vector<FieldPath> editable) : demo_(std::move(demo)), editable_(std::move(editable)) {}

    // The first locked difference below `path`, if any.
    std::optional<Error> compare(const FieldPath& path, const Json* before, const Json* after) const {
        for (const auto& e : editable_)
            if (path_within(path, e)) return std::nullopt;
        if (!before || !after) return refuse(path, false);
        if (before->is_array() && after->is_array()) {
            if (before->size() != after->size()) return refuse(path, true);
            FieldPath item = path;
            item.indices.push_back(0);
            for (std::size_t k = 0; k < before->size(); ++k) {
                item.indices.back() = k;
                if (auto e = compare(item, &(*before)[k], &(*after)[k])) return e;
            }
            return std::nullopt;
        }
        // Objects inside a field (a camera, a chain's limits) are one value:
        // a path names a field and indices, never a key below a field.
        if (*before == *after) return std::nullopt;
        return refuse(path, false);
    }

private:
    std::string demo_;
    std::vector<FieldPath> editable_;

    Error refuse(const FieldPath& path, bool count) const {
        return locked_error(demo_, path, count, path_text(path));
    }
};

}  // namespace

Result<void> check_locks(const Exercise& exercise, const Json& baseline, const Json& candidate) {
    if (!candidate.is_object()) return make_error(ErrorCode::parse, N_("the answer must be a JSON object (a scene)"));
    const auto demo = candidate.find("demo");
    if (demo != candidate.end() && demo->is_string() && demo->get<std::string>() != exercise.demo)
        return make_error(ErrorCode::unknown_demo, "demo",
                          // TRANSLATORS: {demo} and {exercise_demo} are demo ids ("bezier", "catmull-rom").
                          N_("The answer is a scene of the {demo} demo; this exercise is on {exercise_demo}."),
                          {{"demo", demo->get<std::string>()}, {"exercise_demo", exercise.demo}});
    auto before = normalize_document(baseline);
    if (!before)
        return compose_error(before.code(), before.failure().field, N_("the exercise's start: {error}"), {},
                             {error_arg("error", before.failure())});
    auto after = normalize_document(candidate);
    if (!after) return after.failure();

    std::vector<FieldPath> editable;
    for (const auto& text : exercise.editable)
        if (auto path = parse_field_path(text)) editable.push_back(std::move(path).value());
    const LockCheck locks(exercise.demo, std::move(editable));
    const auto free = free_fields(exercise.demo);
    const auto is_free = [&free](const std::string& key) { return std::find(free.begin(), free.end(), key) != free.end(); };

    const Json& a = before.value();
    const Json& b = after.value();
    for (const Json* side : {&a, &b})
        for (auto it = side->begin(); it != side->end(); ++it) {
            if (is_free(it.key())) continue;
            const auto in_a = a.find(it.key()), in_b = b.find(it.key());
            const Json* va = in_a == a.end() ? nullptr : &*in_a;
            const Json* vb = in_b == b.end() ? nullptr : &*in_b;
            if (auto e = locks.compare(FieldPath{it.key(), {}}, va, vb)) return *e;
        }
    return {};
}

}  // namespace splinelab::exercise
