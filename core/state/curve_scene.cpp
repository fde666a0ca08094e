#include "curve_scene.hpp"

#include "i18n/translate.hpp"
#include "overlay_names.hpp"
#include "scenes/nurbs_reference.hpp"

namespace splinelab::state {
namespace {

template <class P>
using Parse = Result<CurveScene<P>> (*)(const Json&, std::size_t max_points);

// One row per curve demo. `presentation`: settings a demo page keeps beside
// the curve (docs/state-format.md, "What each demo page adds"); every reader
// accepts them, the CLI ignores them.
template <class P>
struct CurveFamily {
    const char* id;
    const std::vector<std::string>& fields;
    std::vector<std::string> presentation;
    Parse<P> parse;
};

template <class P, class Scene>
Result<CurveScene<P>> as_curve_scene(Result<Scene> scene) {
    if (!scene) return scene.failure();
    return CurveScene<P>{std::move(scene).value()};
}

template <class P>
const std::vector<CurveFamily<P>>& curve_families() {
    static const std::vector<CurveFamily<P>> families = {
        {"bezier", kBezierFields, {}, [](const Json& d, std::size_t n) { return as_curve_scene<P>(parse_bezier<P>(d, n)); }},
        {"lagrange", kLagrangeFields, {"runge"}, [](const Json& d, std::size_t) { return as_curve_scene<P>(parse_lagrange<P>(d)); }},
        {"hermite", kHermiteFields, {}, [](const Json& d, std::size_t n) { return as_curve_scene<P>(parse_hermite<P>(d, n)); }},
        {"catmull-rom", kCardinalFields, {}, [](const Json& d, std::size_t n) { return as_curve_scene<P>(parse_cardinal<P>(d, n)); }},
        {"natural-cubic", kNaturalCubicFields, {},
         [](const Json& d, std::size_t n) { return as_curve_scene<P>(parse_natural_cubic<P>(d, EndCondition::Natural, n)); }},
        {"natural-cubic-closed", kNaturalCubicFields, {},
         [](const Json& d, std::size_t n) { return as_curve_scene<P>(parse_natural_cubic<P>(d, EndCondition::Closed, n)); }},
        {"bspline", kBSplineFields, {"bezier_step"},
         [](const Json& d, std::size_t n) { return as_curve_scene<P>(parse_bspline<P>(d, false, n)); }},
        {"nurbs", kNurbsFields, {"reference"}, [](const Json& d, std::size_t n) { return as_curve_scene<P>(parse_bspline<P>(d, true, n)); }},
        {"subdivision", kSubdivisionFields, {},
         [](const Json& d, std::size_t n) { return as_curve_scene<P>(parse_subdivision<P>(d, n)); }},
    };
    return families;
}

template <class P>
const CurveFamily<P>* find_family(const std::string& id) {
    for (const auto& f : curve_families<P>())
        if (id == f.id) return &f;
    return nullptr;
}

}  // namespace

bool is_curve_demo(const std::string& demo) { return find_family<glm::dvec2>(demo) != nullptr; }

const std::vector<std::string>& presentation_fields(const std::string& demo) {
    static const std::vector<std::string> none;
    const auto* family = find_family<glm::dvec2>(demo);
    return family ? family->presentation : none;
}

namespace {

// The values of a page's presentation fields: the CLI ignores them, but a
// document with a bad one is refused by every reader alike.
template <class P>
Result<void> check_presentation(const std::string& demo, const Json& d, const CurveScene<P>& scene) {
    if (const auto* lagrange = std::get_if<LagrangeScene<P>>(&scene)) {
        if (auto runge = check_runge(d, lagrange->points.size(), !lagrange->params.empty()); !runge) return runge.failure();
    } else if (demo == "bspline") {
        if (auto step = read_int(d, "bezier_step", 0, 0, limits::kMaxBezierStep); !step) return step.failure();
    } else if (demo == "nurbs") {
        if (auto reference = read_reference(d); !reference) return reference.failure();
    }
    return {};
}

}  // namespace

template <class P>
Result<CurveScene<P>> parse_curve_scene(const SceneDocument& doc, const std::vector<std::string>& extra) {
    const Json& d = doc.body;
    const CurveFamily<P>* family = find_family<P>(doc.demo);
    if (!family)
        return make_error(ErrorCode::invalid, {}, N_("demo {demo} has no curve state"), {{"demo", "\"" + doc.demo + "\""}});
    std::vector<std::string> known = family->fields;
    for (const auto* more : {&family->presentation, &kCommonFields, &extra})
        known.insert(known.end(), more->begin(), more->end());
    if (auto ok = check_known_fields(d, known); !ok) return recoded_error(ok.failure(), ErrorCode::invalid);
    if (auto ok = check_overlays(doc.demo, d); !ok) return ok.failure();
    if (auto t = read_number(d, "t", 0.0, -limits::kMaxParameter, limits::kMaxParameter); !t)
        return recoded_error(t.failure(), ErrorCode::invalid);
    auto scene = family->parse(d, doc.max_points);
    if (!scene) return scene;
    // A scene without a point has nothing to draw or drag; one point is a
    // scene the editors reach, and each page then says what is missing.
    if (scene_points(scene.value()).empty())
        return make_error(ErrorCode::too_few_points, N_("\"points\" must hold at least 1 point"), "points");
    if (auto ok = check_presentation(doc.demo, d, scene.value()); !ok) return ok.failure();
    return scene;
}

template <class P>
Json curve_scene_fields(const CurveScene<P>& scene) {
    return std::visit([](const auto& s) { return write_fields(s); }, scene);
}

template <class P>
Result<PiecewiseCurve<P>> build_curve(const CurveScene<P>& scene) {
    return std::visit([](const auto& s) { return build_piecewise(s); }, scene);
}

template <class P>
const std::vector<P>& scene_points(const CurveScene<P>& scene) {
    return std::visit([](const auto& s) -> const std::vector<P>& { return s.points; }, scene);
}

template <class P>
bool scene_closed(const CurveScene<P>& scene) {
    return std::visit([](const auto& s) { return closed_of(s); }, scene);
}

template <class P>
Result<std::vector<double>> scene_parameters(const CurveScene<P>& scene) {
    return std::visit([](const auto& s) { return parameters_of(s); }, scene);
}

#define SPLINELAB_INSTANTIATE(P)                                                                           \
    template Result<CurveScene<P>> parse_curve_scene(const SceneDocument&, const std::vector<std::string>&); \
    template Json curve_scene_fields(const CurveScene<P>&);                                                \
    template Result<PiecewiseCurve<P>> build_curve(const CurveScene<P>&);                                  \
    template const std::vector<P>& scene_points(const CurveScene<P>&);                                     \
    template bool scene_closed(const CurveScene<P>&);                                                      \
    template Result<std::vector<double>> scene_parameters(const CurveScene<P>&);
SPLINELAB_INSTANTIATE(glm::dvec2)
SPLINELAB_INSTANTIATE(glm::dvec3)

}  // namespace splinelab::state
