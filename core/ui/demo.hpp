// What a demo is. Like a sokol sample's descriptor, a DemoDescriptor says
// what the demo is as data (id, title, order, explanation, formulas,
// presets, overlays); the Demo instance declares its controls and key
// commands bound to its state, and draws. The shell makes everything else
// from those declarations: the panel, the help overlay, the keyboard map, the
// state document's envelope and overlays, undo, and the page's mirror. A demo
// is one file in core/ui/demos/ that registers itself with
// SPLINELAB_REGISTER_DEMO; the platform code never names a demo.
#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <glm/glm.hpp>

#include "canvas.hpp"
#include "control.hpp"
#include "i18n/translate.hpp"  // N_ for the declarations' texts
#include "math/orbit_camera.hpp"
#include "math/piecewise_curve.hpp"
#include "math/result.hpp"
#include "overlays.hpp"
#include "result_table.hpp"
#include "state/json_fields.hpp"

namespace splinelab::ui {

// A named scene, as the demo's state fields (without the envelope).
struct Preset {
    std::string name;
    state::Json fields;
};

// The texts are English, marked N_ for the catalogs; the shell translates
// what it shows (the title, the explanation, the presets' names).
struct DemoDescriptor {
    std::string id;       // also the page name: <id>.html
    std::string title;
    std::string summary;  // one line for the gallery
    int order = 0;        // gallery position, following the lectures
    // A few paragraphs in our own words for the explanation panel (plain
    // UTF-8: the font has Greek, sub/superscripts and math symbols).
    std::string explanation;
    // The key formulas in LaTeX, for the demo's web page (MathML at build time).
    std::vector<std::string> formulas;
    std::vector<Preset> presets;
    // In the order a presenter reveals them; the App owns the values.
    OverlaySpecs overlays;
};

// A key of the demo's own (split, elevate, cycle a joint...), beside those
// of its controls and overlays.
struct KeyCommand {
    char key;
    std::string label;
    std::function<void()> run;
};

// Names and roles of the draggable points, as data: handles(overlays) lists
// the groups in order, `count` points each ("P0, P1, ..." control points,
// then "m0, m1, ..." tangent handles). The last group takes whatever is
// left, so a demo with one kind of point declares one group without a count.
struct HandleGroup {
    std::string prefix;  // "P": names P0, P1, ...
    std::string role;    // "control point", "tangent handle", "keyframe"
    std::function<std::size_t(const Overlays&)> count;  // empty: the rest
};

// The points of a 3D scene in its own coordinates (the state's), in the
// order of handles(), which are only their projections for the mouse; and the
// view they are seen through, which the arrow keys follow (app_access.cpp).
struct ScenePoints {
    std::vector<glm::dvec3> points;
    OrbitCamera view;
};

// Where a demo's points are, as a screen reader says them: a 3D scene's own
// (x, y, z), else the handles' (x, y).
struct PointPlaces {
    std::vector<glm::dvec2> handles;  // empty for a 3D scene
    std::optional<ScenePoints> scene;
    std::size_t size() const { return scene ? scene->points.size() : handles.size(); }
    std::string spoken(std::size_t i) const;
};

class Demo {
public:
    Demo() = default;
    Demo(const Demo&) = delete;  // the controls' bindings point into this instance
    Demo& operator=(const Demo&) = delete;
    virtual ~Demo() = default;

    // Interaction and drawing on the canvas, once per frame.
    virtual void draw(Canvas& canvas, const Overlays& overlays) = 0;
    // Custom panel widgets (plots, tables, editors) below the declared controls.
    virtual void panel(Canvas& /*panel_canvas*/, const Overlays& /*overlays*/) {}
    // Time-based updates (play buttons); dt in seconds.
    virtual void advance(double /*dt*/) {}

    // The demo's fields in the state format (docs/state-format.md), without
    // the "version"/"demo" envelope and "overlays", which the App adds.
    virtual state::Json save() const = 0;
    // On error the demo keeps its previous state. The state reader decides
    // what is valid (core/state); a demo refuses only what it refuses.
    virtual Result<void> load(const state::Json& fields) = 0;
    // Why the last successful load() shows the document otherwise than it is
    // written (a field its mode does not use, a parameter past the curve's
    // end), in whole translated sentences, for the App's notice; "" when it
    // shows it as written.
    virtual std::string load_notice() const { return {}; }

    // Draggable points in world coordinates: for fit-to-view and for tests
    // that need to know where to press.
    virtual std::vector<glm::dvec2> handles(const Overlays& overlays) const = 0;
    // A 3D scene's points, which the description, the announcements and the
    // mirror say instead of the handles' projections; nothing in 2D.
    virtual std::optional<ScenePoints> scene_points() const { return std::nullopt; }
    // Puts scene point i (checked by the caller) at p; the error of the
    // demo's state reader, and no change, if the scene would not be valid.
    virtual Result<void> move_scene_point(std::size_t /*i*/, glm::dvec3 /*p*/) {
        return make_error(ErrorCode::invalid, N_("this scene has no 3D points"));
    }
    // Where the points are, for the sentences that say it.
    PointPlaces point_places(const Overlays& overlays) const;

    // The curve whose joints the continuity inspector measures, or nothing
    // (no joints, or a degenerate configuration).
    virtual std::optional<PiecewiseCurve<glm::dvec2>> inspected_curve() const { return std::nullopt; }

    // Results as data (a basis matrix, differences, basis values at u): the
    // panel shows them after panel(), the page mirrors them as HTML tables.
    virtual std::vector<ResultTable> tables() const { return {}; }

    // The name ("P2") and role ("control point") of handles(overlays)[i],
    // from the declared handle groups (default: P0, P1, ... control points).
    virtual std::string handle_name(std::size_t i, const Overlays& overlays) const;
    virtual std::string handle_role(std::size_t i, const Overlays& overlays) const;

    // A few sentences about the scene now, computed from the state and the
    // math (interactive description: the explanation panel, the page's live
    // text): its points, scene_sentences, the point at the parameter and the
    // curve's joints. `demo_id` is the id the demo is registered under.
    std::string describe(const Overlays& overlays, const std::string& demo_id) const;
    // What the demo's idea adds (degree, knots, convex hull...): its own
    // describe_scene, else what core/ui/scene_description.hpp computes for
    // its id from the saved state and the math.
    std::string scene_sentences(const Overlays& overlays, const std::string& demo_id) const;

    // The curve played as sound by the audio trace; default: the inspected curve.
    virtual std::optional<PiecewiseCurve<glm::dvec2>> traced_curve() const { return inspected_curve(); }

    // The curve parameter control (t or u) declared by the demo, or null.
    const Control* parameter_control() const {
        return parameter_control_ < controls_.size() ? &controls_[parameter_control_] : nullptr;
    }
    Control* parameter_control() {
        return parameter_control_ < controls_.size() ? &controls_[parameter_control_] : nullptr;
    }

    Controls& controls() { return controls_; }
    const Controls& controls() const { return controls_; }
    // How many controls the panel draws before the demo's own panel (all by default).
    std::size_t panel_position() const { return panel_position_; }
    const std::vector<KeyCommand>& commands() const { return commands_; }

protected:
    Control& add_control(ControlSpec spec, std::function<double()> get, std::function<void(double)> set) {
        controls_.push_back(Control{std::move(spec), std::move(get), std::move(set), {}, {}, {}});
        return controls_.back();
    }
    void add_command(char key, std::string label, std::function<void()> run) {
        commands_.push_back({key, std::move(label), std::move(run)});
    }
    void declare_handles(std::vector<HandleGroup> groups) { handle_groups_ = std::move(groups); }
    // The control just added is the curve parameter (SceneDemo::declare_parameter).
    void mark_parameter_control() { parameter_control_ = controls_.size() - 1; }
    // The demo's own panel comes after the controls declared so far, before the rest.
    void place_panel_here() { panel_position_ = controls_.size(); }
    // What the demo adds to the generic description (its idea: degree,
    // convex hull, interpolation...), as whole sentences; "" for nothing.
    virtual std::string describe_scene(const Overlays& /*overlays*/) const { return {}; }

private:
    // The group of handle i and the index inside it.
    std::pair<const HandleGroup*, std::size_t> handle_group(std::size_t i, const Overlays& overlays) const;
    // describe()'s first sentence: how many points of each role, and where.
    std::string points_sentence(const PointPlaces& points, const Overlays& overlays) const;

    Controls controls_;
    std::vector<KeyCommand> commands_;
    std::vector<HandleGroup> handle_groups_;
    std::size_t parameter_control_ = std::size_t(-1);
    std::size_t panel_position_ = std::size_t(-1);
};

struct DemoInfo : DemoDescriptor {
    std::function<std::unique_ptr<Demo>()> make;
    // The browser module that carries the demo: NAME for ui/demos/NAME_demo.cpp,
    // whose page loads splinelab-NAME.js (core/CMakeLists.txt).
    std::string module;
};

// Demos sorted by `order`, so the gallery follows the lectures. Descriptors
// are made on first use, after static initialisation.
class DemoRegistry {
public:
    static DemoRegistry& instance();
    void add(std::function<DemoInfo()> describe);
    const DemoInfo* find(const std::string& id) const;
    std::vector<const DemoInfo*> list() const;

private:
    void materialize() const;
    std::vector<std::function<DemoInfo()>> pending_;
    mutable std::vector<DemoInfo> infos_;
    mutable bool sorted_ = false;
};

struct DemoRegistration {
    explicit DemoRegistration(std::function<DemoInfo()> describe) { DemoRegistry::instance().add(std::move(describe)); }
};

template <class Type>
DemoInfo make_demo_info(DemoDescriptor descriptor, const char* module) {
    DemoInfo info;
    static_cast<DemoDescriptor&>(info) = std::move(descriptor);
    info.make = [] { return std::make_unique<Type>(); };
    info.module = module;
    return info;
}

}  // namespace splinelab::ui

#define SPLINELAB_CONCAT_INNER(a, b) a##b
#define SPLINELAB_CONCAT(a, b) SPLINELAB_CONCAT_INNER(a, b)
// SPLINELAB_REGISTER_DEMO(DemoClass, describe) where describe() returns the
// DemoDescriptor. The build names the demo's module (SPLINELAB_DEMO_MODULE).
#ifndef SPLINELAB_DEMO_MODULE
#define SPLINELAB_DEMO_MODULE ""
#endif
#define SPLINELAB_REGISTER_DEMO(Type, describe)                                                             \
    static const ::splinelab::ui::DemoRegistration SPLINELAB_CONCAT(demo_registration_, __LINE__)(          \
        [] { return ::splinelab::ui::make_demo_info<Type>(describe(), SPLINELAB_DEMO_MODULE); })
