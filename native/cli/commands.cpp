#include "commands.hpp"

#include <algorithm>
#include <utility>
#include <variant>

#include <nlohmann/json.hpp>

#include "state/curve_scene.hpp"
#include "state/scenes/camera_path.hpp"
#include "state/scene_document.hpp"
#include "curve_document.hpp"
#include "json_stream.hpp"
#include "svg_figure.hpp"

namespace splinelab::cli {
namespace {

using state::CurveScene;
using state::SubdivisionScene;

template <class P>
void print_row(std::FILE* out, double first, const P& p) {
    std::fprintf(out, "%.17g", first);
    for (int k = 0; k < P::length(); ++k) std::fprintf(out, ",%.17g", p[k]);
    std::fputc('\n', out);
}

template <class P>
const char* coordinate_header() {
    return P::length() == 3 ? "x,y,z" : "x,y";
}

// Frees a scene's points and parameters once what a command needs is built
// from them: at 10^6 points they are a fifth of the peak.
template <class P>
void release(CurveScene<P>& scene) {
    scene = CurveScene<P>{};
}

template <class P>
std::vector<P> take_points(CurveScene<P>& scene) {
    return std::visit([](auto& s) { return std::move(s.points); }, scene);
}

template <class P>
Result<bool> sample_scene(CurveScene<P> scene, long long samples, std::FILE* out) {
    if (auto* sub = std::get_if<SubdivisionScene<P>>(&scene)) {
        auto polygon = state::refine_subdivision_scene(std::move(*sub));
        if (!polygon) return make_error(polygon.error());
        std::fprintf(out, "i,%s\n", coordinate_header<P>());
        for (std::size_t i = 0; i < polygon->size(); ++i) print_row(out, double(i), (*polygon)[i]);
        return true;
    }
    auto curve = state::build_curve(scene);
    if (!curve) return make_error(curve.error());
    release(scene);
    const double a = curve->begin(), b = curve->end();
    std::fprintf(out, "u,%s\n", coordinate_header<P>());
    for (long long i = 0; i < samples; ++i) {
        // The last parameter is b itself, not a + (b - a) * 1 rounded.
        const double s = static_cast<double>(i) / static_cast<double>(samples - 1);
        const double u = i + 1 == samples ? b : a + (b - a) * s;
        print_row(out, u, curve->position(u));
    }
    return true;
}

// `info` for a subdivision scene: its rule and the point count of each level,
// counted, not refined.
template <class P>
Result<bool> subdivision_info(const state::SceneDocument& doc, SubdivisionScene<P>&& s, std::FILE* out) {
    auto curve = SubdivisionCurve<P>::create(std::move(s.points), s.closed, s.rule);
    if (!curve) return make_error(curve.error());
    auto counts = curve->level_counts(s.levels);
    if (!counts) return make_error(counts.error());
    // The scheme's name as the writer spells it, without writing the points.
    const state::Json fields = state::write_fields(SubdivisionScene<P>{{}, s.rule, s.levels, s.closed});
    JsonStream j(out);
    j.begin_object();
    j.member("demo", doc.demo);
    j.member("dimension", P::length());
    j.member("scheme", fields["scheme"]);
    j.member("closed", s.closed);
    j.member("levels", s.levels);
    j.key("point_counts");
    j.begin_array();
    for (const std::size_t count : counts.value()) j.value(count);
    j.end_array();
    j.end_object();
    j.write("\n");
    return true;
}

// `info`, written as it is computed: everything that can fail (the curve, its
// parameters) comes first, so an error leaves the output empty.
template <class P>
Result<bool> curve_info(const state::SceneDocument& doc, CurveScene<P> scene, std::FILE* out) {
    if (auto* sub = std::get_if<SubdivisionScene<P>>(&scene)) return subdivision_info(doc, std::move(*sub), out);
    // The parameters first: some families make them by building the spline
    // once more, and that copy is freed before the curve is built.
    auto params = state::scene_parameters(scene);
    if (!params) return make_error(params.error());
    auto curve = state::build_curve(scene);
    if (!curve) return make_error(curve.error());
    const std::size_t points = state::scene_points(scene).size();
    release(scene);
    JsonStream j(out);
    j.begin_object();
    j.member("demo", doc.demo);
    j.member("dimension", P::length());
    j.key("domain");
    j.begin_array();
    j.value(curve->begin());
    j.value(curve->end());
    j.end_array();
    j.key("parameters");
    j.begin_array();
    for (const double u : params.value()) j.value(u);
    j.end_array();
    j.member("points", points);
    j.member("segments", curve->piece_count());
    j.member("closed", curve->closed());
    j.key("joints");
    j.begin_array();
    // Visited, not collected: a list of 10^6 joints would take 88 MB.
    curve->for_each_joint([&j](const typename PiecewiseCurve<P>::Joint& joint) {
        const ContinuityReport& c = joint.continuity;
        j.begin_object();
        j.member("u", joint.u);
        j.member("C0", c.c0);
        j.member("C1", c.c1);
        j.member("C2", c.c2);
        j.member("G1", c.g1);
        j.member("G2", c.g2);
        j.member("tangent_angle", c.tangent_angle);
        j.member("position_gap", c.position_gap);
        j.end_object();
    });
    j.end_array();
    j.end_object();
    j.write("\n");
    return true;
}

// The curve sampled piece by piece, so every joint is a vertex of the polyline:
// about 4096 vertices for a short curve (16 to 128 per piece); a long one gets
// fewer per piece, 65536 vertices in all but at least 2 per piece, so the
// figure's size stays linear in the pieces with a small constant. The
// vertices are evaluated when the figure reads them (the curve must outlive
// the sequence).
template <class P>
PointSequence sample_for_drawing(const PiecewiseCurve<P>& curve) {
    const std::size_t pieces = curve.piece_count();
    const std::size_t per_piece = pieces <= 4096 ? std::clamp<std::size_t>(4096 / pieces, 16, 128)
                                                 : std::max<std::size_t>(65536 / pieces, 2);
    return {pieces * per_piece + 1, [&curve, pieces, per_piece](std::size_t n) {
                if (n == pieces * per_piece) return glm::dvec2(curve.evaluate_piece(pieces - 1, curve.end()).position);
                const std::size_t i = n / per_piece, k = n % per_piece;
                const double begin = curve.piece_begin(i), end = curve.piece_end(i);
                const double u = begin + (end - begin) * double(k) / double(per_piece);
                return glm::dvec2(curve.evaluate_piece(i, u).position);
            }};
}

// The figure's 2D points: a 2D polygon is taken as is, a 3D one viewed
// orthographically onto x-y.
template <class P>
std::vector<glm::dvec2> to_2d(std::vector<P>&& points) {
    if constexpr (P::length() == 2) {
        return std::move(points);
    } else {
        std::vector<glm::dvec2> out;
        out.reserve(points.size());
        for (const P& p : points) out.push_back(glm::dvec2(p));
        return out;
    }
}

template <class P>
Result<bool> scene_svg(const state::SceneDocument& doc, CurveScene<P> scene, const SvgOptions& options,
                       std::FILE* out) {
    SvgFigure figure;
    figure.width = options.width;
    figure.height = options.height;
    figure.title = "Spline Lab: " + doc.demo;
    figure.polygon_closed = options.polygon && state::scene_closed(scene);
    if (auto* sub = std::get_if<SubdivisionScene<P>>(&scene)) {
        if (options.polygon) figure.polygon = to_2d(std::vector<P>(sub->points));
        figure.curve_closed = sub->closed;
        auto polygon = state::refine_subdivision_scene(std::move(*sub));
        if (!polygon) return make_error(polygon.error());
        std::vector<glm::dvec2> refined = to_2d(std::move(polygon).value());
        figure.curve = {refined.size(), [&refined](std::size_t i) { return refined[i]; }};
        write_svg(figure, out);
        return true;
    }
    auto curve = state::build_curve(scene);
    if (!curve) return make_error(curve.error());
    figure.curve = sample_for_drawing(curve.value());
    figure.curve_closed = curve->closed();
    if (options.polygon) figure.polygon = to_2d(take_points(scene));
    write_svg(figure, out);
    return true;
}

// camera-path: the camera's position and its orientation (by the
// document's "orientation" rule) as a unit quaternion, at n parameters
// spread uniformly over the path's segments.
Result<bool> sample_camera_path(const state::SceneDocument& doc, long long samples, std::FILE* out) {
    auto read = state::read_camera_path(doc.body);
    if (!read) return make_error(read.error());
    auto path = state::build_camera_path(read->scene);
    if (!path) return make_error(path.error());
    const double a = path->begin(), b = path->end();
    std::fprintf(out, "u,x,y,z,qw,qx,qy,qz\n");
    for (long long i = 0; i < samples; ++i) {
        const double s = static_cast<double>(i) / static_cast<double>(samples - 1);
        const double u = i + 1 == samples ? b : a + (b - a) * s;
        const CameraPose pose = path->pose(u, read->scene.orientation);
        const Quat& q = pose.orientation;
        std::fprintf(out, "%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g\n", u, pose.position.x, pose.position.y,
                     pose.position.z, q.w, q.x, q.y, q.z);
    }
    return true;
}

}  // namespace

Result<bool> run_sample(Result<state::SceneDocument> doc, long long samples, std::FILE* out) {
    if (doc && doc->demo == "camera-path") return sample_camera_path(doc.value(), samples, out);
    return with_curve_scene<bool>(std::move(doc), [&](const state::SceneDocument&, auto&& scene) {
        return sample_scene(std::move(scene), samples, out);
    });
}

Result<bool> run_info(Result<state::SceneDocument> parsed, std::FILE* out) {
    return with_curve_scene<bool>(std::move(parsed),
                      [&](const state::SceneDocument& doc, auto&& scene) { return curve_info(doc, std::move(scene), out); });
}

Result<bool> run_state(Result<state::SceneDocument> parsed, std::FILE* out) {
    return with_curve_scene<bool>(std::move(parsed), [&](const state::SceneDocument& doc, const auto& scene) -> Result<bool> {
        state::Json j = state::curve_scene_fields(scene);
        j["version"] = state::kStateVersion;
        j["demo"] = doc.demo;
        std::fprintf(out, "%s\n", j.dump(2, ' ', false, nlohmann::json::error_handler_t::replace).c_str());
        return true;
    });
}

Result<bool> run_svg(Result<state::SceneDocument> parsed, const SvgOptions& options, std::FILE* out) {
    return with_curve_scene<bool>(std::move(parsed),
                      [&](const state::SceneDocument& doc, auto&& scene) { return scene_svg(doc, std::move(scene), options, out); });
}

}  // namespace splinelab::cli
