// Helpers for the tests of the exercise checks: a scene from JSON text, a
// check run on it, and the error of a check that must be refused.
#pragma once

#include <string>

#include <doctest/doctest.h>

#include "exercise/checks.hpp"
#include "exercise/scene_model.hpp"

namespace splinelab::test {

inline state::Json json(const std::string& text) { return state::Json::parse(text, nullptr, false); }

// The value of a result that must be ok, else the test stops saying why.
template <class T>
T required(Result<T> result, const std::string& what) {
    INFO(what, ": ", result.error());
    REQUIRE(result.ok());
    return std::move(result).value();
}

inline exercise::SceneModel scene_of(const std::string& text) {
    return required(exercise::SceneModel::load(json(text)), text);
}

inline exercise::CheckResult check_on(const exercise::SceneModel& scene, const std::string& check) {
    return required(exercise::run_check(json(check), scene), check);
}

inline state::Json measure_on(const exercise::SceneModel& scene, const std::string& measure) {
    return required(exercise::run_measure(json(measure), scene), measure);
}

inline Error check_error(const exercise::SceneModel& scene, const std::string& check) {
    auto result = exercise::run_check(json(check), scene);
    INFO(check);
    REQUIRE_FALSE(result.ok());
    return result.failure();
}

inline bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

}  // namespace splinelab::test
