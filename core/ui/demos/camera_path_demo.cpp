// Camera path: a camera flies through keyed positions on a spline, timed by
// arc length as in the keyframe demo, and its orientation follows a rule the
// user picks: the Frenet frame, a rotation-minimizing frame, or keyed looks
// interpolated by slerp, by squad or by componentwise Euler angles. The orbit
// view shows the path with frames along it; the inset shows what the camera sees.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include <imgui.h>

#include "camera_flight.hpp"
#include "camera_view.hpp"
#include "exercise/scene_support.hpp"
#include "i18n/error_text.hpp"
#include "i18n/translate.hpp"
#include "state/scenes/camera_path.hpp"
#include "ui/description.hpp"
#include "ui/function_plot.hpp"
#include "ui/handles.hpp"
#include "ui/orbit_drag.hpp"
#include "ui/scene_demo.hpp"
#include "ui/view3d.hpp"
#include "ui/widgets.hpp"

namespace splinelab::ui {
namespace {

using camera::Flight;
using state::CameraPathDoc;
using state::CameraPathScene;

enum Overlay : std::size_t { frames, inset, compare, keys };

using camera::kModeNames;
// TRANSLATORS: short names of the orientation rules, labels of the up arrows at the camera (RMF: rotation-minimizing frame).
const char* const kModeShort[] = {N_("Frenet"), N_("RMF"), N_("slerp"), N_("squad"), N_("Euler")};

struct Built {
    std::optional<Flight> flight;
    Error error;  // translated where it is shown
    camera::World world;
    double scale = 1.0;  // frame length: a fortieth of the path, within reason
};

Built build(const CameraPathScene& s) {
    Built b;
    auto f = Flight::build(s);
    if (!f) {
        b.error = f.failure();
        return b;
    }
    b.flight = std::move(f).value();
    const CameraPath& path = b.flight->path();
    const int n = std::min(4000, 48 * int(path.segments()));
    std::vector<glm::dvec3> samples;
    for (int k = 0; k <= n; ++k) samples.push_back(path.path().position(path.end() * k / n));
    b.world = camera::make_world(std::move(samples), s.points);
    b.scale = std::clamp(b.flight->length() / 40.0, 0.25, 3.0);
    return b;
}

std::vector<Preset> presets() {
    // Four keys in a line (a straight run: Catmull-Rom keeps it straight), then left and right turns.
    const state::Json s_curve = {{-7, -2, 0.5}, {-5, -2, 0.5}, {-3, -2, 0.5}, {-1, -2, 0.5},
                                 {1, 0, 0.5},   {3, 2, 0.5},   {5, 2, 0.5},   {7, 0, 0.5}};
    state::Json helix = state::Json::array();
    for (int k = 0; k <= 9; ++k) {
        const double a = k * 3.14159265358979323846 / 3.0;
        helix.push_back({2.5 * std::cos(a), 2.5 * std::sin(a), 0.45 * k});
    }
    // A loop in the x-z plane: level, nose up (pitch 90°: gimbal lock), over the top upside
    // down, nose down, and out beside the way in.
    const state::Json loop = {{-7, 0, 0}, {-3.5, 0, 0}, {0, 0, 0},   {3, 0, 3},
                              {0, 0, 6},  {-3, 0, 3},   {0, 1.5, 0}, {4, 1.5, 0}};
    const state::Json loop_looks = {{0, 0, 0},     {0, 0, 0},   {0, 0, 0}, {0, 90, 0},
                                    {180, 0, 180}, {0, -90, 0}, {0, 0, 0}, {0, 0, 0}};
    const auto preset = [](const char* name, const state::Json& points, const state::Json& looks, const char* mode,
                           double t, bool compare_on) {
        const state::Json overlays = {{"frames", true}, {"inset", true}, {"compare", compare_on}, {"keys", !compare_on}};
        state::Json f = {{"points", points}, {"orientation", mode}, {"timing", "arc-length"}, {"t", t},
                         {"overlays", overlays}};
        if (!looks.is_null()) f["orientations"] = looks;
        return Preset{name, f};
    };
    return {preset(N_("Frenet on an S: undefined, then flipped"), s_curve, nullptr, "frenet", 0.8, false),
            preset(N_("Rotation-minimizing on the same S"), s_curve, nullptr, "rotation-minimizing", 0.8, false),
            preset(N_("Helix: Frenet rolls, the RMF does not"), helix, nullptr, "frenet", 0.55, true),
            preset(N_("Loop by keyed slerp"), loop, loop_looks, "slerp", 0.45, false),
            preset(N_("Loop by squad (smooth at the keys)"), loop, loop_looks, "squad", 0.45, false),
            preset(N_("Loop by Euler angles: gimbal lock"), loop, loop_looks, "euler", 0.45, true)};
}

class CameraPathDemo final : public SceneDemo<CameraPathDoc> {
public:
    CameraPathDemo() {
        (void)load(presets().front().fields);
        declare_handles({{"K", N_("camera key"), {}}});
        bind({"orientation", N_("Orientation"), ControlKind::choice, 0, 4, 1,
              {kModeNames[0], kModeNames[1], kModeNames[2], kModeNames[3], kModeNames[4]},
              N_("The rule that turns the camera as it flies."), 'o'}, doc_.scene.orientation);
        bind({"timing", N_("Timing"), ControlKind::choice, 0, 2, 1, {N_("Uniform u"), N_("Arc length"), N_("Ease")},
              N_("When the camera is where on the path (as in the keyframe demo)."), 'm'}, doc_.scene.timing);
        declare_parameter({"t", N_("flight"), ControlKind::slider, 0, 1, 0.01, {}, N_("The fraction of the flight's time.")},
                          &CameraPathDoc::t, [] { return ControlRange{0.0, 1.0}; }, 0.08);
        // Also the labels: x, y, z are notation, the angles words.
        const char* names[] = {"x", "y", "z", N_("yaw"), N_("pitch"), N_("roll")};
        for (int k = 0; k < 6; ++k) {
            const bool angle = k >= 3;
            const double bound = angle ? state::limits::kMaxAngleDegrees : state::limits::kMaxCoordinate;
            add_control({names[k], names[k], ControlKind::number, -bound, bound, angle ? 1.0 : 0.05, {},
                         angle ? N_("An angle of the selected key's look, in degrees.") : N_("A coordinate of the selected key."),
                         0, angle ? "%.1f°" : "%.2f"},
                        [this, k] { return selected() ? key_value(k) : 0.0; },
                        [this, k](double v) { key_value(k) = v; })
                .enabled = [this] { return selected(); };
        }
        add_button("add_key", N_("Add key"), N_("Adds a key after the selected (else the last) one."), 'n',
                   [this] { return doc_.scene.points.size() < state::limits::kMaxCameraKeys; }, [this] { add_key(); });
        add_button("delete_key", N_("Delete key"), N_("Deletes the selected (else the last) key."), 'x',
                   [this] { return doc_.scene.points.size() > 2; }, [this] { delete_key(); });
        bind({"view_yaw", N_("view yaw"), ControlKind::slider, -180, 180, 1, {}, N_("The orbit view's turn about z."), 0, "%.0f°"},
             view_.yaw);
        bind({"view_pitch", N_("view pitch"), ControlKind::slider, -OrbitCamera::kMaxPitch, OrbitCamera::kMaxPitch, 1, {},
              N_("The orbit view's height angle."), 0, "%.0f°"}, view_.pitch);
        bind({"view_distance", N_("view distance"), ControlKind::slider, OrbitCamera::kMinDistance,
              OrbitCamera::kMaxDistance, 0.5, {}, N_("The orbit view's distance from the path."), 0, "%.1f"},
             view_.distance);
    }

    void panel(Canvas& canvas, const Overlays&) override {
        ImGui::PushTextWrapPos(0.0f);
        fitting_text(i18n::tr("Drag a key; drag empty canvas: orbit; wheel: distance"), true);
        ImGui::PopTextWrapPos();
        const Built& b = built();
        if (!b.flight) return;
        const CameraPose p = pose();
        const std::size_t segments = b.flight->path().segments();
        // TRANSLATORS: {u} is the spline parameter, {count} the path's segments, {length} its length.
        const std::string where = i18n::format(i18n::trn("u = {u} of {count} segment, path length {length}",
                                                         "u = {u} of {count} segments, path length {length}", segments),
                                               {{"u", format_cell(u(), "%.3f")}, {"count", segments},
                                                {"length", format_cell(b.flight->length(), "%.2f")}});
        fitting_text(where);
        // TRANSLATORS: {direction} is a unit vector such as (0.71, −0.71, 0.00): where the camera looks.
        const std::string forward = i18n::format(i18n::tr("forward {direction}"), {{"direction", spoken_point(p.forward)}});
        fitting_text(forward);
        // TRANSLATORS: {direction} is the camera's up vector such as (0.00, 0.00, 1.00).
        const std::string up = i18n::format(p.defined ? i18n::tr("up {direction}") : i18n::tr("up {direction}: undefined"),
                                            {{"direction", spoken_point(p.up)}});
        fitting_text(up);
        camera::plot_turn_rates(*b.flight, u(), doc_.scene.orientation, canvas);
    }

    std::vector<ResultTable> tables() const override {
        const Built& b = built();
        std::vector<ResultTable> out;
        if (b.flight) out.push_back(camera::rules_table(*b.flight));
        ResultTable keyed{"keys", i18n::tr("Keys: position and orientation (yaw, pitch, roll in degrees)"),
                          {i18n::trc("table column", "Key"), "x", "y", "z", i18n::trc("table column", "yaw"),
                           i18n::trc("table column", "pitch"), i18n::trc("table column", "roll")}, {}};
        for (std::size_t i = 0; i < doc_.scene.points.size(); ++i) {
            const glm::dvec3 p = doc_.scene.points[i], a = doc_.scene.orientations[i];
            keyed.rows.push_back({"K" + std::to_string(i), format_cell(p.x, "%.2f"), format_cell(p.y, "%.2f"),
                                  format_cell(p.z, "%.2f"), format_cell(a.x, "%.0f"), format_cell(a.y, "%.0f"),
                                  format_cell(a.z, "%.0f")});
        }
        out.push_back(keyed);
        return out;
    }

    void draw(Canvas& canvas, const Overlays& ov) override {
        drag_.update(canvas, editor_, view_, doc_.scene.points, state::limits::kMaxCoordinate);
        const Built& b = built();
        if (!b.flight) {  // the state reader validated the scene, so only a bug gets here
            canvas.notice(i18n::format(i18n::tr("This path cannot be built: {error}"), {{"error", i18n::error_text(b.error)}}));
            return;
        }
        const Theme& th = canvas.theme();
        const float s = canvas.ui_scale();
        const CameraPath& path = b.flight->path();
        const OrientationMode mode = doc_.scene.orientation;
        camera::draw_ground(canvas, view_, b.world);
        view3d::polyline3(canvas, view_, b.world.path, th.curve, 3.0f * s);
        if (ov[frames])
            for (double su : b.flight->stations(29))
                camera::draw_frame(canvas, view_, path.pose(su, mode), 0.9 * b.scale, false);
        if (ov[keys])
            for (std::size_t i = 0; i < doc_.scene.points.size(); ++i)
                camera::draw_frame(canvas, view_, path.pose(double(i), OrientationMode::Slerp), 0.7 * b.scale, false);
        const CameraPose p = pose();
        camera::draw_camera(canvas, view_, p, 1.4 * b.scale);
        camera::draw_frame(canvas, view_, p, 2.4 * b.scale, true);
        for (int m = 0; ov[compare] && m < kOrientationModeCount; ++m)
            view3d::arrow3(canvas, view_, p.position,
                            p.position + 1.8 * b.scale * path.pose(u(), OrientationMode(m)).up,
                            th.series_color(m + 3), i18n::tr(kModeShort[m]));
        draw_handles(canvas, handles({}), editor_, {"K"});
        if (ov[inset])
            camera::draw_inset(canvas, p, b.world,
                               // TRANSLATORS: the inset's title; {rule} is an orientation rule's name.
                               i18n::format(i18n::tr("Through the camera: {rule}"), {{"rule", i18n::tr(kModeNames[int(mode)])}}));
        if (mode == OrientationMode::Frenet && !p.defined)
            canvas.notice(i18n::tr("The Frenet frame is undefined here: the path is straight, p' × p'' = 0, so there is no "
                                   "normal. The camera borrows the world's up."));
        if (mode == OrientationMode::EulerAngles && gimbal_margin(path.euler_at(u())) < 0.2)
            canvas.notice(i18n::tr("Pitch is near ±90°: gimbal lock. Yaw and roll turn about almost the same axis, so the "
                                   "interpolated angles swing the camera round."));
        if (!(b.flight->length() > 0.0)) canvas.notice(i18n::tr("All keys sit at one spot: the camera has nowhere to go."));
    }

    std::string describe_scene(const Overlays&) const override {
        const Built& b = built();
        return b.flight ? camera::describe_flight(*b.flight, doc_.scene, u()) : "";
    }

    std::vector<glm::dvec2> handles(const Overlays&) const override {
        return view3d::projected(view_, doc_.scene.points);
    }
    std::optional<ScenePoints> scene_points() const override { return ScenePoints{doc_.scene.points, view_}; }
    Result<void> move_scene_point(std::size_t i, glm::dvec3 p) override {
        CameraPathDoc doc = doc_;
        doc.scene.points[i] = p;
        return replace_if_valid(doc);
    }

private:
    Result<CameraPathDoc> read(const state::Json& f) const override { return state::read_camera_path(f); }
    state::Json write(const CameraPathDoc& doc) const override { return state::write_camera_path(doc); }
    void loaded() override {
        SceneDemo::loaded();
        camera::aim_at(view_, doc_.scene.points);
    }

    const Built& built() const { return built_.get(doc_.scene, build); }
    double u() const { return built().flight ? built().flight->u_at(doc_.t, doc_.scene.timing) : 0.0; }
    CameraPose pose() const { return built().flight->path().pose(u(), doc_.scene.orientation); }
    bool selected() const { return editor_.selected_of(doc_.scene.points.size()).has_value(); }
    // x, y, z, yaw, pitch, roll of the selected key.
    double& key_value(int k) {
        const auto i = std::size_t(editor_.selected());
        return k < 3 ? doc_.scene.points[i][k] : doc_.scene.orientations[i][k - 3];
    }

    void add_key() {
        auto& pts = doc_.scene.points;
        auto& looks = doc_.scene.orientations;
        const std::size_t i = editor_.selected_or_last(pts.size());
        // Halfway to the next key, or as far again past the last one.
        const glm::dvec3 at = i + 1 < pts.size() ? 0.5 * (pts[i] + pts[i + 1]) : 2.0 * pts[i] - pts[i - 1];
        const glm::dvec3 bound(state::limits::kMaxCoordinate);
        pts.insert(pts.begin() + std::ptrdiff_t(i + 1), glm::clamp(at, -bound, bound));
        looks.insert(looks.begin() + std::ptrdiff_t(i + 1), looks[i]);
        editor_.select(int(i + 1));
    }
    void delete_key() {
        const std::size_t i = editor_.selected_or_last(doc_.scene.points.size());
        doc_.scene.points.erase(doc_.scene.points.begin() + std::ptrdiff_t(i));
        doc_.scene.orientations.erase(doc_.scene.orientations.begin() + std::ptrdiff_t(i));
        editor_.select(-1);
    }

    OrbitCamera view_{-62.0, 32.0, 16.0, glm::dvec3(0.0)};  // transient, like the selection
    OrbitDrag drag_;
    mutable Cached<CameraPathScene, Built> built_;
};

DemoDescriptor describe() {
    DemoDescriptor d{"camera-path", N_("Camera path"),
                     N_("A camera on a spline: Frenet and rotation-minimizing frames, slerp and squad against Euler angles"),
                     101, {}, {}, {}, {}};
    d.overlays = {{"frames", N_("Frames: forward, up, right"), 'e', true},
                  {"inset", N_("Inset: the view through the camera"), 'i', true},
                  {"compare", N_("Each rule's up vector at the camera"), 'c', false},
                  {"keys", N_("Keyed orientations at the keys"), 'k', true}};
    d.formulas = {R"(T = \frac{p'}{\lVert p' \rVert},\quad B = \frac{p' \times p''}{\lVert p' \times p'' \rVert},\quad N = B \times T)",
                  R"(r_L = r_i - \tfrac{2}{c_1}(v_1 \cdot r_i)\,v_1,\quad r_{i+1} = r_L - \tfrac{2}{c_2}(v_2 \cdot r_L)\,v_2)",
                  R"(\operatorname{slerp}(q_0, q_1; t) = \frac{\sin((1-t)\Omega)\,q_0 + \sin(t\Omega)\,q_1}{\sin \Omega},\quad \cos\Omega = q_0 \cdot q_1)",
                  R"(s_i = q_i \exp\!\Big(-\tfrac{1}{4}\big(\log(q_i^{-1} q_{i+1}) + \log(q_i^{-1} q_{i-1})\big)\Big))",
                  R"(\operatorname{squad}(t) = \operatorname{slerp}\big(\operatorname{slerp}(q_i, q_{i+1}; t), \operatorname{slerp}(s_i, s_{i+1}; t); 2t(1-t)\big))"};
    d.explanation =
        N_("A camera needs more than a path: at every moment it also needs a direction to look in and an up. "
           "Here the position runs along a Catmull-Rom spline through the keys, timed by arc length as in the "
           "keyframe demo, and the turning comes from one of five rules.\n\n"
           "Frenet: look along the tangent T = p'/|p'| and take the binormal B = p' × p'' / |p' × p''| as up. "
           "Where the path is straight p'' is parallel to p', the cross product vanishes and no frame exists; "
           "where a planar path changes from turning left to turning right, B jumps to the other side and the "
           "camera rolls upside down in one step. The frame also needs p'' to be continuous: a Catmull-Rom "
           "path is only C¹, so B jumps a little at every key (the spikes in the plot).\n\n"
           "Rotation-minimizing: start with the world's up and carry it along by two reflections per step "
           "(Wang et al., 2008): mirror in the plane halfway between two samples, then in the plane that sends "
           "the mirrored tangent onto the next tangent. The camera never spins about its view direction more "
           "than the path forces it to.\n\n"
           "Keyed looks: each key also holds a yaw, pitch and roll. As unit quaternions q (q and −q are the "
           "same turn, so each step takes the shorter arc) slerp turns between two keys at a constant rate; "
           "squad bends the arcs with extra control points sᵢ so the turning rate has no jump at a key. "
           "Interpolating the three angles one by one instead wobbles, and near pitch ±90° (gimbal lock) yaw "
           "and roll turn about the same axis, so a small turn can be written as huge angle changes and the "
           "camera swings round. The plot and the table measure each rule along the same flight.");
    d.presets = presets();
    return d;
}

}  // namespace

SPLINELAB_REGISTER_DEMO(CameraPathDemo, describe);
SPLINELAB_USE_EXERCISE_SUPPORT(camera_path_scene_support);

}  // namespace splinelab::ui
