// TEMPORARY, removed when the last demo moves to the declarative model:
// adapts a demo written against the old wide interface (overlays as bool*
// into its members, string errors, text from virtuals) to Demo, so demos can
// move over one at a time.
#pragma once

#include <string>
#include <vector>

#include "demo.hpp"

namespace splinelab::ui {

struct LegacyOverlay {
    const char* key;
    const char* label;
    char shortcut;
    bool* on;
};
using OverlayList = std::vector<LegacyOverlay>;

class LegacyDemo : public Demo {
public:
    virtual void legacy_controls(Canvas& canvas) = 0;
    virtual void legacy_draw(Canvas& canvas) = 0;
    virtual state::Json save_state() const = 0;
    virtual std::string load_state(const state::Json& doc) = 0;
    virtual std::vector<glm::dvec2> legacy_handles() const = 0;
    virtual OverlayList overlays() { return {}; }
    virtual std::string explanation() const = 0;
    virtual std::vector<std::string> formulas() const { return {}; }
    virtual std::vector<Preset> presets() const { return {}; }

    void draw(Canvas& canvas, const Overlays& values) final {
        sync(values);
        legacy_draw(canvas);
    }
    void panel(Canvas& canvas, const Overlays& values) final {
        sync(values);
        legacy_controls(canvas);
    }
    state::Json save() const final { return save_state(); }
    Result<void> load(const state::Json& fields) final {
        const std::string err = load_state(fields);
        if (!err.empty()) return make_error(err);
        return {};
    }
    std::vector<glm::dvec2> handles(const Overlays& values) const final {
        const_cast<LegacyDemo*>(this)->sync(values);
        return legacy_handles();
    }

private:
    void sync(const Overlays& values) {
        const OverlayList list = overlays();
        for (std::size_t i = 0; i < list.size(); ++i) *list[i].on = values[i];
    }
};

template <class Type>
DemoInfo legacy_demo_info(int order, const char* id, const char* title, const char* summary) {
    DemoInfo info;
    info.id = id;
    info.title = title;
    info.summary = summary;
    info.order = order;
    Type demo;
    info.explanation = demo.explanation();
    info.formulas = demo.formulas();
    info.presets = demo.presets();
    for (const auto& o : demo.overlays()) info.overlays.push_back({o.key, o.label, o.shortcut, *o.on});
    info.make = [] { return std::make_unique<Type>(); };
    return info;
}

}  // namespace splinelab::ui

#define SPLINELAB_REGISTER_LEGACY_DEMO(order, id, title, summary, Type)                            \
    static const ::splinelab::ui::DemoRegistration SPLINELAB_CONCAT(demo_registration_, __LINE__)( \
        [] { return ::splinelab::ui::legacy_demo_info<Type>(order, id, title, summary); })
