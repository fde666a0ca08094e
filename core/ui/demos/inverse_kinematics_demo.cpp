// Inverse kinematics: a planar chain with joint limits reaches for a draggable goal, by cyclic
// coordinate descent or damped least squares, one iteration at a time or to convergence. Animated by
// keyed joint angles (forward kinematics between keys) or by a goal on a spline (IK every frame).
#include <algorithm>
#include <cmath>

#include "exercise/scene_support.hpp"
#include "i18n/translate.hpp"
#include "math/keyframe_motion.hpp"
#include "chain_drawing.hpp"
#include "state/scenes/inverse_kinematics.hpp"
#include "ui/handles.hpp"
#include "ui/scene_demo.hpp"
#include "ui/demos/motion_drawing.hpp"

namespace splinelab::ui {
namespace {

using state::IkAnimation;
using Doc = state::InverseKinematicsDoc;
using PathKey = std::pair<std::vector<glm::dvec2>, double>;  // the goal path's keys and duration

enum Overlay : std::size_t { reach, limits, jacobian, path };

constexpr double kPi = 3.14159265358979323846;
constexpr double kShownDamping = 2.0;  // the slider's range; the state format allows up to kMaxIkDamping

// The goal's motion: a Catmull-Rom path through the keys at constant speed (the keyframe demo's timing).
std::optional<anim::KeyframeMotion> goal_motion(const PathKey& key) {
    auto m = anim::KeyframeMotion::build(key.first, anim::Interpolation::CatmullRom, anim::Timing::ArcLength, key.second);
    return m ? std::optional<anim::KeyframeMotion>(std::move(m).value()) : std::nullopt;
}

class InverseKinematicsDemo final : public SceneDemo<Doc> {
public:
    InverseKinematicsDemo() {
        doc_.scene.links = {{2.0, -180, 180}, {1.6, -150, 150}, {1.2, -150, 150}};
        doc_.scene.angles = {30, 40, 30};
        doc_.scene.goal = {1.5, 2.5};
        bind({"method", N_("Method"), ControlKind::choice, 0, 1, 1, {N_("CCD"), N_("Damped least squares")},
              N_("Cyclic coordinate descent turns one joint at a time; DLS moves all joints along the Jacobian."), 'm'},
             doc_.scene.method);
        bind({"damping", N_("damping λ"), ControlKind::slider, 0, kShownDamping, 0.05, {},
              N_("Damping of least squares: 0 is the pseudo-inverse, which jumps near a straight chain.")}, doc_.scene.damping)
            .enabled = [this] { return doc_.scene.method == IkMethod::DampedLeastSquares; };
        bind({"iterations", N_("Iterations per solve"), ControlKind::integer, 1, 200, 1, {},
              N_("The budget of one solve (a drag or a frame solves once).")}, doc_.scene.iterations);
        add_control({"links", N_("Links"), ControlKind::integer, double(state::limits::kMinChainLinks),
                     double(state::limits::kMaxChainLinks), 1, {}, N_("How many links the chain has.")},
                    [this] { return double(doc_.scene.links.size()); }, [this](double v) { set_links(std::size_t(v)); });
        bind({"follow", N_("Solve while the goal moves"), ControlKind::checkbox, 0, 1, 1, {},
              N_("Off: the goal moves alone, and Step runs one iteration."), 'c'}, doc_.scene.follow);
        add_button("step", N_("Step"), N_("Runs one iteration of the method."), 'n', {}, [this] { run(1); });
        add_button("solve", N_("Solve"), N_("Iterates until the goal is reached or the budget is spent."), 's', {},
                   [this] { run(doc_.scene.iterations); });
        add_control({"animation", N_("Animation"), ControlKind::choice, 0, 2, 1,
                     {N_("Off"), N_("Keyed joint angles"), N_("Goal on a spline")},
                     N_("Keyed angles: forward kinematics between poses. Goal on a spline: IK every frame."), 'a'},
                    [this] { return double(doc_.scene.animation); },
                    [this](double v) { set_animation(IkAnimation(int(v))); });
        add_button("key", N_("Key this pose"), N_("Stores the pose as a key at the current time."), 'k', {}, [this] { key_pose(); });
        declare_clock(&Doc::time, &Doc::duration);
        declare_handles({{"goal", N_("goal"), [](const Overlays&) { return std::size_t(1); }},
                         {"base", N_("base"), [](const Overlays&) { return std::size_t(1); }},
                         {"J", N_("joint"), [this](const Overlays&) { return doc_.scene.links.size(); }},
                         {"K", N_("path key"), {}}});
    }

    void panel(Canvas& canvas, const Overlays&) override { plot_residuals(canvas, last_.residuals); }

    std::vector<ResultTable> tables() const override {
        using i18n::tr;
        using i18n::trc;
        ResultTable solve{"solve", tr("The last solve"), {"", trc("table column", "value")}, {}};
        solve.rows = {{trc("table row", "method"),
                       doc_.scene.method == IkMethod::DampedLeastSquares ? tr("damped least squares") : tr("CCD")},
                      {trc("table row", "iterations"), std::to_string(last_.iterations)},
                      {trc("table row", "residual |g − e|"), format_cell(residual(), "%.3g")},
                      {trc("table row", "goal"), reach_text()}};
        ResultTable joints{"joints", tr("Joint angles (degrees)"),
                           {trc("table column", "Joint"), trc("table column", "angle"), trc("table column", "min"),
                            trc("table column", "max")},
                           {}};
        for (std::size_t i = 0; i < doc_.scene.links.size(); ++i)
            joints.rows.push_back({"J" + std::to_string(i), format_cell(doc_.scene.angles[i], "%.1f"),
                                   format_cell(doc_.scene.links[i].min_degrees, "%.0f"), format_cell(doc_.scene.links[i].max_degrees, "%.0f")});
        return {solve, joints};
    }

    void draw(Canvas& canvas, const Overlays& ov) override {
        auto& s = doc_.scene;
        std::vector<glm::dvec2> pts = handles({});
        const std::size_t n = s.links.size();
        const auto active = std::size_t(editor_.update(canvas, pts, EditorOptions::drag_only()).moved ? editor_.active() : -1);
        if (active == 1) s.base = pts[1];
        if (active >= 2 && active < n + 2) turn_link(active - 2, pts[active]);
        s.goal = pts[0];
        std::copy(pts.begin() + std::ptrdiff_t(n + 2), pts.end(), s.path.begin());
        clamp_parameter();
        const auto& motion = motion_.get({s.path, doc_.duration}, goal_motion);
        if (s.animation == IkAnimation::goal_path && motion) s.goal = motion->position(doc_.time);
        if (s.animation == IkAnimation::keyed_angles)
            s.angles = state::to_degrees(clamp_to_limits(chain(), state::to_radians(evaluate_keyed_poses(s.poses, doc_.time))));
        else if (s.follow && (s.animation == IkAnimation::goal_path || !solved_for_ || s.goal != *solved_for_)) run(s.iterations);

        const Theme& th = canvas.theme();
        const float px = canvas.ui_scale();
        const KinematicChain c = chain();
        const auto joints = forward_kinematics(c, state::to_radians(s.angles));
        if (ov[reach]) canvas.dashed_polyline(arc_points(s.base, chain_reach(c), 0, 2 * kPi), th.polygon, 1.5f * px, 6.0f * px);
        if (ov[path] && s.animation == IkAnimation::goal_path && motion)
            motion::draw_path(canvas, *motion, th.series_color(2), 2.0f * px, 400);
        if (ov[path] && s.animation == IkAnimation::keyed_angles) draw_keyed_poses(canvas, c, s.poses, doc_.duration);
        const std::vector<double> rad = state::to_radians(s.angles);
        if (ov[limits]) draw_joint_limits(canvas, c, rad, joints);
        draw_chain(canvas, joints, th.curve, 6.0f * px);
        if (ov[jacobian])
            for (const auto& col : chain_jacobian(c, rad))
                canvas.arrow(joints.back(), joints.back() + 0.25 * col, th.tangent, 1.5f * px);
        if (s.animation == IkAnimation::keyed_angles) return;
        if (residual() > 1e-6) canvas.dashed_polyline({joints.back(), s.goal}, th.marker, 1.5f * px, 5.0f * px);
        draw_handle(canvas, s.goal, handle_state(editor_, 0), shortfall() > 0 ? i18n::tr("goal: out of reach") : i18n::tr("goal"));
        draw_handles(canvas, {joints.begin() + 1, joints.end()}, editor_, {"J", 2, 0, {8, -8}});
        draw_handle(canvas, s.base, handle_state(editor_, 1), i18n::tr("base"));
        if (s.animation == IkAnimation::goal_path)
            draw_handles(canvas, s.path, editor_, {"K", int(joints.size()) + 1, 40, {8, -8}});
    }

    // The goal, the base, the joints after it (drag: forward kinematics), then the path's keys.
    std::vector<glm::dvec2> handles(const Overlays&) const override {
        const auto& s = doc_.scene;
        std::vector<glm::dvec2> pts = forward_kinematics(chain(), state::to_radians(s.angles));
        pts.insert(pts.begin(), s.goal);
        if (s.animation == IkAnimation::goal_path) pts.insert(pts.end(), s.path.begin(), s.path.end());
        return pts;
    }

private:
    std::string describe_scene(const Overlays&) const override {
        const std::size_t links = doc_.scene.links.size();
        std::string reach;
        if (shortfall() > 0)
            // TRANSLATORS: {count} links of the chain; {distance} how far beyond its reach the goal lies.
            reach = i18n::format(i18n::trn("{count} link; the goal is out of reach by {distance}.",
                                           "{count} links; the goal is out of reach by {distance}.", links),
                                 {{"count", links}, {"distance", format_cell(shortfall(), "%.2f")}});
        else
            // TRANSLATORS: {count} is the number of links of the chain.
            reach = i18n::format(i18n::trn("{count} link; the goal is within reach.", "{count} links; the goal is within reach.", links),
                                 {{"count", links}});
        const int iterations = last_.iterations;
        // TRANSLATORS: {count} iterations of the IK method, {residual} the tip's distance from the goal.
        const char* solve = i18n::trn("The last solve took {count} iteration, residual {residual}.",
                                      "The last solve took {count} iterations, residual {residual}.",
                                      static_cast<unsigned long long>(std::max(iterations, 0)));
        return reach + " " + i18n::format(solve, {{"count", iterations}, {"residual", format_cell(residual(), "%.3g")}});
    }
    Result<Doc> read(const state::Json& fields) const override { return state::read_inverse_kinematics(fields); }
    state::Json write(const Doc& doc) const override { return state::write_inverse_kinematics(doc); }
    void loaded() override { SceneDemo::loaded(); last_ = {}; solved_for_.reset(); }

    KinematicChain chain() const { return state::make_chain(doc_.scene); }
    // How far the goal lies beyond the reach (0 within it): the least residual any pose can leave.
    double shortfall() const { return std::max(0.0, glm::length(doc_.scene.goal - doc_.scene.base) - chain_reach(chain())); }
    std::string reach_text() const {
        // TRANSLATORS: a table cell about the goal; {distance} is how far beyond the chain's reach it lies.
        return shortfall() > 0 ? i18n::format(i18n::tr("out of reach by {distance}"), {{"distance", format_cell(shortfall(), "%.2f")}})
                               : std::string(i18n::tr("within reach"));
    }
    double residual() const {
        return glm::length(doc_.scene.goal - end_effector(chain(), state::to_radians(doc_.scene.angles)));
    }

    // `budget` iterations at most, from the current pose.
    void run(int budget) {
        auto& s = doc_.scene;
        const IkOptions opt{s.method, s.damping, budget, 1e-10};
        last_ = solve_ik(chain(), state::to_radians(s.angles), s.goal, opt);
        s.angles = state::to_degrees(last_.angles);
        solved_for_ = s.goal;
    }

    // Forward kinematics by hand: link i turns to point at `target`; no solve until the goal moves.
    void turn_link(std::size_t i, glm::dvec2 target) {
        auto rad = state::to_radians(doc_.scene.angles);
        rad[i] = aim_link(chain(), rad, i, target);
        doc_.scene.angles = state::to_degrees(rad);
        solved_for_ = doc_.scene.goal;
    }

    void set_links(std::size_t n) {
        auto& s = doc_.scene;
        s.links.resize(n, {1.0, -150.0, 150.0});
        s.angles.resize(n, 0.0);
        s.poses.clear();
        if (s.animation == IkAnimation::keyed_angles) s.animation = IkAnimation::off;
    }

    void set_animation(IkAnimation a) {
        auto& s = doc_.scene;
        if (a == IkAnimation::keyed_angles && s.poses.empty()) key_pose();
        if (a == IkAnimation::goal_path && s.path.size() < 2)
            for (int k = 0; k < 5; ++k)
                s.path.push_back(s.goal + 1.2 * glm::dvec2(std::cos(1.3 * k) - 1.0, std::sin(1.3 * k)));
        s.animation = a;
    }

    // The pose at the current time becomes a key (replacing one at that time).
    void key_pose() {
        doc_.scene.poses = with_pose_key(doc_.scene.poses, {doc_.time, doc_.scene.angles}, state::limits::kMaxAnimationKeys);
    }

    IkResult last_;
    std::optional<glm::dvec2> solved_for_;  // the goal of the last solve; none after a load
    mutable Cached<PathKey, std::optional<anim::KeyframeMotion>> motion_;
};

DemoDescriptor describe() {
    DemoDescriptor d{"inverse-kinematics", N_("Inverse kinematics"),
                     N_("A joint chain reaches for a goal: CCD or damped least squares, keyed angles or a goal on a spline"),
                     102, {}, {}, {}, {}};
    d.overlays = {{"reach", N_("Reach circle"), 'e', true},
                  {"limits", N_("Joint limits"), 'l', true},
                  {"jacobian", N_("Jacobian columns ∂e/∂aᵢ"), 'j', false},
                  {"path", N_("Animation path"), 't', true}};
    d.formulas = {
        R"(p_{i+1} = p_i + l_i\,(\cos\varphi_i, \sin\varphi_i),\qquad \varphi_i = a_0 + \dots + a_i)",
        R"(\frac{\partial e}{\partial a_i} = (e - p_i)^{\perp},\qquad (x, y)^{\perp} = (-y, x))",
        R"(\Delta a = J^{\mathsf T}\,(J J^{\mathsf T} + \lambda^2 I)^{-1}\,(g - e))"};
    d.explanation =
        N_("A character's limb is a chain of transformations: each joint turns everything after it. Forward "
           "kinematics adds up the joint angles down the chain and walks the links to the tip e. Animating by "
           "keying those angles is direct but tedious: to put a hand on a cup you must find every angle yourself.\n\n"
           "Inverse kinematics turns the question around: you place the goal g and a numerical method searches "
           "angles that bring e onto it. Cyclic coordinate descent visits the joints from the tip to the base and "
           "turns each one so that its joint, the tip and the goal line up, then clamps it to its limits. Damped "
           "least squares linearises instead: turning joint i moves the tip perpendicular to e − pᵢ, which gives "
           "the Jacobian J, and one step solves J·Δa ≈ g − e in the least-squares sense. The damping λ keeps the "
           "step small where J loses rank, as when the chain is straight.\n\n"
           "A goal beyond the reach has no solution: the best the chain can do is point at it. Animate with keyed "
           "angles (each angle a spline over time, so the tip wanders between the keys) or move the goal along a "
           "spline and solve every frame (the tip follows the path exactly, wherever it is reachable).");
    // A preset: links of `lengths` limited to +-limit degrees, and its own fields.
    const auto preset = [](const char* name, std::initializer_list<double> lengths, double limit, state::Json f) {
        f["links"] = state::Json::array();
        for (double l : lengths) f["links"].push_back({{"length", l}, {"min", -limit}, {"max", limit}});
        return Preset{name, f};
    };
    const state::Json poses = {{{"time", 0}, {"angles", {20, 30, 30}}}, {{"time", 2}, {"angles", {80, -60, 40}}},
                               {{"time", 4}, {"angles", {20, 30, 30}}}};
    d.presets = {
        preset(N_("Three links, damped least squares"), {2, 1.6, 1.2}, 150, {{"angles", {30, 40, 30}}, {"goal", {1.5, 2.5}}}),
        preset(N_("Cyclic coordinate descent, tight limits"), {1.5, 1.5, 1.2, 1.0}, 60, {{"goal", {1.0, 3.0}}, {"method", "ccd"}}),
        preset(N_("Unreachable goal, small damping"), {2, 1.6, 1.2}, 150,
               {{"angles", {10, 0, 0}}, {"goal", {6.5, 3.0}}, {"damping", 0.05}}),
        preset(N_("Step by step"), {1.5, 1.2, 1.0, 0.8, 0.6}, 180,
               {{"angles", {90, 0, 0, 0, 0}}, {"goal", {3.0, -1.0}}, {"follow", false}, {"iterations", 40}}),
        preset(N_("Keyed joint angles"), {2, 1.6, 1.2}, 150, {{"animation", "keyed-angles"}, {"time", 1.0}, {"poses", poses}}),
        preset(N_("Goal on a spline, IK every frame"), {2, 1.6, 1.2}, 150,
               {{"animation", "goal-path"}, {"duration", 6}, {"time", 0.5}, {"angles", {30, 40, 30}},
                {"path", {{2.5, 0.5}, {3.0, 2.5}, {0.5, 3.5}, {-2.0, 2.0}, {-1.0, 0.5}}}})};
    return d;
}

}  // namespace

SPLINELAB_REGISTER_DEMO(InverseKinematicsDemo, describe);
SPLINELAB_USE_EXERCISE_SUPPORT(inverse_kinematics_scene_support);

}  // namespace splinelab::ui
