// Bicubic Bezier surfaces: a 4x4 control net, draggable in 3D, seen through
// an orbit camera. S(u,v) = sum_i sum_j B_i^3(u) B_j^3(v) P_ij, drawn as isoparametric
// lines or as flat-shaded triangles sorted back to front (painter's algorithm).
//
// The canvas's 2D world coordinates are the camera's image plane (see
// orbit_camera.hpp): the control points' projections are the handles, so
// picking, fit-to-view and the tests work as in every 2D demo. Dragging empty
// canvas orbits the camera instead of panning, and the wheel changes the
// camera distance instead of zooming the 2D view.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include <imgui.h>

#include "exercise/scene_support.hpp"
#include "i18n/translate.hpp"
#include "state/scenes/surface.hpp"
#include "ui/scene_description.hpp"
#include "ui/handles.hpp"
#include "ui/orbit_drag.hpp"
#include "ui/scene_demo.hpp"
#include "ui/view3d.hpp"
#include "ui/widgets.hpp"

namespace splinelab::ui {
namespace {

// The scene (state/scenes/surface.hpp) and its 3D drawing (ui/view3d.hpp).
using view3d::sample3;
using namespace state::surface;
namespace limits = state::limits;

enum Overlay : std::size_t { net, iso, normals, axes };
enum class DragAxis { ViewPlane, X, Y, Z };
constexpr int kShadeSamples = 21;  // per direction: 2 * 20 * 20 triangles

struct Mesh {
    SurfaceTessellation tessellation;
    std::vector<std::uint32_t> triangles;
};

Mesh tessellate(const Net& n) {
    auto s = surface_of(n);
    auto t = s ? s->tessellate(kShadeSamples, kShadeSamples) : Result<SurfaceTessellation>(s.failure());
    if (!t) return {};
    return {std::move(t).value(), grid_triangle_indices(kShadeSamples, kShadeSamples)};
}

std::string point_name(int index) {
    static const char* digits[] = {"₀", "₁", "₂", "₃"};
    return std::string("P") + digits[index / 4] + digits[index % 4];
}

class SurfaceDemo final : public SceneDemo<SurfaceDoc> {
public:
    SurfaceDemo() {
        doc_.net = bump_net();
        doc_.camera.yaw = -55.0;
        doc_.camera.pitch = 28.0;
        doc_.camera.distance = 8.0;
        bind({"mode", N_("Render"), ControlKind::choice, 0, 1, 1, {N_("Wireframe"), N_("Shaded")},
              N_("Iso lines, or flat-shaded triangles painted back to front."), 'm'}, &SurfaceDoc::mode);
        bind({"lines", N_("iso lines"), ControlKind::integer, limits::kMinIsoLines, limits::kMaxIsoLines, 1, {},
              N_("Iso lines per direction in the wireframe.")},
             &SurfaceDoc::lines);
        bind({"u", "u", ControlKind::slider, 0, 1, 0.01, {}, N_("The parameter u of the marked point S(u, v).")},
             &SurfaceDoc::u);
        bind({"v", "v", ControlKind::slider, 0, 1, 0.01, {}, N_("The parameter v of the marked point S(u, v).")},
             &SurfaceDoc::v);
        bind({"axis", N_("Drag control points"), ControlKind::choice, 0, 3, 1, {N_("in view plane"), "x", "y", "z"},
              N_("The plane or axis a dragged control point moves along."), 'a'}, drag_axis_);
        for (int k = 0; k < 3; ++k)
            add_control({std::string(1, "xyz"[k]), std::string(1, "xyz"[k]), ControlKind::number,
                         -limits::kMaxSurfaceCoordinate, limits::kMaxSurfaceCoordinate, 0.01, {},
                         N_("A coordinate of the selected control point."), 0, "%.2f"},
                        [this, k] { return selected() ? (*selected())[k] : 0.0; },
                        [this, k](double v) { (*selected())[k] = v; })
                .enabled = [this] { return selected() != nullptr; };
        bind({"yaw", N_("yaw"), ControlKind::slider, -limits::kMaxCameraYaw, limits::kMaxCameraYaw, 1, {},
              N_("The camera's turn about the z axis."), 0, "%.0f°"}, doc_.camera.yaw);
        bind({"pitch", N_("pitch"), ControlKind::slider, -limits::kMaxCameraPitch, limits::kMaxCameraPitch, 1, {},
              N_("The camera's height angle above the xy plane."), 0, "%.0f°"}, doc_.camera.pitch);
        bind({"distance", N_("distance"), ControlKind::slider, limits::kMinCameraDistance, limits::kMaxCameraDistance,
              0.5, {}, N_("The camera's distance from its target."), 0, "%.1f"}, doc_.camera.distance);
        add_button("look", N_("Look at the patch"), N_("Aims the camera at the net's centre."), 'l', {}, [this] {
            const auto [lo, hi] = net_box(doc_.net);
            doc_.camera.target = 0.5 * (lo + hi);
        });
    }

    void panel(Canvas&, const Overlays&) override {
        const int sel = editor_.selected();
        if (sel >= 0 && sel < 16) {
            const std::string text = i18n::format(i18n::tr("Selected: {name}"), {{"name", point_name(sel)}});
            fitting_text(text);
        } else {
            fitting_text(i18n::tr("Click a control point to see its coordinates."), true);
        }
        fitting_text(i18n::tr("Drag empty canvas: orbit. Wheel: distance."), true);
    }

    void draw(Canvas& canvas, const Overlays& ov) override {
        interact(canvas);
        const auto s = surface_of(doc_.net);
        if (!s) {  // the state reader validated the net, so only a bug gets here
            canvas.notice(s.error());
            return;
        }
        const Theme& th = canvas.theme();
        const float w = canvas.ui_scale();
        const OrbitCamera& cam = doc_.camera;
        const Mesh& mesh = mesh_.get(doc_.net, tessellate);
        if (doc_.mode == Mode::Shaded) {
            view3d::draw_shaded_mesh(canvas, cam, mesh.tessellation, mesh.triangles);
        } else {
            for (int k = 0; k < doc_.lines; ++k) {
                const double t = double(k) / (doc_.lines - 1);
                view3d::polyline3(canvas, cam, sample3(s->isoparametric_u(t), 48), th.series_color(1), 1.8f * w);
                view3d::polyline3(canvas, cam, sample3(s->isoparametric_v(t), 48), th.series_color(0), 1.8f * w);
            }
        }
        const double size = net_size(doc_.net);
        // At the tessellation's grid points, every other one in each direction.
        for (int a = 0; ov[normals] && a < kShadeSamples && !mesh.tessellation.positions.empty(); a += 2)
            for (int b = 0; b < kShadeSamples; b += 2) {
                const std::size_t k = std::size_t(a * kShadeSamples + b);
                const glm::dvec3 p = mesh.tessellation.positions[k];
                const glm::dvec3 tip = p + 0.08 * size * mesh.tessellation.normals[k];
                view3d::polyline3(canvas, cam, {p, tip}, th.tangent, 1.5f * w);
            }
        for (std::size_t i = 0; ov[net] && i < 4; ++i) {
            const Net& n = doc_.net;
            view3d::polyline3(canvas, cam, {n[i][0], n[i][1], n[i][2], n[i][3]}, th.polygon, 1.5f * w, true);
            view3d::polyline3(canvas, cam, {n[0][i], n[1][i], n[2][i], n[3][i]}, th.polygon, 1.5f * w, true);
        }
        if (ov[iso]) draw_iso(canvas, *s);
        // A small triad at the corner of the net's bounding box, out of the way.
        for (int k = 0; ov[axes] && k < 3; ++k) {
            glm::dvec3 e(0.0);
            e[k] = 0.18 * size;
            const glm::dvec3 lo = net_box(doc_.net).first;
            view3d::arrow3(canvas, cam, lo, lo + e, th.text, k == 0 ? "x" : k == 1 ? "y" : "z");
        }
        draw_points(canvas);
        if (const std::string note = degenerate_note(); !note.empty()) canvas.notice(note);
    }

    std::string handle_name(std::size_t i, const Overlays&) const override { return point_name(int(i)); }
    std::vector<glm::dvec2> handles(const Overlays&) const override { return view3d::projected(doc_.camera, points()); }
    std::optional<ScenePoints> scene_points() const override { return ScenePoints{points(), doc_.camera}; }
    Result<void> move_scene_point(std::size_t i, glm::dvec3 p) override {
        SurfaceDoc doc = doc_;
        doc.net[i / 4][i % 4] = p;
        return replace_if_valid(doc);
    }

private:
    Result<SurfaceDoc> read(const state::Json& f) const override { return read_surface(f, doc_.camera); }
    state::Json write(const SurfaceDoc& doc) const override { return write_surface(doc); }

    std::vector<glm::dvec3> points() const {  // row by row: handle i is P(i/4, i%4)
        std::vector<glm::dvec3> out;
        for (const auto& row : doc_.net) out.insert(out.end(), row.begin(), row.end());
        return out;
    }
    glm::dvec3& point(int index) { return doc_.net[std::size_t(index / 4)][std::size_t(index % 4)]; }
    glm::dvec3* selected() {
        const int sel = editor_.selected();
        return sel >= 0 && sel < 16 ? &point(sel) : nullptr;
    }

    // [SECTION] interaction: drag points in 3D, orbit, zoom (orbit_drag.hpp)

    void interact(Canvas& canvas) {
        std::vector<glm::dvec3> points = this->points();
        const glm::dvec3 axes3[] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
        const auto axis = drag_axis_ == DragAxis::ViewPlane ? std::nullopt
                                                            : std::optional<glm::dvec3>(axes3[int(drag_axis_) - 1]);
        if (drag_.update(canvas, editor_, doc_.camera, points, limits::kMaxSurfaceCoordinate, axis).moved)
            for (int k = 0; k < 16; ++k) point(k) = points[std::size_t(k)];
    }

    // [SECTION] drawing

    void draw_iso(Canvas& canvas, const BezierSurface& s) {
        const Theme& th = canvas.theme();
        const OrbitCamera& cam = doc_.camera;
        const double u = doc_.u, v = doc_.v;
        view3d::polyline3(canvas, cam, sample3(s.isoparametric_u(u), 64), th.series_color(4), 3.0f * canvas.ui_scale());
        view3d::polyline3(canvas, cam, sample3(s.isoparametric_v(v), 64), th.series_color(3), 3.0f * canvas.ui_scale());
        const glm::dvec3 p = s.evaluate(u, v);
        // Tangents drawn at a third of their length, like a cubic's Bezier handles.
        view3d::arrow3(canvas, cam, p, p + s.derivative_u(u, v) / 3.0, th.series_color(3), "∂S/∂u");
        view3d::arrow3(canvas, cam, p, p + s.derivative_v(u, v) / 3.0, th.series_color(4), "∂S/∂v");
        view3d::arrow3(canvas, cam, p, p + 0.25 * net_size(doc_.net) * s.normal(u, v), th.tangent, "n");
        const auto q = cam.project(p);
        if (!q.visible) return;
        canvas.point(q.image, 5.5f * canvas.ui_scale(), th.marker, th.point_outline);
        char buf[40];
        std::snprintf(buf, sizeof buf, "S(%.2f, %.2f)", u, v);
        canvas.label(q.image, buf, th.text, {8, 22});
    }

    // The projected control points; the hovered or selected one says where it is.
    void draw_points(Canvas& canvas) {
        const auto project = doc_.camera.projector();
        for (int idx = 0; idx < 16; ++idx) {
            const glm::dvec3& p = point(idx);
            const auto q = project(p);
            if (!q.visible) continue;
            const HandleState state = handle_state(editor_, idx);
            std::string label;
            if (state != HandleState::idle || idx == editor_.selected())
                label = point_name(idx) + " (" + format_cell(p.x, "%.2f") + ", " + format_cell(p.y, "%.2f") + ", " +
                        format_cell(p.z, "%.2f") + ")";
            draw_handle(canvas, q.image, state, label);
        }
    }

    std::string degenerate_note() const {
        const char* edge = collapsed_edge(doc_.net);
        const auto project = doc_.camera.projector();
        for (const auto& row : doc_.net)
            for (const auto& p : row)
                if (!project(p).visible)
                    return i18n::tr("Some control points are behind the camera. Turn the wheel to move the camera back.");
        if (!edge) return "";
        // TRANSLATORS: {edge} is an edge of the patch: "u = 0", "u = 1", "v = 0" or "v = 1".
        return i18n::format(i18n::tr("The edge {edge} has collapsed to a point, so a tangent is zero there; its normal "
                                     "is the limit from inside."),
                            {{"edge", edge}});
    }

    DragAxis drag_axis_ = DragAxis::ViewPlane;  // transient, like the selection
    OrbitDrag drag_;
    Cached<Net, Mesh> mesh_;
};

DemoDescriptor describe() {
    const auto preset = [](const char* name, const Net& n) {
        SurfaceDoc doc;
        doc.net = n;
        doc.camera.yaw = -55.0;
        doc.camera.pitch = 28.0;
        return Preset{name, write_surface(doc)};
    };
    return {"surface",
            N_("Bezier surfaces"),
            N_("A bicubic patch in 3D: drag its 4×4 control net, orbit, wireframe and shaded views"),
            120,
            N_("A bicubic Bezier patch is the tensor product of two Bezier curves: "
            "S(u,v) = Σᵢ Σₖ Bᵢ³(u) Bₖ³(v) Pᵢₖ over a 4×4 net of control points. Fix u and the rows "
            "of the net blend into the four control points of a cubic in v: that isoparametric curve is "
            "what the wireframe draws, N times in each direction. The four corners lie on the surface, the "
            "edge rows of the net are the boundary curves, and the patch stays in the convex hull of its 16 "
            "points.\n\n"
            "Shading needs the normal n = (∂S/∂u × ∂S/∂v) / |∂S/∂u × ∂S/∂v|. Each triangle of the "
            "tessellation gets the Lambert brightness max(0, n·l) for a light l beside the eye, and the "
            "triangles are painted from the farthest to the nearest. Where an edge of the net collapses "
            "to a point one tangent vanishes and the cross product is zero; the normal there is the limit "
            "taken from inside the patch."),
            {R"(S(u, v) = \sum_{i=0}^{3} \sum_{j=0}^{3} B_i^3(u)\,B_j^3(v)\,P_{ij})",
             R"(n(u, v) = \frac{S_u \times S_v}{\lVert S_u \times S_v \rVert})"},
            {preset(N_("Bump"), bump_net()), preset(N_("Flat"), flat_net()), preset(N_("Saddle"), saddle_net()),
             preset(N_("Wave"), wave_net()), preset(N_("Collapsed edge (degenerate)"), collapsed_net())},
            {{"net", N_("Control net"), 'c', true},
             {"iso", N_("Iso-curves at u, v, S(u,v), tangents"), 'i', true},
             {"normals", N_("Normals"), 'n', false},
             {"axes", N_("Axes"), 'x', true}}};
}

}  // namespace

SPLINELAB_REGISTER_DEMO(SurfaceDemo, describe);
SPLINELAB_USE_EXERCISE_SUPPORT(surface_scene_support);

// Its scene in words (core/ui/demos/surface_description.cpp), linked with this demo only.
const DescriberRegistration kDescriber{"surface", describe_surface};

}  // namespace splinelab::ui
