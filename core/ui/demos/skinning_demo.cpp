// Skinning: a strip (an arm) follows 2 or 3 bones, each vertex moved by a
// weighted blend of the bones' rigid motions, the weights coloured. Linear
// blend skinning against dual-quaternion blending at the same pose, with the
// area each keeps; the bone angles are keyed over time.
#include <algorithm>
#include <cmath>
#include <numeric>
#include <tuple>

#include <imgui.h>

#include "chain_drawing.hpp"
#include "exercise/scene_support.hpp"
#include "i18n/translate.hpp"
#include "state/scenes/skinning.hpp"
#include "ui/function_plot.hpp"
#include "ui/handles.hpp"
#include "ui/scene_demo.hpp"
#include "ui/widgets.hpp"

namespace splinelab::ui {
namespace {

using Doc = state::SkinningDoc;
using MeshKey = std::tuple<std::vector<double>, double, int, double>;  // lengths, width, rows, falloff
namespace limits = state::limits;

enum Overlay : std::size_t { weight_colours, other_method, rest_pose, bones };

constexpr double kPi = 3.14159265358979323846;

// The strip as the exercise checks measure it (state::skinned_strip).
using Mesh = state::SkinnedStrip;

double total(const std::vector<double>& v) { return std::accumulate(v.begin(), v.end(), 0.0); }

Mesh build_mesh(const MeshKey& k) {
    state::SkinningScene scene;
    std::tie(scene.lengths, scene.width, scene.rows, scene.falloff) = k;
    return state::skinned_strip(scene);
}

class SkinningDemo final : public SceneDemo<Doc> {
public:
    SkinningDemo() {
        doc_.scene.keys = {{0, {0, 0}}, {2, {0, 130}}, {4, {0, 0}}};
        doc_.time = 2.0;
        bind({"method", N_("Blending"), ControlKind::choice, 0, 1, 1, {N_("Linear blend (LBS)"), N_("Dual quaternion")},
              N_("Average the moved points (LBS) or the rigid motions (dual quaternions)."), 'm'}, doc_.scene.method);
        bind({"falloff", N_("Weight falloff"), ControlKind::slider, 0, limits::kMaxSkinFalloff, 0.01, {},
              N_("Half-width of the blend at a joint, as a fraction of the shorter bone; 0 is a hard split.")},
             doc_.scene.falloff);
        bind({"width", N_("Arm half-width"), ControlKind::slider, 0.1, 1.5, 0.05, {}, N_("How thick the strip is.")},
             doc_.scene.width);
        bind({"rows", N_("Vertex rows"), ControlKind::integer, double(limits::kMinSkinRows), 120, 1, {},
              N_("Rows of three vertices along the strip.")}, doc_.scene.rows);
        add_control({"bones", N_("Bones"), ControlKind::integer, double(limits::kMinSkinBones), double(limits::kMaxSkinBones),
                     1, {}, N_("Two or three bones; the arm keeps its length.")},
                    [this] { return double(doc_.scene.lengths.size()); }, [this](double v) { set_bones(std::size_t(v)); });
        add_button("key", N_("Key this pose"), N_("Stores the bone angles as a key at the current time."), 'k', {},
                   [this] { set_key(pose()); });
        add_button("delete_key", N_("Delete key"), N_("Deletes the key nearest to the current time (one stays)."), 'x',
                   [this] { return doc_.scene.keys.size() > 1; }, [this] { delete_key(); });
        declare_clock(&Doc::time, &Doc::duration);
        declare_handles({{"J", N_("joint"), {}}});
    }

    void panel(Canvas& canvas, const Overlays&) override {
        const auto& lengths = doc_.scene.lengths;
        const double f = doc_.scene.falloff * *std::min_element(lengths.begin(), lengths.end());
        PlotSpec spec{i18n::tr("Bone weights wⱼ(x) along the arm at rest"), 0, total(lengths), 0, 1.05, int(lengths.size()), 240,
                      -1, false, -1};
        function_plot(spec, [&](int j, double x) { return falloff_weights({{x, 0}}, lengths, f)[0][std::size_t(j)]; },
                      canvas.theme(), canvas.ui_scale(), 90.0f * canvas.ui_scale());
        ImGui::PushTextWrapPos(0.0f);
        fitting_text(i18n::tr("Drag a joint to pose the arm: it keys the pose at the current time."), true);
        ImGui::PopTextWrapPos();
    }

    std::vector<ResultTable> tables() const override {
        const Mesh& m = mesh();
        const auto motions = bone_motions(doc_.scene.lengths, state::to_radians(pose()));
        using i18n::tr;
        using i18n::trc;
        ResultTable area{"area", tr("Area of the strip in this pose"),
                         {trc("table column", "Blend"), trc("table column", "area"), trc("table column", "of rest")}, {}};
        // TRANSLATORS: the row of the rest pose (the arm lying straight).
        area.rows.push_back({trc("table row", "rest"), format_cell(m.rest_area, "%.3f"), "100%"});
        for (auto method : {SkinningMethod::LinearBlend, SkinningMethod::DualQuaternion}) {
            const double a = mesh_area(skin_vertices(m.strip.rest, m.weights, motions, method), m.strip.triangles);
            area.rows.push_back({method == SkinningMethod::LinearBlend ? tr("linear blend") : tr("dual quaternion"),
                                 format_cell(a, "%.3f"), format_cell(100.0 * a / m.rest_area, "%.1f%%")});
        }
        ResultTable angles{"bones", tr("Bone angles now (keyed)"),
                           {trc("table column", "Bone"), trc("table column", "length"), trc("table column", "angle")}, {}};
        const auto p = pose();
        for (std::size_t j = 0; j < p.size(); ++j)
            angles.rows.push_back({"B" + std::to_string(j), format_cell(doc_.scene.lengths[j], "%.2f"),
                                   format_cell(p[j], "%.1f°")});
        return {area, angles};
    }

    void draw(Canvas& canvas, const Overlays& ov) override {
        clamp_parameter();
        const auto& s = doc_.scene;
        std::vector<glm::dvec2> joints = posed_joints(s.lengths, state::to_radians(pose()));
        std::vector<glm::dvec2> tips(joints.begin() + 1, joints.end());
        if (editor_.update(canvas, tips, EditorOptions::drag_only()).moved && editor_.active() >= 0)
            pose_bone(std::size_t(editor_.active()), tips[std::size_t(editor_.active())]);
        const Mesh& m = mesh();
        const auto motions = bone_motions(s.lengths, state::to_radians(pose()));
        const auto posed = skin_vertices(m.strip.rest, m.weights, motions, s.method);
        const Theme& th = canvas.theme();
        const float px = canvas.ui_scale();
        if (ov[rest_pose]) canvas.dashed_polyline(strip_outline(m.strip, m.strip.rest), th.polygon, 1.2f * px, 5.0f * px);
        for (const auto& t : m.strip.triangles) {
            ImU32 fill = with_alpha(th.curve, 0.25f);
            if (ov[weight_colours]) fill = weight_colour(th, m.weights, t);
            canvas.filled_convex({posed[t[0]], posed[t[1]], posed[t[2]]}, fill);
        }
        canvas.polyline(strip_outline(m.strip, posed), th.curve, 2.5f * px);
        if (ov[other_method]) {
            const auto other = s.method == SkinningMethod::LinearBlend ? SkinningMethod::DualQuaternion : SkinningMethod::LinearBlend;
            canvas.dashed_polyline(strip_outline(m.strip, skin_vertices(m.strip.rest, m.weights, motions, other)),
                                   th.marker, 1.8f * px, 6.0f * px);
        }
        joints = posed_joints(s.lengths, state::to_radians(pose()));
        if (ov[bones]) draw_chain(canvas, joints, with_alpha(th.text, 0.6f), 3.0f * px);
        draw_handles(canvas, {joints.begin() + 1, joints.end()}, editor_, {"J", 0, 10, {8, -8}});
    }

    std::vector<glm::dvec2> handles(const Overlays&) const override {
        const auto joints = posed_joints(doc_.scene.lengths, state::to_radians(pose()));
        return {joints.begin() + 1, joints.end()};
    }

private:
    std::string describe_scene(const Overlays&) const override {  // the area table: rest, linear blend, dual quaternion
        const auto t = tables().front().rows;
        // TRANSLATORS: {linear} and {dual} are percentages such as 87.5%: the area each blend keeps.
        return i18n::format(i18n::tr("Area kept: linear blend {linear}, dual quaternions {dual} of the rest area."),
                            {{"linear", t[1][2]}, {"dual", t[2][2]}});
    }

    Result<Doc> read(const state::Json& fields) const override { return state::read_skinning(fields); }
    state::Json write(const Doc& doc) const override { return state::write_skinning(doc); }

    const Mesh& mesh() const {
        const auto& s = doc_.scene;
        return mesh_.get(MeshKey{s.lengths, s.width, s.rows, s.falloff}, build_mesh);
    }
    // The bone angles (degrees) the keys give at the current time.
    std::vector<double> pose() const { return evaluate_keyed_poses(doc_.scene.keys, doc_.time); }
    void set_key(std::vector<double> angles) {
        doc_.scene.keys = with_pose_key(doc_.scene.keys, {doc_.time, std::move(angles)}, limits::kMaxAnimationKeys);
    }

    // Bone j turns so that its tip follows the dragged handle (free joints, base at the origin).
    void pose_bone(std::size_t j, glm::dvec2 target) {
        KinematicChain arm{{0, 0}, {}};
        for (double l : doc_.scene.lengths) arm.links.push_back({l, -kPi, kPi});
        auto rad = state::to_radians(pose());
        rad[j] = aim_link(arm, rad, j, target);
        set_key(state::to_degrees(rad));
    }

    void delete_key() {
        auto& keys = doc_.scene.keys;
        if (keys.size() <= 1) return;
        const auto nearest = std::min_element(keys.begin(), keys.end(), [&](const KeyedPose& a, const KeyedPose& b) {
            return std::abs(a.time - doc_.time) < std::abs(b.time - doc_.time);
        });
        keys.erase(nearest);
    }

    // Bones change: the arm keeps its total length, each key keeps its first angles.
    void set_bones(std::size_t n) {
        auto& s = doc_.scene;
        const double length = total(s.lengths);
        s.lengths.assign(n, length / double(n));
        for (auto& k : s.keys) k.values.resize(n, 0.0);
    }

    // A triangle's colour: its vertices' mean weights mixing the bones' colours.
    static ImU32 weight_colour(const Theme& th, const std::vector<std::vector<double>>& w, const std::array<std::size_t, 3>& t) {
        ImVec4 c{0, 0, 0, 0.55f};
        for (std::size_t j = 0; j < w[t[0]].size(); ++j) {
            const float wj = float((w[t[0]][j] + w[t[1]][j] + w[t[2]][j]) / 3.0);
            const ImVec4 b = ImGui::ColorConvertU32ToFloat4(th.series_color(int(j)));
            c.x += wj * b.x, c.y += wj * b.y, c.z += wj * b.z;
        }
        return ImGui::ColorConvertFloat4ToU32(c);
    }

    mutable Cached<MeshKey, Mesh> mesh_;
};

DemoDescriptor describe() {
    DemoDescriptor d{"skinning", N_("Skinning"), N_("An arm mesh driven by bones: linear blend against dual-quaternion blending"),
                     103, {}, {}, {}, {}};
    d.overlays = {{"weights", N_("Weights as colour"), 'w', true},
                  {"other", N_("The other blend's outline"), 'o', true},
                  {"rest", N_("Rest pose"), 'r', false},
                  {"bones", N_("Bones"), 'j', true}};
    d.formulas = {R"(T_j(x) = p_j + R(\varphi_j)\,(x - s_j),\qquad \textstyle\sum_j w_j(x) = 1)",
                  R"(\text{LBS: } x' = \sum_j w_j\,T_j(x))",
                  R"(\text{DQS: } \hat q = \frac{\sum_j w_j \hat q_j}{\lVert \sum_j w_j \hat q_j \rVert},\qquad x' = \hat q(x))"};
    d.explanation =
        N_("A skeleton drives a surface. Each bone carries a rigid motion Tⱼ from the rest pose (the arm lying "
           "along x) to the current pose, and each vertex of the skin gets one weight per bone, telling how much "
           "that bone pulls it. Here the weights come from a falloff: near a joint a smooth step hands the vertex "
           "from one bone to the next, and the weights always add up to 1 (colour shows them).\n\n"
           "Linear blend skinning moves the vertex by every bone and averages the results. Away from the joints "
           "that is rigid, but where two bones share a vertex the average of two rotations is not a rotation: at "
           "a strong bend the inside of the elbow caves in and the arm loses area (see the table).\n\n"
           "Dual-quaternion skinning averages the motions instead of the points. A rigid motion is written as a "
           "unit dual quaternion (in the plane: the half-angle rotation and a translation part), the weighted sum "
           "is normalised back to a unit one, and that single rigid motion moves the vertex. The elbow keeps its "
           "thickness. The bone angles are keyed over time: drag a joint to key a pose, press Play.");
    const auto preset = [](const char* name, std::vector<double> lengths, state::Json keys, double time, double falloff,
                           const char* method) {
        return Preset{name, {{"lengths", lengths}, {"keys", keys}, {"time", time}, {"falloff", falloff},
                             {"method", method}, {"duration", 4}, {"rows", 41}, {"width", 0.5}}};
    };
    const auto bend = [](double a) {
        return state::Json{{{"time", 0}, {"angles", {0, 0}}}, {{"time", 2}, {"angles", {0, a}}}, {{"time", 4}, {"angles", {0, 0}}}};
    };
    d.presets = {preset(N_("Elbow at 120°, linear blend: the elbow collapses"), {3, 3}, bend(120), 2, 0.27, "linear"),
                 preset(N_("Elbow at 120°, dual quaternions"), {3, 3}, bend(120), 2, 0.27, "dual-quaternion"),
                 preset(N_("Bend of 150°, wide falloff"), {3, 3}, bend(150), 2, 0.4, "linear"),
                 preset(N_("Hard weights: falloff 0"), {3, 3}, bend(90), 2, 0.0, "linear"),
                 preset(N_("Three bones, a curl"), {2.5, 2, 1.5},
                        {{{"time", 0}, {"angles", {0, 0, 0}}}, {{"time", 2}, {"angles", {10, 80, 70}}},
                         {{"time", 4}, {"angles", {-10, 20, 10}}}},
                        2, 0.3, "linear")};
    return d;
}

}  // namespace

SPLINELAB_REGISTER_DEMO(SkinningDemo, describe);
SPLINELAB_USE_EXERCISE_SUPPORT(skinning_scene_support);

}  // namespace splinelab::ui
