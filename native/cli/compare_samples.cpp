#include "compare_samples.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <variant>
#include <vector>

#include <nlohmann/json.hpp>

#include "csv_reader.hpp"
#include "curve_document.hpp"

namespace splinelab::cli {
namespace {

using OrderedJson = nlohmann::ordered_json;

// A number in a sentence, with a real minus sign (U+2212).
std::string number_text(double v, int digits = 6) {
    char buf[40];
    std::snprintf(buf, sizeof buf, "%.*g", digits, std::fabs(v));
    return (v < 0 ? "\u2212" : "") + std::string(buf);
}

// A field quoted in a message, cut so that a garbage line gives one short line.
std::string quote_field(std::string_view field) {
    return "\"" + std::string(field.substr(0, 40)) + (field.size() > 40 ? "…" : "") + "\"";
}

template <class P>
OrderedJson coordinates(const P& p) {
    OrderedJson a = OrderedJson::array();
    for (int k = 0; k < P::length(); ++k) a.push_back(p[k]);
    return a;
}

template <class P>
struct Tally {
    std::size_t rows = 0, outside = 0;  // rows read; rows farther than the tolerance
    double sum = 0.0;                   // of the distances
    // The worst row: its number among the data rows and in the file, its first column, the points.
    std::size_t worst_row = 0, worst_line = 0;
    double worst_key = 0.0, worst_distance = -1.0;
    P expected{}, got{};
};

// The header, then every row. `exact(key)` gives the exact point for a row's
// first column (a parameter u, or a polygon index i), or an error saying why
// the row cannot be compared; the caller's messages get the line prefixed.
template <class P, class Exact>
Result<Tally<P>> compare_rows(CsvReader& csv, const char* key, double tolerance, Exact&& exact) {
    const char* const names[] = {key, "x", "y", "z"};
    constexpr std::size_t columns = P::length() + 1;
    std::string header = key;
    for (std::size_t k = 1; k < columns; ++k) header += std::string(",") + names[k];

    std::vector<std::string_view> fields;
    SPLINELAB_TRY(has_header, csv.next(fields));
    if (!has_header) return make_error("the file is empty: expected the header \"" + header + "\"");
    std::string got_header;
    for (std::size_t k = 0; k < fields.size(); ++k) {
        if (k > 0) got_header += ',';
        for (const char c : fields[k]) got_header += char(std::tolower(static_cast<unsigned char>(c)));
    }
    if (got_header != header)
        return make_error("line " + std::to_string(csv.line()) + ": the header must be \"" + header +
                          "\" (the scene is " + (P::length() == 3 ? "3D" : "2D") + "), got " + quote_field(got_header));

    Tally<P> t;
    for (;;) {
        SPLINELAB_TRY(more, csv.next(fields));
        if (!more) break;
        const std::string at = "line " + std::to_string(csv.line()) + ": ";
        if (fields.size() != columns)
            return make_error(at + "expected " + std::to_string(columns) + " numbers (" + header + "), got " +
                              std::to_string(fields.size()));
        double v[columns];
        for (std::size_t k = 0; k < columns; ++k)
            if (!parse_finite(fields[k], v[k]))
                return make_error(at + "column " + std::to_string(k + 1) + " (" + names[k] +
                                  ") is not a finite number: " + quote_field(fields[k]));
        auto want = exact(v[0]);
        if (!want) return make_error(at + want.error());
        P got;
        for (int k = 0; k < P::length(); ++k) got[k] = v[k + 1];
        const double distance = glm::length(got - want.value());
        ++t.rows;
        t.sum += distance;
        if (distance > tolerance) ++t.outside;
        if (distance > t.worst_distance) {
            t.worst_row = t.rows;
            t.worst_line = csv.line();
            t.worst_key = v[0];
            t.worst_distance = distance;
            t.expected = want.value();
            t.got = got;
        }
    }
    if (t.rows == 0) return make_error("no sample rows after the header \"" + header + "\"");
    return t;
}

// `missing`: points of a refined polygon without a row (0 for a curve).
template <class P>
OrderedJson report(const std::string& demo, const char* key, const Tally<P>& t, double tolerance, std::size_t points,
                   std::size_t missing) {
    const bool polygon = key[0] == 'i';
    const char* against = polygon ? "the refined polygon" : "the exact curve";
    const bool pass = t.outside == 0 && missing == 0;
    const std::string where = "row " + std::to_string(t.worst_row) + " (line " + std::to_string(t.worst_line) + ", " +
                              key + " = " + number_text(t.worst_key, 17) + ")";
    std::string feedback;
    if (t.outside == 0)
        feedback = "All " + std::to_string(t.rows) + " rows are within " + number_text(tolerance) + " of " + against +
                   "; the farthest, " + where + ", is " + number_text(t.worst_distance) + " away.";
    else
        feedback = "R" + where.substr(1) + " is " + number_text(t.worst_distance) + " from " + against +
                   ", more than the tolerance " + number_text(tolerance) + "; " + std::to_string(t.outside) + " of " +
                   std::to_string(t.rows) + " rows are outside it.";
    if (missing > 0)
        feedback += " " + std::to_string(missing) + " of the " + std::to_string(points) +
                    " points of the refined polygon have no row.";

    OrderedJson worst;
    worst["row"] = t.worst_row;
    worst["line"] = t.worst_line;
    worst[key] = t.worst_key;
    worst["distance"] = t.worst_distance;
    worst["expected"] = coordinates(t.expected);
    worst["got"] = coordinates(t.got);
    OrderedJson j;
    j["demo"] = demo;
    j["rows"] = t.rows;
    j["worst"] = std::move(worst);
    j["mean_distance"] = t.sum / double(t.rows);
    j["outside"] = t.outside;
    j["tolerance"] = tolerance;
    if (polygon) {
        j["points"] = points;
        j["missing"] = missing;
    }
    j["pass"] = pass;
    j["feedback"] = feedback;
    return j;
}

// The rows against the exact curve at their parameter u; a u outside the
// domain is an error (a rounding slack of 1e-9 of the domain allowed).
template <class P>
Result<OrderedJson> compare_curve(const std::string& demo, const PiecewiseCurve<P>& curve, CsvReader& csv,
                                  double tolerance) {
    const double a = curve.begin(), b = curve.end();
    const double slack = 1e-9 * std::max(1.0, b - a);
    auto tally = compare_rows<P>(csv, "u", tolerance, [&](double u) -> Result<P> {
        if (u < a - slack || u > b + slack)
            return make_error("u = " + number_text(u, 17) + " is outside the curve's domain [" + number_text(a, 17) +
                              ", " + number_text(b, 17) + "]");
        return curve.position(u);
    });
    if (!tally) return tally.failure();
    return report(demo, "u", tally.value(), tolerance, 0, 0);
}

// The rows against the points of the refined polygon: each index once.
template <class P>
Result<OrderedJson> compare_polygon(const std::string& demo, const std::vector<P>& polygon, CsvReader& csv,
                                    double tolerance) {
    std::vector<bool> seen(polygon.size(), false);
    const std::string last = std::to_string(polygon.size() - 1);
    auto tally = compare_rows<P>(csv, "i", tolerance, [&](double i) -> Result<P> {
        if (i != std::floor(i) || i < 0 || i >= double(polygon.size()))
            return make_error("i = " + number_text(i, 17) + " is not a point of the refined polygon (0 to " + last +
                              ")");
        const auto index = static_cast<std::size_t>(i);
        if (seen[index]) return make_error("point " + std::to_string(index) + " of the refined polygon is given twice");
        seen[index] = true;
        return polygon[index];
    });
    if (!tally) return tally.failure();
    return report(demo, "i", tally.value(), tolerance, polygon.size(), polygon.size() - tally->rows);
}

}  // namespace

Result<int> run_compare(const std::string& scene_text, const std::string& scene_name, std::FILE* samples,
                        const std::string& samples_name, double tolerance, std::FILE* out) {
    // Whose fault an error is decides which file it names.
    bool csv_error = false;
    auto result = with_curve_scene<OrderedJson>(
        parse_local_document(scene_text),
        [&](const state::SceneDocument& doc, const auto& scene) -> Result<OrderedJson> {
            using P = typename std::decay_t<decltype(state::scene_points(scene))>::value_type;
            CsvReader csv(samples, kMaxSampleLineBytes);
            auto compared = [&](Result<OrderedJson> r) {
                csv_error = !r;
                return r;
            };
            if (const auto* sub = std::get_if<state::SubdivisionScene<P>>(&scene)) {
                auto polygon = state::refine_subdivision_scene(*sub);
                if (!polygon) return polygon.failure();
                return compared(compare_polygon(doc.demo, polygon.value(), csv, tolerance));
            }
            auto curve = state::build_curve(scene);
            if (!curve) return curve.failure();
            return compared(compare_curve(doc.demo, curve.value(), csv, tolerance));
        });
    if (!result) return make_error((csv_error ? samples_name : scene_name) + ": " + result.error());
    const OrderedJson& j = result.value();
    std::fprintf(out, "%s\n", j.dump(2, ' ', false, nlohmann::json::error_handler_t::replace).c_str());
    return j["pass"].get<bool>() ? 0 : 1;
}

}  // namespace splinelab::cli
