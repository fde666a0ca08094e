// The base of the demos whose state is one value: SceneDemo<Doc> keeps the
// document (a value type with operator==), saves and loads it through the
// demo's read/write, and keeps the previous state when a load fails. Cached
// holds what a demo builds from part of the document (a spline, a refined
// polygon) and rebuilds it only when that part changed.
#pragma once

#include <optional>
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

    Doc doc_;
};

}  // namespace splinelab::ui
