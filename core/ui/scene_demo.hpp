// The base of the demos whose state is one value: SceneDemo<Doc> keeps the
// document (a value type with operator==), saves and loads it through the
// demo's read/write, and keeps the previous state when a load fails. Cached
// holds what a demo builds from part of the document (a spline, a refined
// polygon) and rebuilds it only when that part changed.
#pragma once

#include <algorithm>
#include <cmath>
#include <optional>
#include <string>
#include <utility>

#include "demo.hpp"

namespace splinelab::ui {

template <class Key, class Value>
class Cached {
public:
    // The value built from `key`, rebuilt by `build(key)` only when `key`
    // differs from the last one (an O(size) comparison, no allocation).
    template <class Build>
    const Value& get(const Key& key, Build&& build) {
        if (!value_ || !(key == key_)) {
            value_.reset();
            key_ = key;
            value_.emplace(build(key_));
        }
        return *value_;
    }
    void clear() { value_.reset(); }

private:
    Key key_{};
    std::optional<Value> value_;
};

template <class Doc>
class SceneDemo : public Demo {
public:
    state::Json save() const final { return write(doc_); }

    void advance(double dt) override {
        if (!playing_ || !parameter_) return;
        const ControlRange r = parameter_range_();
        double& t = doc_.*parameter_;
        t += dt * speed_;
        if (t > r.max) t = r.min + std::fmod(t - r.min, std::max(r.max - r.min, 1e-9));
    }

    Result<void> load(const state::Json& fields) final {
        Result<Doc> doc = read(fields);
        if (!doc) return doc.failure();
        doc_ = std::move(doc).value();
        loaded();
        return {};
    }

protected:
    // The document from its fields (validated by core/state), or an error.
    virtual Result<Doc> read(const state::Json& fields) const = 0;
    virtual state::Json write(const Doc& doc) const = 0;
    // After a successful load: clear a selection, clamp a parameter.
    virtual void loaded() {}

    // Declarations bound to a number or a switch of the document.
    Control& bind(ControlSpec spec, double Doc::*field) {
        return add_control(std::move(spec), [this, field] { return doc_.*field; },
                           [this, field](double v) { doc_.*field = v; });
    }
    Control& bind(ControlSpec spec, bool Doc::*field) {
        return add_control(std::move(spec), [this, field] { return doc_.*field ? 1.0 : 0.0; },
                           [this, field](double v) { doc_.*field = v != 0.0; });
    }
    Control& bind(ControlSpec spec, int Doc::*field) {
        return add_control(std::move(spec), [this, field] { return double(doc_.*field); },
                           [this, field](double v) { doc_.*field = static_cast<int>(v); });
    }

    // A button `name` (pressed by `key`, if any) that runs `press`; greyed out,
    // and its key ignored, while `enabled` says false (empty: always on).
    Control& add_button(std::string name, std::string label, std::string help, char key,
                        std::function<bool()> enabled, std::function<void()> press) {
        Control& c = add_control({std::move(name), std::move(label), ControlKind::button, 0, 1, 0, {}, std::move(help), key},
                                 [] { return 0.0; }, [press = std::move(press)](double) { press(); });
        c.enabled = std::move(enabled);
        return c;
    }

    // The curve parameter (t or u): a slider over `range` (which follows the
    // scene) and a Play switch [p] that runs it at `speed` per second, looping.
    void declare_parameter(ControlSpec spec, double Doc::*field, std::function<ControlRange()> range,
                           double speed = 0.5) {
        parameter_ = field;
        parameter_range_ = range;
        speed_ = speed;
        const std::string what = spec.label;
        bind(std::move(spec), field).range = std::move(range);
        mark_parameter_control();
        add_control({"play", "Play", ControlKind::checkbox, 0, 1, 0, {}, "Runs " + what + " along the curve, looping.", 'p'},
                    [this] { return playing_ ? 1.0 : 0.0; }, [this](double v) { playing_ = v != 0.0; });
    }
    // Keeps the parameter inside its range after an edit changed the range.
    void clamp_parameter() {
        if (!parameter_) return;
        const ControlRange r = parameter_range_();
        doc_.*parameter_ = std::clamp(doc_.*parameter_, r.min, r.max);
    }

    Doc doc_;
    bool playing_ = false;  // transient: never saved, and off at start (reduced motion)

private:
    double Doc::*parameter_ = nullptr;
    std::function<ControlRange()> parameter_range_;
    double speed_ = 0.5;
};

}  // namespace splinelab::ui
