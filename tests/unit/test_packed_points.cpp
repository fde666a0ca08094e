// The packing parse (state::parse_scene_document_packed, for the CLI's large
// local files) against the ordinary one: every document gets the same
// verdict and message from both, and the same scene when it is valid. The
// documents are every example of docs/state-format.md, the fuzz regressions
// of both state targets, each curve family in 2D and 3D, and the edge cases
// of the packing (a row that does not fit, integers, limits, nesting).
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "state/curve_scene.hpp"
#include "state/curve_scene_in_the_plane.hpp"
#include "state/packed_points.hpp"
#include "state/scene_document.hpp"
#include "state/scene_equality.hpp"
#include "state/scenes/camera_path.hpp"
#include "state_corpus.hpp"

using namespace splinelab;
using state::Json;

namespace {

// The fields of a body that are packed, and the body with them unpacked.
int packed_fields(const Json& body) {
    int n = 0;
    if (body.is_object())
        for (const auto& item : body.items()) n += state::packed_row_length(item.value()) != 0 ? 1 : 0;
    return n;
}
Json unpacked(Json body) {
    if (body.is_object())
        for (auto& item : body.items())
            if (state::packed_row_length(item.value()) != 0) item.value() = state::unpack_rows(item.value());
    return body;
}

template <class T>
std::string verdict(const Result<T>& r) {
    return r ? "" : r.error();
}

// Everything a reader of the body says of both parses agrees.
template <class P>
void check_same_scene(const state::SceneDocument& plain, const state::SceneDocument& packed) {
    const auto a = state::parse_curve_scene<P>(plain);
    const auto b = state::parse_curve_scene<P>(packed);
    CHECK(verdict(a) == verdict(b));
    if (a && b) CHECK(a.value() == b.value());
}

struct Agreement {
    bool valid = false;  // the envelope was accepted
    int packed = 0;      // fields the packing parse packed
};

Agreement check_agreement(const std::string& text, const state::limits::ReadLimits& source = state::limits::kLocalFile) {
    const auto plain = state::parse_scene_document(text, source);
    const auto packed = state::parse_scene_document_packed(text, source);
    REQUIRE(verdict(plain) == verdict(packed));
    // Read as it is parsed (the CLI's files): the same verdict and tree.
    std::istringstream in(text);
    const auto streamed = state::parse_scene_document_packed(in, text.size(), source);
    REQUIRE(verdict(streamed) == verdict(packed));
    if (streamed) CHECK(streamed->body == packed->body);
    if (!plain) return {};
    CHECK(plain->demo == packed->demo);
    CHECK(plain->max_points == packed->max_points);
    // The tree as written: dump() tells 1 from 1.0, which == does not.
    CHECK(unpacked(packed->body).dump() == plain->body.dump());
    for (const char* field : state::kPackedPointFields)
        CHECK(state::point_dimension(plain->body, field) == state::point_dimension(packed->body, field));
    if (state::is_curve_demo(plain->demo)) {
        check_same_scene<glm::dvec2>(plain.value(), packed.value());
        check_same_scene<glm::dvec3>(plain.value(), packed.value());
        const auto a = state::parse_curve_scene_in_the_plane(plain.value());
        const auto b = state::parse_curve_scene_in_the_plane(packed.value());
        CHECK(verdict(a) == verdict(b));
        if (a && b) CHECK(a.value() == b.value());
    }
    if (plain->demo == "camera-path") {
        const auto a = state::read_camera_path(plain->body);
        const auto b = state::read_camera_path(packed->body);
        CHECK(verdict(a) == verdict(b));
        if (a && b) CHECK((a->scene.points == b->scene.points && a->scene.orientations == b->scene.orientations));
    }
    return {true, packed_fields(packed->body)};
}

std::string doc(const std::string& demo, const std::string& fields) {
    return R"({"version": 1, "demo": ")" + demo + "\", " + fields + "}";
}

std::string rows(std::size_t n, const std::string& row) {
    std::string s = "[";
    for (std::size_t i = 0; i < n; ++i) s += (i ? ", " : "") + row;
    return s + "]";
}

// The packing parse's own tree of a document (the envelope accepted).
Json packed_body(const std::string& text) {
    auto d = state::parse_scene_document_packed(text);
    REQUIRE(d);
    return d->body;
}

}  // namespace

TEST_CASE("the packing parse agrees with the ordinary one on every example and fuzz regression") {
    const auto docs = test::state_corpus();
    REQUIRE(docs.size() > 40);
    int valid = 0, packed = 0;
    for (const auto& d : docs) {
        CAPTURE(d.name);
        const Agreement a = check_agreement(d.text);
        valid += a.valid ? 1 : 0;
        packed += a.packed;
    }
    // Not a comparison of two ordinary trees: most documents pack their points.
    CHECK(valid > 30);
    CHECK(packed > 30);
}

TEST_CASE("the packing parse agrees with the ordinary one for every curve family in 2D and 3D") {
    const std::vector<std::pair<std::string, std::string>> families = {
        {"bezier", ""},
        {"bezier", R"("spline": true, )"},
        {"lagrange", ""},
        {"hermite", "\"tangents\": {rows}, "},
        {"catmull-rom", R"("alpha": 0.5, )"},
        {"natural-cubic", R"("boundary": "clamped", "end_tangents": {ends}, )"},
        {"natural-cubic-closed", ""},
        {"bspline", R"("degree": 3, )"},
        {"nurbs", R"("degree": 2, "weights": [1, 2.5, 1, 1, 0.5, 1, 1], )"},
        {"subdivision", R"("scheme": "chaikin", "levels": 2, )"},
    };
    const std::vector<std::string> planar = {"[0, 0]", "[1.5, 2]", "[3, -0.25]", "[4.5, 1e-3]", "[6, -0.0]", "[7, 3]", "[9.5, 1]"};
    const std::vector<std::string> spatial = {"[0, 0, 1]", "[1.5, 2, -1]", "[3, -0.25, 0.5]", "[4.5, 1e-3, 2]",
                                              "[6, -0.0, 0]", "[7, 3, 1]", "[9.5, 1, -2]"};
    int packed = 0;
    for (const auto* points : {&planar, &spatial}) {
        std::string list = "[";
        for (std::size_t i = 0; i < points->size(); ++i) list += (i ? ", " : "") + (*points)[i];
        list += "]";
        const std::string ends = "[" + (*points)[1] + ", " + (*points)[2] + "]";
        for (const auto& [demo, extra] : families) {
            std::string fields = std::regex_replace(std::regex_replace(extra, std::regex("\\{rows\\}"), list),
                                                    std::regex("\\{ends\\}"), ends);
            const std::string text = doc(demo, fields + "\"points\": " + list);
            CAPTURE(text);
            const Agreement a = check_agreement(text);
            CHECK(a.valid);
            packed += a.packed;
            // Each family's reader accepts it in its own dimension.
            const auto d = state::parse_scene_document_packed(text);
            REQUIRE(d);
            if (points == &planar) CHECK(verdict(state::parse_curve_scene<glm::dvec2>(d.value())) == "");
            else CHECK(verdict(state::parse_curve_scene<glm::dvec3>(d.value())) == "");
        }
    }
    CHECK(packed >= 2 * int(families.size()));
}

TEST_CASE("a point field that stops being rows of numbers reads as written") {
    const std::vector<std::string> cases = {
        R"([[0, 0], [1, "a"], [2, 2]])",        // a string in a row in the middle
        R"([[0, 0], [1, 1], [2, 2, 2], [3, 3]])",  // a 3-long row after 2-long ones
        R"([[0, 0, 0], [1, 1]])",               // a 2-long row after 3-long ones
        R"([[0, 0], [1, 1, 1, 1]])",            // a row too long for any dimension
        R"([[0], [1]])",                        // rows too short
        R"([[0, 0], []])",                      // an empty row
        R"([])",                                // no rows
        R"([[0, 0], null])",                    // a row that is not an array
        R"([[0, 0], 5])",
        R"([[0, 0], [1, [2]]])",                // an array in a row
        R"([[0, 0], [[1, 2], [3, 4]]])",
        R"([[0, 0], {"x": 1}])",                // an object
        R"([[0, {"x": [1, 2]}]])",
        R"([[0, true]])",
        R"([[9007199254740993, 0], [1, 1]])",   // an integer a double does not hold
        R"([[0, 0], [-9007199254740993, 1]])",
    };
    for (const auto& points : cases) {
        for (const char* demo : {"bspline", "hermite", "catmull-rom"}) {
            const std::string tangents = std::string(demo) == "hermite" ? "\"tangents\": " + points + ", " : "";
            const std::string text = doc(demo, tangents + "\"points\": " + points);
            CAPTURE(text);
            const Agreement a = check_agreement(text);
            CHECK(a.valid);
            CHECK(a.packed == 0);
        }
    }
    // The points after a bad row go on in the tree as written.
    const Json body = packed_body(doc("bspline", R"("points": [[0, 0], [1, 1, 1], [2.5, -3], {"a": [1]}, [4, 4]])"));
    CHECK(body["points"].dump() == R"([[0,0],[1,1,1],[2.5,-3],{"a":[1]},[4,4]])");
}

TEST_CASE("packed integers are the reader's doubles and unpack as the integers written") {
    const std::string text = doc("bspline", R"("degree": 1, "points": [[0, -3], [4294967296, 2], [-9007199254740992, 9007199254740992], [1.0, -0]])");
    const Json body = packed_body(text);
    REQUIRE(state::packed_row_length(body["points"]) == 2);
    CHECK(state::unpack_rows(body["points"]).dump() == R"([[0,-3],[4294967296,2],[-9007199254740992,9007199254740992],[1.0,0]])");
    CHECK(state::unpack_rows(body["points"])[3][1].is_number_integer());
    check_agreement(text);
    // Within the coordinate limit, the fast path reads them.
    const auto d = state::parse_scene_document_packed(doc("bspline", R"("degree": 1, "points": [[0, -3], [7, 2]])"));
    REQUIRE(d);
    const auto points = state::read_points<glm::dvec2>(d->body, "points");
    REQUIRE(points);
    CHECK(points.value() == std::vector<glm::dvec2>{{0.0, -3.0}, {7.0, 2.0}});
}

TEST_CASE("a packed -0.0 keeps its sign and 1e308 is refused with the ordinary message") {
    const std::string zero = doc("bspline", R"("degree": 1, "points": [[-0.0, 0], [1, 1]])");
    check_agreement(zero);
    const auto d = state::parse_scene_document_packed(zero);
    REQUIRE(d);
    const auto points = state::read_points<glm::dvec2>(d->body, "points");
    REQUIRE(points);
    CHECK(std::signbit(points.value()[0].x));
    CHECK(state::unpack_rows(d->body["points"]).dump() == "[[-0.0,0],[1,1]]");

    const std::string huge = doc("bspline", R"("points": [[0, 0], [1, 1e308], [2, 2]])");
    CHECK(state::packed_row_length(packed_body(huge)["points"]) == 2);
    check_agreement(huge);
    const auto p = state::parse_curve_scene<glm::dvec2>(state::parse_scene_document_packed(huge).value());
    CHECK(verdict(p).find("\"points\"[1][1] is ") == 0);
    CHECK(verdict(p).find("outside the limit") != std::string::npos);
}

TEST_CASE("packed point fields meet the readers' limits with the ordinary messages") {
    // A coordinate or a tangent past its bound, a point past the count.
    for (const std::string& fields : {std::string(R"("points": [[0, 0], [2e6, 1]])"),
                                      std::string(R"("points": [[0, 0, 0], [1, 1, -1000001]])"),
                                      std::string(R"("points": [[0, 0], [1, 1]], "tangents": [[0, 0], [1, 1e7]])")}) {
        CAPTURE(fields);
        for (const char* demo : {"bspline", "hermite"}) check_agreement(doc(demo, fields));
    }
    const std::string many = doc("bspline", "\"points\": " + rows(state::limits::kMaxPoints + 1, "[1, 2]"));
    CHECK(check_agreement(many, state::limits::kSharedDocument).packed == 1);
    const auto d = state::parse_scene_document_packed(many, state::limits::kSharedDocument);
    REQUIRE(d);
    CHECK(verdict(state::parse_curve_scene<glm::dvec2>(d.value())) ==
          "\"points\" has 100001 entries, more than the limit of 100000");
    CHECK(verdict(state::read_points<glm::dvec3>(d->body, "points", 1.0, 10)) ==
          "\"points\" has 100001 entries, more than the limit of 10");
    // Packed as 2D, read as 3D: the ordinary message of the first entry.
    CHECK(verdict(state::read_points<glm::dvec3>(d->body, "points", 1e6, 200000)) == "\"points\"[0] must be three numbers [x, y, z]");
}

TEST_CASE("the packing parse measures nesting and refuses invalid JSON as the ordinary parse does") {
    std::string deep = "0";
    for (int i = 0; i < 40; ++i) deep = "[" + deep + "]";
    const std::vector<std::string> texts = {
        doc("bspline", "\"points\": " + deep),
        doc("bspline", "\"points\": [[0, 0], [1, " + deep + "]]"),
        doc("bspline", "\"points\": [[0, 0], " + deep + "]"),
        doc("bspline", "\"knots\": " + deep + ", \"points\": [[0, 0]]"),
        doc("bspline", "\"points\": [[0, 0]], \"x\": {\"a\": " + deep + "}"),
        R"({"version": 1, "demo": "bspline", "points": [[0, 0], [1)",
        R"({"version": 1, "demo": "bspline", "points": [[1e400, 0]]})",  // nlohmann refuses an overflow
        R"({"version": 1, "demo": "bspline", "points": [[0, 0], [1, 2]]} trailing)",
        R"({"version": 1, "demo": "bspline", "points": [[0, 0], [1, 2,]]})",
        R"({"version": 1, "demo": "bspline", "points": [[0, 0] [1, 2]]})",
        R"({"version": 1, "demo": "bspline", "points": [[0, 0], [1, 2]], /* no comments */ "degree": 1})",
        R"([[0, 0], [1, 2]])",
        R"({"version": 1, "points": [[0, 0]]})",
        R"({"version": 1, "demo": "bspline", "points": [[0, 0]], "points": [[1, 1, 1], [2, 2, 2]]})",
        R"({"version": 1, "demo": "bspline", "points": [[0, 0], [1, 1], [2, 2]], "points": 3})",
    };
    for (const auto& text : texts) {
        CAPTURE(text);
        check_agreement(text);
    }
    CHECK(verdict(state::parse_scene_document_packed(texts[1])) == "state nests 43 levels deep, more than the limit of 32");
    CHECK(verdict(state::parse_scene_document_packed(texts[5])) == "state is not valid JSON");
    // Nesting just within the limit is accepted by both, packed or not.
    std::string limit = "0";
    for (int i = 0; i < state::limits::kMaxNestingDepth - 1; ++i) limit = "[" + limit + "]";
    CHECK(check_agreement(doc("bspline", "\"points\": [[0, 0]], \"x\": " + limit)).valid);
    CHECK(check_agreement(doc("bspline", "\"points\": [[0, 0]], \"x\": [" + limit + "]")).valid == false);
}

TEST_CASE("a streamed document over the size limit is refused before it is read") {
    const std::string text = doc("polyline", R"("points": [[0, 0], [1, 1]])");
    const state::limits::ReadLimits small{text.size() - 1, state::limits::kMaxLocalFilePoints};
    std::istringstream in(text);
    const auto d = state::parse_scene_document_packed(in, text.size(), small);
    CHECK(verdict(d) == verdict(state::parse_scene_document(text, small)));
    CHECK(verdict(d).find("state is too large") == 0);
    CHECK(in.tellg() == std::streampos(0));
    // At the limit it is read whole, to its end.
    std::istringstream fits(text);
    CHECK(state::parse_scene_document_packed(fits, text.size(), {text.size(), state::limits::kMaxLocalFilePoints}));
    CHECK(fits.peek() == std::char_traits<char>::eof());
}

TEST_CASE("only point fields of the top-level object are packed") {
    const Json body = packed_body(doc("nurbs", R"("points": [[0, 0], [1, 1]], "knots": [[0, 1], [2, 3]], "reference": {"points": [[0, 0]]}, "tangents": [[1, 2, 3]])"));
    CHECK(state::packed_row_length(body["points"]) == 2);
    CHECK(state::packed_row_length(body["tangents"]) == 3);
    CHECK(body["knots"].is_array());
    CHECK(body["reference"]["points"].is_array());
}
