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
#include <type_traits>
#include <utility>

#include "demo.hpp"
#include "point_editor.hpp"
#include "state/limits.hpp"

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
        t += dt * speed_();
        if (t > r.max) t = r.min + std::fmod(t - r.min, std::max(r.max - r.min, 1e-9));
    }

    Result<void> load(const state::Json& fields) final {
        Result<Doc> doc = read(fields);
        if (!doc) return doc.failure();
        doc_ = std::move(doc).value();
        load_notice_ = shown_otherwise(fields);
        loaded();
        return {};
    }
    std::string load_notice() const final { return load_notice_; }

protected:
    // The document from its fields (validated by core/state), or an error.
    virtual Result<Doc> read(const state::Json& fields) const = 0;
    virtual state::Json write(const Doc& doc) const = 0;
    // After read() succeeded and doc_ holds its scene: why `fields` show
    // otherwise than written (load_notice), or "".
    virtual std::string shown_otherwise(const state::Json& /*fields*/) const { return {}; }
    // After a successful load (a document, undo, redo): the points may
    // renumber, so the selection drops; a demo adds what it caches.
    virtual void loaded() { editor_.select(-1); }

    // A declaration bound to a number, switch or choice (an enum) that lives
    // as long as the demo: a field of doc_ at any depth (a load assigns doc_,
    // it never moves it) or of the demo itself.
    template <class T, class = std::enable_if_t<std::is_arithmetic_v<T> || std::is_enum_v<T>>>
    Control& bind(ControlSpec spec, T& field) {
        T* f = &field;
        const auto get = [f] {
            if constexpr (std::is_enum_v<T>) return double(static_cast<int>(*f));
            else return double(*f);
        };
        return add_control(std::move(spec), get, [f](double v) {
            if constexpr (std::is_same_v<T, bool>) *f = v != 0.0;
            else if constexpr (std::is_enum_v<T>) *f = T(static_cast<int>(v));
            else *f = static_cast<T>(v);
        });
    }
    template <class T>
    Control& bind(ControlSpec spec, T Doc::*field) {
        return bind(std::move(spec), doc_.*field);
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
    // scene) and a Play switch (key `play_key`, 0 for none) that runs it at
    // `speed` per second, looping.
    void declare_parameter(ControlSpec spec, double Doc::*field, std::function<ControlRange()> range,
                           double speed = 0.5, char play_key = 'p') {
        declare_parameter(std::move(spec), field, std::move(range), [speed] { return speed; }, play_key);
    }
    // The same with a speed that follows the scene (a mode, a segment count).
    void declare_parameter(ControlSpec spec, double Doc::*field, std::function<ControlRange()> range,
                           std::function<double()> speed, char play_key) {
        parameter_ = field;
        parameter_range_ = range;
        speed_ = std::move(speed);
        const std::string what = spec.label;  // translated with the help, where it is shown
        bind(std::move(spec), field).range = std::move(range);
        mark_parameter_control();
        ControlSpec play{"play", N_("Play"), ControlKind::checkbox, 0, 1, 0, {},
                         // TRANSLATORS: {parameter} is the curve parameter's name ("t", "u", "time").
                         N_("Runs {parameter} along the curve, looping."), play_key};
        play.help_args = {{"parameter", what}};
        bind(std::move(play), playing_);
    }
    // The clock of an animated document: a time slider over [0, duration]
    // in seconds, with Play at one second per second.
    void declare_clock(double Doc::*time, double Doc::*duration) {
        ControlSpec spec{"time", N_("time"), ControlKind::slider, 0, state::limits::kMaxDuration, 0.05, {},
                         N_("Seconds into the animation.")};
        spec.format = "%.2f s";
        declare_parameter(spec, time, [this, duration] { return ControlRange{0.0, doc_.*duration}; }, 1.0);
    }
    // Takes `doc` if the demo's reader accepts it (the format's rules, as for
    // a loaded document), else keeps the scene and returns the reader's error.
    Result<void> replace_if_valid(const Doc& doc) {
        Result<Doc> valid = read(write(doc));
        if (!valid) return valid.failure();
        doc_ = std::move(valid).value();
        return {};
    }
    // Keeps the parameter inside its range after an edit changed the range.
    void clamp_parameter() {
        if (!parameter_) return;
        const ControlRange r = parameter_range_();
        doc_.*parameter_ = std::clamp(doc_.*parameter_, r.min, r.max);
    }

    Doc doc_;
    PointEditor editor_;  // the draggable points: handles(overlays), in that order
    bool playing_ = false;  // transient: never saved, and off at start (reduced motion)

private:
    double Doc::*parameter_ = nullptr;
    std::string load_notice_;
    std::function<ControlRange()> parameter_range_;
    std::function<double()> speed_;
};

}  // namespace splinelab::ui
