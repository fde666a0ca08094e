// Spline Lab benchmark: how fast the hot paths of the math library run,
// natively and as wasm under node. Not a test: it reports times, it never
// fails on them. scripts/bench.sh runs both builds and writes BENCHMARKS.md.
//
//   splinelab_bench [--quick] [--reps K] [--cold-malloc] [--no-cli | --cli-only]
//                   [--cli-max N] [--cli-family ID]
//   splinelab_bench [--quick] [--reps K] --cold natural
//
// --quick shrinks every case (for the bench-smoke ctest, which only checks
// that the program runs). --no-cli skips the CLI-path cases (section 5, the
// longest); --cli-only runs only them, --cli-max N up to N points, and
// --cli-family ID one family (e.g. bspline). --cold-malloc leaves glibc's allocator at its
// defaults (see keep_freed_memory), to see what page faults cost. --cold natural
// times only the first natural cubic build of this process against warm ones
// (one JSON line). Output: one JSON line per case, then a table.
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "bench_cli_path.hpp"
#include "bench_exercise_checks.hpp"
#include "bench_harness.hpp"
#include "exercise/scene_support.hpp"
#include "math/bspline.hpp"
#include "math/bspline_sampling.hpp"
#include "math/natural_cubic.hpp"
#include "math/subdivision.hpp"

#ifdef __EMSCRIPTEN__
#include <emscripten/heap.h>
#else
#include <sys/resource.h>
#endif
#ifdef __GLIBC__
#include <malloc.h>
#endif

using namespace splinelab;
using namespace splinelab::bench;
using glm::dvec2;

namespace {

#ifdef __EMSCRIPTEN__
constexpr const char* kPlatform = "wasm";
#else
constexpr const char* kPlatform = "native";
#endif

struct Options {
    bool quick = false;
    int reps = 15;
    std::string cold;  // "natural": only the cold build of section 3
};

double checksum(const std::vector<dvec2>& points, std::size_t count) {
    double sum = 0.0;
    for (std::size_t i = 0; i < count; ++i) sum += points[i].x + 0.5 * points[i].y;
    return sum;
}

std::vector<dvec2> random_points(std::size_t n, std::uint64_t seed) {
    SplitMix rng(seed);
    std::vector<dvec2> p(n);
    for (dvec2& q : p) {
        q.x = rng.uniform(-1.0, 1.0);  // two statements: argument order is unspecified
        q.y = rng.uniform(-1.0, 1.0);
    }
    return p;
}

// [SECTION] 1 + 2: the piecewise power form of a uniform cubic B-spline

PiecewisePolynomial<dvec2> cubic_bspline_pieces(std::size_t control_points) {
    auto curve = BSpline<dvec2>::uniform(random_points(control_points, 1), 3);
    if (!curve) {
        std::fprintf(stderr, "bench: %s\n", curve.error().c_str());
        std::exit(1);
    }
    return PiecewisePolynomial<dvec2>::from_bspline(*curve);
}

CaseResult bench_sample_uniform(const Options& o) {
    const std::size_t count = o.quick ? 10'000 : 1'000'000;
    const auto pieces = cubic_bspline_pieces(1000);
    std::vector<dvec2> out(count);
    CaseResult r{"sample_uniform", "1 sample_uniform, cubic, 1000 ctrl", count, {}, 0.0, {"mpoints_per_s", 300.0}};
    r.timing = measure(o.reps, [] {}, [&] { pieces.sample_uniform(count, out.data()); });
    r.checksum = checksum(out, count);
    return r;
}

CaseResult bench_evaluate_random(const Options& o) {
    const std::size_t count = o.quick ? 10'000 : 1'000'000;
    const auto pieces = cubic_bspline_pieces(1000);
    SplitMix rng(2);
    std::vector<double> u(count);
    for (double& x : u) x = rng.uniform(pieces.domain_begin(), pieces.domain_end());
    std::vector<dvec2> out(count);
    CaseResult r{"evaluate_random", "2 evaluate_many, random u, 1000 ctrl", count, {}, 0.0, {"mpoints_per_s", 60.0}};
    r.timing = measure(o.reps, [] {}, [&] { pieces.evaluate_many(u.data(), count, out.data()); });
    r.checksum = checksum(out, count);
    return r;
}

// [SECTION] 3: natural cubic spline build, chord-length parameters, 2D

// A random walk, so no chord has zero length.
std::vector<dvec2> random_walk(std::size_t n) {
    SplitMix rng(3);
    std::vector<dvec2> points(n);
    dvec2 at(0.0);
    for (dvec2& p : points) {
        at.x += rng.uniform(0.1, 1.0);
        at.y += rng.uniform(-1.0, 1.0);
        p = at;
    }
    return points;
}

CaseResult bench_natural_cubic(const Options& o, std::size_t n) {
    const std::vector<dvec2> points = random_walk(n);
    NaturalCubicWorkspace workspace;
    std::vector<dvec2> input;
    std::optional<Result<HermiteSpline<dvec2>>> built;
    // Small systems take microseconds: more repetitions for a stable best.
    const int reps = n >= 100'000 ? o.reps : o.reps * (n >= 10'000 ? 4 : 20);
    const std::string size = std::to_string(n);
    CaseResult r{"natural_cubic_build/" + size, "3 natural cubic build, n = " + size, n, {}, 0.0, {}};
    if (n == 1'000'000) r.goal = {"best_ms", 25.0, false};
    r.timing = measure(
        reps,
        [&] {
            built.reset();   // free the last result outside the clock
            input = points;  // the API takes its points by value
        },
        [&] { built.emplace(natural_cubic_spline(std::move(input), Parameterization::ChordLength, {}, workspace)); });
    if (!*built) {
        std::fprintf(stderr, "bench: %s\n", built->error().c_str());
        std::exit(1);
    }
    r.checksum = checksum((*built)->tangents(), n);
    return r;
}

// [SECTION] 3, cold: the same build once, first in a fresh process, as a
// one-shot `splinelab info` or a page's first frame does it: the overload
// without a workspace and glibc's allocator at its defaults, so every page of
// the result and of the solver's scratch is new to the process and faults on
// first touch. One sample per process (scripts/bench.sh starts it several
// times); then, in the same process and under the same load, section 3's warm
// build of the same points, whose time the cold one is compared with.

// Native: minor page faults so far. Wasm cannot see them; it reports by how
// much the build grew the heap instead (the fresh pages, heap_growth_mb).
double heap_mb() {
#ifdef __EMSCRIPTEN__
    return double(emscripten_get_heap_size()) / (1024.0 * 1024.0);
#else
    return -1.0;
#endif
}

long minor_page_faults() {
#ifdef __EMSCRIPTEN__
    return -1;
#else
    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);
    return usage.ru_minflt;
#endif
}

void keep_freed_memory();

int run_cold_natural(const Options& o) {
    const std::size_t n = o.quick ? 10'000 : 1'000'000;
    std::vector<dvec2> points = random_walk(n);
    const long faults_before = minor_page_faults();
    const double heap_before = heap_mb();
    const double cpu_before = cpu_ms();
    const auto t0 = std::chrono::steady_clock::now();
    const auto built = natural_cubic_spline(std::move(points), Parameterization::ChordLength);
    const auto t1 = std::chrono::steady_clock::now();
    const double cold_cpu = cpu_ms() - cpu_before;
    const long faults = faults_before < 0 ? -1 : minor_page_faults() - faults_before;
    const double heap_growth = heap_before < 0.0 ? -1.0 : heap_mb() - heap_before;
    if (!built) {
        std::fprintf(stderr, "bench: %s\n", built.error().c_str());
        return 1;
    }
    const double cold_checksum = checksum(built->tangents(), n);
    keep_freed_memory();
    const CaseResult warm = bench_natural_cubic(o, n);
    if (warm.checksum != cold_checksum) {
        std::fprintf(stderr, "bench: cold and warm builds differ (checksums %.17g, %.17g)\n", cold_checksum,
                     warm.checksum);
        return 1;
    }
    std::printf("{\"case\":\"natural_cubic_cold/%zu\",\"platform\":\"%s\",\"points\":%zu,\"cold_ms\":%.4f,"
                "\"cold_cpu_ms\":%.4f,\"page_faults\":%ld,\"heap_growth_mb\":%.1f,\"warm_best_ms\":%.4f,\"warm_median_ms\":%.4f,"
                "\"warm_best_cpu_ms\":%.4f,\"checksum\":%.17g}\n",
                n, kPlatform, n, std::chrono::duration<double, std::milli>(t1 - t0).count(), cold_cpu, faults,
                heap_growth, warm.timing.best_ms, warm.timing.median_ms, warm.timing.best_cpu_ms, cold_checksum);
    return 0;
}

// [SECTION] 4: five levels of cubic B-spline subdivision of a closed polygon

CaseResult bench_subdivision(const Options& o) {
    const std::size_t n = o.quick ? 1'000 : 100'000;
    const int levels = 5;
    auto curve = SubdivisionCurve<dvec2>::create(random_points(n, 4), true, SubdivisionRule::cubic_bspline());
    if (!curve) {
        std::fprintf(stderr, "bench: %s\n", curve.error().c_str());
        std::exit(1);
    }
    std::vector<dvec2> out, scratch;
    std::size_t written = 0;
    CaseResult r{"subdivision_cubic_5", "4 cubic subdivision x5, closed " + std::to_string(n), n << levels, {}, 0.0,
                 {}};
    r.timing = measure(o.reps, [] {}, [&] {
        auto w = curve->refine_into(levels, out, scratch);
        written = w ? *w : 0;
    });
    if (written != r.points) {
        std::fprintf(stderr, "bench: subdivision wrote %zu points, expected %zu\n", written, r.points);
        std::exit(1);
    }
    r.checksum = checksum(out, written);
    return r;
}

// Warm memory: glibc serves large blocks with fresh mmap pages and trims a
// large free heap top back to the kernel, so without this every 10^6-point
// build would pay ~6,000 page faults for its result (tangents, parameters)
// and time the kernel's page zeroing rather than the spline. Fixed thresholds
// keep freed blocks in the heap for the next repetition. (Emscripten's
// allocator never returns memory, so wasm is warm after the first growth.)
void keep_freed_memory() {
#ifdef __GLIBC__
    mallopt(M_MMAP_THRESHOLD, 1 << 30);
    mallopt(M_TRIM_THRESHOLD, 1 << 30);
#endif
}

void print_memory() {
#ifdef __EMSCRIPTEN__
    std::printf("{\"case\":\"memory\",\"platform\":\"wasm\",\"heap_mb\":%.1f}\n",
                double(emscripten_get_heap_size()) / (1024.0 * 1024.0));
#else
    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);
    std::printf("{\"case\":\"memory\",\"platform\":\"native\",\"peak_rss_mb\":%.1f}\n",
                double(usage.ru_maxrss) / 1024.0);  // ru_maxrss is in KiB on Linux
#endif
}

}  // namespace

int main(int argc, char** argv) {
    splinelab::exercise::use_every_scene_support();  // the exercise checks' cases grade any demo
    Options o;
    bool no_malloc_tuning = false;
    bool cli_path = true;
    bool only_cli = false;
    std::size_t cli_max = 1'000'000;
    std::string cli_family;
    for (int i = 1; i < argc; ++i) {
        if (std::strcmp(argv[i], "--quick") == 0) {
            o.quick = true;
            o.reps = 2;
        } else if (std::strcmp(argv[i], "--no-cli") == 0) {
            cli_path = false;
        } else if (std::strcmp(argv[i], "--cli-only") == 0) {
            only_cli = true;
        } else if (std::strcmp(argv[i], "--cli-max") == 0 && i + 1 < argc) {
            cli_max = static_cast<std::size_t>(std::max(1000ll, std::atoll(argv[++i])));
        } else if (std::strcmp(argv[i], "--cli-family") == 0 && i + 1 < argc) {
            cli_family = argv[++i];
        } else if (std::strcmp(argv[i], "--cold-malloc") == 0) {
            no_malloc_tuning = true;
        } else if (std::strcmp(argv[i], "--cold") == 0 && i + 1 < argc && std::strcmp(argv[i + 1], "natural") == 0) {
            o.cold = argv[++i];
        } else if (std::strcmp(argv[i], "--reps") == 0 && i + 1 < argc) {
            o.reps = std::max(1, std::atoi(argv[++i]));
        } else {
            std::fprintf(stderr, "usage: %s [--quick] [--reps K] [--cold-malloc] [--no-cli | --cli-only] [--cli-max N] [--cli-family ID]\n"
                                 "       %s [--quick] [--reps K] --cold natural\n", argv[0], argv[0]);
            return 2;
        }
    }
    if (!o.cold.empty()) return run_cold_natural(o);  // before any allocator tuning: a fresh process's defaults
    if (!no_malloc_tuning) keep_freed_memory();
    std::vector<CaseResult> results;
    const auto run = [&](CaseResult r) {
        print_json(r, kPlatform);
        results.push_back(std::move(r));
    };
    if (!only_cli) {
        run(bench_sample_uniform(o));
        run(bench_evaluate_random(o));
        const std::vector<std::size_t> sizes = o.quick ? std::vector<std::size_t>{1'000, 10'000}
                                                       : std::vector<std::size_t>{1'000, 10'000, 100'000, 1'000'000};
        for (std::size_t n : sizes) run(bench_natural_cubic(o, n));
        run(bench_subdivision(o));
        bench_exercise_grading(o.reps, run);
    }
    if (cli_path) {
        std::vector<std::size_t> cli_sizes;
        for (std::size_t n = 1'000; n <= (o.quick ? 1'000 : cli_max); n *= 10) cli_sizes.push_back(n);
        bench_cli_path(cli_sizes, o.reps, cli_family, run);
    }
    print_memory();
    print_table(results, kPlatform);
    return 0;
}
