// A curve demo's state document read for a CLI command: the envelope, then
// the demo (only the curve demos have one curve to work on), then the scene
// in the dimension of its points. Shared by the commands that read a curve
// (sample, info, state, svg, compare).
#pragma once

#include <string>
#include <utility>

#include "state/curve_scene.hpp"
#include "state/scene_document.hpp"

namespace splinelab::cli {

inline const char* const kCurveDemos = "bezier, lagrange, hermite, catmull-rom, natural-cubic, natural-cubic-closed, "
                                       "bspline, nurbs, subdivision";

// A local file: the CLI's limits (256 MiB, 2,000,000 points), not a link's,
// and its arrays of points kept packed, out of the JSON tree (8 bytes a
// coordinate, where a tree of [x, y] rows takes about 86 bytes a point).
inline Result<state::SceneDocument> parse_local_document(const std::string& text) {
    return state::parse_scene_document_packed(text, state::limits::kLocalFile);
}
// The same, read from `in` as it is parsed (`size`: the file's length): the
// text is never held whole.
inline Result<state::SceneDocument> parse_local_document(std::istream& in, std::size_t size) {
    return state::parse_scene_document_packed(in, size, state::limits::kLocalFile);
}
// The same, releasing the text once it is parsed: the scene and the curve are
// built without it.
inline Result<state::SceneDocument> parse_local_document(std::string&& text) {
    auto doc = parse_local_document(text);
    std::string().swap(text);
    return doc;
}

inline Result<state::SceneDocument> read_curve_document(Result<state::SceneDocument> doc) {
    if (!doc) return doc.failure();
    const std::string& id = doc->demo;
    if (state::is_curve_demo(id)) return doc;
    for (const char* other : {"compare", "animation", "forward-differencing", "surface", "camera-path"})
        if (id == other)
            return make_error("demo \"" + id + "\" has no single curve to work on; splinelab reads the curve demos: " +
                              kCurveDemos);
    return make_error(ErrorCode::unknown_demo,
                      "unknown demo \"" + id + "\"; splinelab reads the curve demos: " + kCurveDemos);
}

// Parses the scene in the dimension of its points and calls fn(doc, scene)
// with a CurveScene<dvec2> or CurveScene<dvec3>. A demo's presentation
// fields are accepted (a document exported from the app reads as is) and
// do not change the curve. The scene holds every value fn needs, so the
// document's parsed JSON is released first (doc.body is null in fn): a JSON
// tree of [x, y] points takes about five times the scene's own memory. fn
// gets the scene as an rvalue, so a command may give up its points once the
// curve is built.
template <class R, class Fn>
Result<R> with_curve_scene(Result<state::SceneDocument> parsed, Fn&& fn) {
    auto read = read_curve_document(std::move(parsed));
    if (!read) return read.failure();
    state::SceneDocument doc = std::move(read).value();
    const auto call = [&](auto scene) -> Result<R> {
        if (!scene) return scene.failure();
        doc.body = state::Json();
        return fn(doc, std::move(scene).value());
    };
    if (state::point_dimension(doc.body) == 3) return call(state::parse_curve_scene<glm::dvec3>(doc));
    return call(state::parse_curve_scene<glm::dvec2>(doc));
}

}  // namespace splinelab::cli
