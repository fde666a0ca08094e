// [SECTION] 5: the CLI path per family: a state document's text -> parse ->
// build -> info or sample, as `splinelab info` / `splinelab sample` run it
// (native/cli/commands.cpp, output to a null stream). 10^3 .. 10^6 points, so
// the cost per point shows whether any step grows faster than the curve.
#pragma once

#include <cstdio>
#include <string>
#include <vector>

#include "bench_harness.hpp"
#include "cli/commands.hpp"
#include "cli/curve_document.hpp"

namespace splinelab::bench {

struct CliFamily {
    const char* id;      // case name part
    const char* fields;  // the document's fields besides "points" (and "tangents")
    bool tangents;       // hermite: one tangent per point
};

// The curve families whose cost can be linear in the points: every piecewise
// family. A single Bezier or Lagrange curve of n points is one polynomial of
// degree n-1, so each evaluation alone costs O(n): not in this table.
inline const std::vector<CliFamily>& cli_families() {
    static const std::vector<CliFamily> families = {
        {"bspline", "\"demo\": \"bspline\", \"degree\": 3", false},
        {"nurbs", "\"demo\": \"nurbs\", \"degree\": 3", false},
        {"bezier-spline", "\"demo\": \"bezier\", \"spline\": true", false},
        {"hermite", "\"demo\": \"hermite\"", true},
        {"catmull-rom", "\"demo\": \"catmull-rom\", \"alpha\": 0.5", false},
        {"natural-cubic", "\"demo\": \"natural-cubic\", \"parameterization\": \"chord-length\"", false},
        {"subdivision", "\"demo\": \"subdivision\", \"scheme\": \"cubic-bspline\", \"levels\": 2, \"closed\": false",
         false},
    };
    return families;
}

inline void append_points(std::string& s, const char* name, std::size_t n, SplitMix& rng, bool walk) {
    s += ", \"";
    s += name;
    s += "\": [";
    double x = 0.0;
    char buf[64];
    for (std::size_t i = 0; i < n; ++i) {
        // A random walk to the right: no two points coincide (chord lengths > 0).
        x += walk ? rng.uniform(0.1, 1.0) : 0.0;
        const double px = walk ? x : rng.uniform(-1.0, 1.0);
        const double py = rng.uniform(-1.0, 1.0);
        std::snprintf(buf, sizeof buf, "%s[%.6f, %.6f]", i ? ", " : "", px, py);
        s += buf;
    }
    s += "]";
}

inline std::string cli_document(const CliFamily& f, std::size_t n) {
    SplitMix rng(7 + n);
    std::string s = "{\"version\": 1, ";
    s += f.fields;
    // A Bezier spline has 3k+1 points.
    const std::size_t count = std::string(f.id) == "bezier-spline" ? n / 3 * 3 + 1 : n;
    append_points(s, "points", count, rng, true);
    if (f.tangents) append_points(s, "tangents", count, rng, false);
    if (std::string(f.id) == "nurbs") {
        s += ", \"weights\": [";
        for (std::size_t i = 0; i < count; ++i) s += i ? ", 1.5" : "1.5";
        s += "]";
    }
    s += "}";
    return s;
}

template <class Command>
CaseResult bench_cli_command(const std::string& name, const std::string& text, std::size_t n, int reps,
                             Command&& command) {
    std::FILE* sink = std::fopen("/dev/null", "w");
    if (!sink) {
        std::fprintf(stderr, "bench: cannot open /dev/null\n");
        std::exit(1);
    }
    bool ok = true;
    std::string error;
    CaseResult r{name, name, n, {}, double(text.size()), {}};
    r.timing = measure(reps, [] {}, [&] {
        const Result<bool> done = command(text, sink);
        if (!done) {
            ok = false;
            error = done.error();
        }
    });
    std::fclose(sink);
    if (!ok) {
        std::fprintf(stderr, "bench: %s: %s\n", name.c_str(), error.c_str());
        std::exit(1);
    }
    return r;
}

// `info`, and `sample` with as many samples as points.
// Each family (or only `family`, when not empty) at each size.
template <class Run>
void bench_cli_path(const std::vector<std::size_t>& sizes, int reps, const std::string& family, Run&& run) {
    for (const CliFamily& f : cli_families()) {
        if (!family.empty() && family != f.id) continue;
        for (std::size_t n : sizes) {
            const std::string text = cli_document(f, n);
            const std::string size = std::to_string(n);
            // Big inputs take seconds per repetition: fewer of them.
            const int k = n >= 1'000'000 ? 1 : n >= 100'000 ? std::min(reps, 3) : reps;
            run(bench_cli_command("cli_info/" + std::string(f.id) + "/" + size, text, n, k,
                                  [](const std::string& t, std::FILE* out) { return cli::run_info(cli::parse_local_document(t), out); }));
            run(bench_cli_command("cli_sample/" + std::string(f.id) + "/" + size, text, n, k,
                                  [n](const std::string& t, std::FILE* out) {
                                      return cli::run_sample(cli::parse_local_document(t), static_cast<long long>(n), out);
                                  }));
        }
    }
}

}  // namespace splinelab::bench
