// The benchmark harness: best-of-k wall time, one JSON line per case, and a
// human table at the end. A benchmark, not a test: nothing here fails on time.
//
// Every case times `work` only; `setup` (copying inputs, dropping the last
// result) runs before each repetition outside the clock. One untimed warm-up
// repetition first touches every buffer, so page faults and the first growth
// of the allocator are not counted. Best-of-k is reported because the machine
// may be shared: the best run is the one least disturbed by other load.
#pragma once

#include <algorithm>
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

#ifdef __EMSCRIPTEN__
#include <emscripten/emscripten.h>
// CPU time of the node process (user + system), in milliseconds.
EM_JS(double, splinelab_bench_cpu_ms, (), { const u = process.cpuUsage(); return (u.user + u.system) / 1000; });
#else
#include <time.h>
#endif

namespace splinelab::bench {

// CPU time of this thread (native) or of the node process (wasm), in ms.
// Beside the wall time it shows how much of a repetition the scheduler gave
// to other processes: on a shared machine a run longer than a time slice is
// rarely left alone, whatever k is.
inline double cpu_ms() {
#ifdef __EMSCRIPTEN__
    return splinelab_bench_cpu_ms();
#else
    timespec t{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
    return double(t.tv_sec) * 1e3 + double(t.tv_nsec) * 1e-6;
#endif
}

// SplitMix64: the same sequence natively and in wasm (std:: distributions are
// implementation-defined), so both builds do identical work and print the same
// checksums.
class SplitMix {
public:
    explicit SplitMix(std::uint64_t seed) : state_(seed) {}
    std::uint64_t next() {
        std::uint64_t z = (state_ += 0x9e3779b97f4a7c15ull);
        z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
        z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
        return z ^ (z >> 31);
    }
    double uniform() { return double(next() >> 11) * 0x1.0p-53; }  // [0, 1)
    double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }

private:
    std::uint64_t state_;
};

struct Timing {
    double best_ms = 0.0;
    double median_ms = 0.0;
    double best_cpu_ms = 0.0;  // the least CPU time of any repetition
    int reps = 0;
};

template <class Setup, class Work>
Timing measure(int reps, Setup&& setup, Work&& work) {
    using clock = std::chrono::steady_clock;
    setup();
    work();  // warm-up, untimed
    std::vector<double> ms;
    ms.reserve(static_cast<std::size_t>(reps));
    double best_cpu = 1e300;
    for (int r = 0; r < reps; ++r) {
        setup();
        const double c0 = cpu_ms();
        const auto t0 = clock::now();
        work();
        const auto t1 = clock::now();
        best_cpu = std::min(best_cpu, cpu_ms() - c0);
        ms.push_back(std::chrono::duration<double, std::milli>(t1 - t0).count());
    }
    std::sort(ms.begin(), ms.end());
    return {ms.front(), ms[ms.size() / 2], best_cpu, reps};
}

// A goal on one metric: "mpoints_per_s" at least `value`, or "best_ms" at most.
struct Goal {
    const char* metric = "";  // "" = no absolute goal
    double value = 0.0;
    bool at_least = true;
};

struct CaseResult {
    std::string name;   // machine id, e.g. "natural_cubic_build/100000"
    std::string title;  // for the human table
    std::size_t points = 0;  // points produced (or consumed) per repetition
    Timing timing;
    double checksum = 0.0;
    Goal goal;

    double mpoints_per_s() const { return double(points) / (timing.best_ms * 1e3); }
    double ns_per_point() const { return timing.best_ms * 1e6 / double(points); }
    double metric(const char* name_of_metric) const {
        return std::string(name_of_metric) == "best_ms" ? timing.best_ms : mpoints_per_s();
    }
    bool goal_met() const {
        if (goal.metric[0] == '\0') return true;
        const double v = metric(goal.metric);
        return goal.at_least ? v >= goal.value : v <= goal.value;
    }
};

inline void print_json(const CaseResult& r, const char* platform) {
    std::printf("{\"case\":\"%s\",\"platform\":\"%s\",\"points\":%zu,\"reps\":%d,\"best_ms\":%.4f,"
                "\"median_ms\":%.4f,\"best_cpu_ms\":%.4f,\"mpoints_per_s\":%.2f,\"ns_per_point\":%.3f,\"checksum\":%.17g",
                r.name.c_str(), platform, r.points, r.timing.reps, r.timing.best_ms, r.timing.median_ms,
                r.timing.best_cpu_ms, r.mpoints_per_s(), r.ns_per_point(), r.checksum);
    if (r.goal.metric[0] != '\0') {
        std::printf(",\"goal_metric\":\"%s\",\"goal_value\":%g,\"goal_at_least\":%s", r.goal.metric, r.goal.value,
                    r.goal.at_least ? "true" : "false");
    }
    std::printf("}\n");
    std::fflush(stdout);
}

inline std::string goal_text(const Goal& g) {
    if (g.metric[0] == '\0') return "-";
    char buf[64];
    if (std::string(g.metric) == "best_ms") std::snprintf(buf, sizeof buf, "<= %g ms", g.value);
    else std::snprintf(buf, sizeof buf, ">= %g M pts/s", g.value);
    return buf;
}

inline void print_table(const std::vector<CaseResult>& results, const char* platform) {
    std::printf("\n%-40s %10s %10s %10s %10s %9s  %-16s %s\n", "case", "best ms", "median ms", "cpu ms",
                "M pts/s", "ns/pt", "goal (native)", "status");
    for (const CaseResult& r : results) {
        const bool has_goal = r.goal.metric[0] != '\0';
        std::printf("%-40s %10.3f %10.3f %10.3f %10.1f %9.3f  %-16s %s\n", r.title.c_str(), r.timing.best_ms,
                    r.timing.median_ms, r.timing.best_cpu_ms, r.mpoints_per_s(), r.ns_per_point(), goal_text(r.goal).c_str(),
                    has_goal ? (r.goal_met() ? "met" : "MISSED") : "-");
    }
    std::printf("(%s; best of k repetitions after one warm-up; status is against the native goal)\n", platform);
}

}  // namespace splinelab::bench
