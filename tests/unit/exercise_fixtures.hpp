// A small exercise that the exercise tests share: the tangent of a cubic
// Bezier curve at t = 0 is 3(P1 - P0), with a varied target, a number
// question, a choice question, a hint and a typical mistake.
#pragma once

#include <string>

#include <doctest/doctest.h>

#include "exercise/exercise.hpp"

namespace splinelab::test {

inline const char* const kTangentExercise = R"json({
  "format": "splinelab-exercise", "version": 1, "id": "test-tangent", "demo": "bezier",
  "title": "The tangent at the start",
  "prompt": "Move $P_{1}$ so that p'(0) is ({tx}, {ty}).",
  "vary": [{"name": "tx", "min": -3, "max": 3, "step": 1.5}, {"name": "ty", "min": 3, "max": 6, "step": 1.5}],
  "start": {"points": [[0, 0], [2, -1], [4, 1], [6, 0]]},
  "editable": ["points[1]"],
  "goals": [{"id": "tangent", "label": "p'(0) = ({tx}, {ty})", "check": "tangent", "u": 0,
             "equals": ["= tx", "= ty"], "tolerance": 0.15, "points": 2, "pass": "Three times P1 - P0.",
             "fail": "Put P1 a third of the way."}],
  "questions": [
    {"id": "x-half", "kind": "number", "prompt": "What is the x of C(0.5)?",
     "answer": {"measure": "point", "u": 0.5, "component": "x"}, "tolerance": 0.01},
    {"id": "degree", "kind": "choice", "prompt": "What degree has the curve?",
     "options": [{"text": "2", "value": 2}, {"text": "3", "value": 3}, {"text": "4", "value": 4}],
     "answer": {"measure": "degree"}}],
  "hints": [{"after": 1, "text": "Divide ({tx}, {ty}) by 3."}],
  "solution": {"points": [[0, 0], ["= tx / 3", "= ty / 3"], [4, 1], [6, 0]]},
  "show_solution_after": 2,
  "mistakes": [{"note": "P1 at the tangent itself", "state": {"points": [[0, 0], ["= tx", "= ty"], [4, 1], [6, 0]]},
                "fails": ["tangent"]}]
})json";

inline exercise::Exercise read_ok(const std::string& text) {
    auto ex = exercise::read_exercise(text);
    REQUIRE_MESSAGE(ex.ok(), ex.error());
    return ex.value();
}

}  // namespace splinelab::test
