// What a demo is: one file in core/ui/demos/ that implements Demo and
// registers itself with SPLINELAB_REGISTER_DEMO. The platform code never names
// a demo; the pages, the gallery and the native --demo flag all come from the
// registry.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include <optional>

#include "canvas.hpp"
#include "math/piecewise_curve.hpp"
#include "overlays.hpp"
#include "state/json_fields.hpp"

namespace splinelab::ui {

class Demo {
public:
    virtual ~Demo() = default;

    // Side-panel widgets (ImGui calls inside the panel window).
    virtual void controls(Canvas& canvas) = 0;
    // Interaction and drawing on the canvas, once per frame.
    virtual void draw(Canvas& canvas) = 0;
    // Time-based updates (play buttons); dt in seconds.
    virtual void advance(double /*dt*/) {}

    // The demo's scene in the versioned state format (docs/state-format.md),
    // without the "version"/"demo" envelope, which the App adds.
    virtual state::Json save_state() const = 0;
    // Returns "" on success. On error the demo keeps its previous state.
    virtual std::string load_state(const state::Json& doc) = 0;

    // Draggable points in world coordinates: for fit-to-view and for tests
    // that need to know where to press.
    virtual std::vector<glm::dvec2> handles() const = 0;

    // The toggleable overlays, in the order a presenter reveals them. The App
    // owns their checkboxes' shortcuts, the step-by-step reveal, the help
    // overlay and the "overlays" object of the state (the demo must not read
    // or write "overlays" itself).
    virtual OverlayList overlays() { return {}; }

    // A few sentences in our own words and the key formula, for the
    // explanation panel (plain UTF-8: the font has Greek, sub/superscripts
    // and math symbols).
    virtual std::string explanation() const = 0;
    // The key formulas in LaTeX, for the demo's web page (rendered to MathML
    // at build time). The in-app panel shows explanation() only.
    virtual std::vector<std::string> formulas() const { return {}; }

    // Named scenes, as the demo's state fields (without the envelope). The
    // App offers them in a menu and loads them through load_state.
    struct Preset {
        std::string name;
        state::Json fields;
    };
    virtual std::vector<Preset> presets() const { return {}; }

    // The curve whose joints the continuity inspector measures, or nothing
    // (no joints, or a degenerate configuration).
    virtual std::optional<PiecewiseCurve<glm::dvec2>> inspected_curve() const { return std::nullopt; }
};

struct DemoInfo {
    std::string id;       // also the page name: <id>.html
    std::string title;
    std::string summary;  // one line for the gallery
    std::function<std::unique_ptr<Demo>()> make;
};

// Demos in registration order sorted by `order`, so the gallery follows the lectures.
class DemoRegistry {
public:
    static DemoRegistry& instance();
    void add(DemoInfo info, int order);
    const DemoInfo* find(const std::string& id) const;
    std::vector<const DemoInfo*> list() const;

private:
    struct Entry { DemoInfo info; int order; };
    std::vector<Entry> entries_;
};

struct DemoRegistration {
    DemoRegistration(DemoInfo info, int order) { DemoRegistry::instance().add(std::move(info), order); }
};

}  // namespace splinelab::ui

#define SPLINELAB_CONCAT_INNER(a, b) a##b
#define SPLINELAB_CONCAT(a, b) SPLINELAB_CONCAT_INNER(a, b)
// SPLINELAB_REGISTER_DEMO(order, "id", "Title", "summary", DemoClass)
#define SPLINELAB_REGISTER_DEMO(order, id, title, summary, Type)                          \
    static const ::splinelab::ui::DemoRegistration SPLINELAB_CONCAT(demo_registration_, \
                                                                    __LINE__)(           \
        ::splinelab::ui::DemoInfo{id, title, summary, [] { return std::make_unique<Type>(); }}, order)
