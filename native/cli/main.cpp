// splinelab: the command-line tool. Reads state documents (the format of
// docs/state-format.md, the same as the URL and the app's files) and
// samples the curve, summarises it or draws it as SVG; grades what students
// hand in against an exercise (docs/exercise-format.md) or against the
// exact curve (compare).
//
// Exit codes: 0 done (or passed), 1 graded and failed (check, compare),
// 2 bad usage or an invalid document (one line on stderr).
#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <sys/stat.h>

#if defined(__GLIBC__)
#include <malloc.h>
#endif

#include "arguments.hpp"
#include "commands.hpp"
#include "compare_samples.hpp"
#include "curve_document.hpp"
#include "exercise/scene_support.hpp"
#include "exercise_commands.hpp"
#include "state/limits.hpp"

namespace {

constexpr int kExitUsage = 2;

const char* const kUsage =
    "usage: splinelab <command> FILE... [options]\n"
    "\n"
    "Reads Spline Lab state documents (docs/state-format.md) and exercises\n"
    "(docs/exercise-format.md); '-' reads stdin; at most 256 MiB a file.\n"
    "\n"
    "commands:\n"
    "  sample STATE.json [--samples N]   CSV u,x,y (3D: u,x,y,z): N parameters spread\n"
    "                                    uniformly over the whole domain, endpoints\n"
    "                                    included (default 101, 2..10000000).\n"
    "                                    subdivision: the refined polygon as i,x,y\n"
    "                                    camera-path: u,x,y,z,qw,qx,qy,qz, the camera's\n"
    "                                    position and orientation quaternion\n"
    "  info STATE.json                   JSON: domain, parameters, segments, and the\n"
    "                                    continuity (C0 C1 C2 G1 G2) at every joint\n"
    "  state STATE.json                  JSON: the document as read, every default\n"
    "                                    written out (reads back to the same scene)\n"
    "  svg STATE.json [--polygon] [--width W] [--height H]\n"
    "                                    a standalone SVG figure of the curve, fitted\n"
    "                                    with a margin, y up (default 800x600);\n"
    "                                    --polygon adds the control polygon and points.\n"
    "                                    3D scenes are drawn onto the x-y plane\n"
    "  check EXERCISE.json ANSWER.json [--seed N]\n"
    "                                    JSON: the grade of a handed-in scene (a\n"
    "                                    state document, or an answer document\n"
    "                                    with the seed and the answers): score,\n"
    "                                    and per goal pass, measured value and\n"
    "                                    feedback. Exit 0 all passed, 1 not\n"
    "  check --validate EXERCISE.json [--seed N]\n"
    "                                    the exercise itself: its solution passes,\n"
    "                                    its start and its mistakes fail; on seeds\n"
    "                                    0..99 when it has 'vary' (else seed 0)\n"
    "  exercise EXERCISE.json [--seed N] JSON: the variant's starting state\n"
    "                                    document (default seed 0)\n"
    "  compare SCENE.json SAMPLES.csv [--tolerance T]\n"
    "                                    JSON: a student's samples u,x,y[,z] (as\n"
    "                                    sample writes them; subdivision: i,x,y)\n"
    "                                    against the exact curve: the worst row,\n"
    "                                    its distance; pass when every row is\n"
    "                                    within T scene units (default 1e-6).\n"
    "                                    Exit 0 passed, 1 failed\n"
    "\n"
    "The curve demos: bezier, lagrange, hermite, catmull-rom, natural-cubic,\n"
    "natural-cubic-closed, bspline, nurbs, subdivision.\n"
    "Exit status: 0 on success, 1 when check or compare grades a fail,\n"
    "2 on bad usage or an invalid document.\n";

int fail(const std::string& message) {
    std::string line = message;
    for (char& c : line)
        if (c == '\n' || c == '\r') c = ' ';
    std::fprintf(stderr, "splinelab: %s\n", line.c_str());
    return kExitUsage;
}

std::string display_name(const std::string& path) { return path == "-" ? "<stdin>" : path; }

std::string file_too_large(const std::string& path) {
    return display_name(path) + ": the file is too large (limit " +
           std::to_string(splinelab::state::limits::kMaxLocalFileBytes) + " bytes)";
}

// Reads at most one byte more than the local-file limit (256 MiB; links and
// messages keep 1 MiB), so that an oversized document is refused, not read whole.
bool read_document(const std::string& path, std::string& text, std::string& error) {
    std::FILE* f = path == "-" ? stdin : std::fopen(path.c_str(), "rb");
    if (!f) {
        error = "cannot read " + path + ": " + std::strerror(errno);
        return false;
    }
    const std::size_t cap = splinelab::state::limits::kMaxLocalFileBytes + 1;
    // A file's text in one allocation of its size: growing by doubling would
    // briefly hold one and a half copies of a large document.
    if (f != stdin && std::fseek(f, 0, SEEK_END) == 0) {
        const long size = std::ftell(f);
        std::rewind(f);
        if (size > 0) text.reserve(std::min(static_cast<std::size_t>(size), cap));
    }
    std::vector<char> buf(64 * 1024);
    while (text.size() < cap) {
        const std::size_t n = std::fread(buf.data(), 1, std::min(buf.size(), cap - text.size()), f);
        if (n == 0) break;
        text.append(buf.data(), n);
    }
    const bool failed = std::ferror(f) != 0;
    if (f != stdin) std::fclose(f);
    if (failed) {
        error = "cannot read " + path;
        return false;
    }
    if (text.size() > splinelab::state::limits::kMaxLocalFileBytes) {
        error = file_too_large(path);
        return false;
    }
    return true;
}

using ParsedDocument = splinelab::Result<splinelab::state::SceneDocument>;

// A state document for sample, info, state and svg, parsed as it is read from
// a file of known size: at 10^6 points its text is larger than the points it
// carries, and is never held whole beside them. Anything but a regular file
// (standard input, a pipe, a directory) is read into memory first
// (read_document, with its limit and messages). None, with `error`, when the
// file cannot be read; a document's own faults are in the result.
std::optional<ParsedDocument> parse_state_file(const std::string& path, std::string& error) {
    struct stat file {};
    std::vector<char> buffer(256 * 1024);
    std::ifstream in;
    in.rdbuf()->pubsetbuf(buffer.data(), static_cast<std::streamsize>(buffer.size()));
    if (path != "-" && ::stat(path.c_str(), &file) == 0 && S_ISREG(file.st_mode)) in.open(path, std::ios::binary);
    if (!in.is_open()) {
        std::string text;
        if (!read_document(path, text, error)) return std::nullopt;
        return splinelab::cli::parse_local_document(std::move(text));
    }
    const auto size = static_cast<std::size_t>(file.st_size);
    if (size > splinelab::state::limits::kMaxLocalFileBytes) {
        error = file_too_large(path);
        return std::nullopt;
    }
    ParsedDocument doc = splinelab::cli::parse_local_document(in, size);
    if (in.bad()) {
        error = "cannot read " + path;
        return std::nullopt;
    }
    return doc;
}

// The state commands: one document in, output on stdout.
int run_state_command(const splinelab::cli::Arguments& o) {
    std::string error;
    std::optional<ParsedDocument> doc = parse_state_file(o.files[0], error);
    if (!doc) return fail(error);
    splinelab::Result<bool> done = false;
    if (o.command == "sample") done = splinelab::cli::run_sample(std::move(*doc), o.samples, stdout);
    else if (o.command == "info") done = splinelab::cli::run_info(std::move(*doc), stdout);
    else if (o.command == "state") done = splinelab::cli::run_state(std::move(*doc), stdout);
    else done = splinelab::cli::run_svg(std::move(*doc), o.svg, stdout);
    if (!done) return fail(display_name(o.files[0]) + ": " + done.error());
    return 0;
}

// The scene is read whole; the samples are streamed from their file.
int run_compare_command(const splinelab::cli::Arguments& o) {
    std::string scene, error;
    if (!read_document(o.files[0], scene, error)) return fail(error);
    const std::string& path = o.files[1];
    std::FILE* samples = path == "-" ? stdin : std::fopen(path.c_str(), "rb");
    if (!samples) return fail("cannot read " + path + ": " + std::strerror(errno));
    auto graded = splinelab::cli::run_compare(scene, display_name(o.files[0]), samples, display_name(path),
                                              o.tolerance, stdout);
    if (samples != stdin) std::fclose(samples);
    if (!graded) return fail(graded.error());
    return graded.value();
}

// The exercise is read first, so that a bad exercise is named before the answer.
int run_exercise_command(const splinelab::cli::Arguments& o) {
    splinelab::cli::NamedText exercise{display_name(o.files[0]), {}}, answer;
    std::string error;
    if (!read_document(o.files[0], exercise.text, error)) return fail(error);
    splinelab::Result<int> status = 0;
    if (o.command == "exercise") {
        auto done = splinelab::cli::run_exercise(exercise, o.seed, stdout);
        if (!done) return fail(done.error());
    } else if (o.validate) {
        auto done = splinelab::cli::run_validate(exercise, o.seed, stdout);
        if (!done) return fail(done.error());
    } else {
        answer.name = display_name(o.files[1]);
        if (!read_document(o.files[1], answer.text, error)) return fail(error);
        status = splinelab::cli::run_check(exercise, answer, o.seed, stdout);
        if (!status) return fail(status.error());
    }
    return status.value();
}

}  // namespace

// A command holds a few arrays of millions of points, one after another (the
// text, the scene, the curve, a subdivision level). glibc raises its mmap
// threshold to the size of each large block freed, up to 32 MiB, so the next
// ones come from the heap and stay resident after they are freed. A fixed
// threshold gives every block over 1 MiB back to the system when freed.
static void return_large_blocks_when_freed() {
#if defined(__GLIBC__)
    mallopt(M_MMAP_THRESHOLD, 1 << 20);
#endif
}

int main(int argc, char** argv) {
    return_large_blocks_when_freed();
    // The tool grades any demo's exercises and links no demo.
    splinelab::exercise::use_every_scene_support();
    auto parsed = splinelab::cli::parse_arguments(std::vector<std::string>(argv + 1, argv + argc));
    if (!parsed) return fail(parsed.error());
    const splinelab::cli::Arguments& o = parsed.value();
    if (o.help) {
        std::fputs(kUsage, stdout);
        return 0;
    }
    int status = kExitUsage;
    if (o.command == "compare") status = run_compare_command(o);
    else if (o.command == "check" || o.command == "exercise") status = run_exercise_command(o);
    else status = run_state_command(o);
    if (std::fflush(stdout) != 0) return fail("cannot write the output");
    return status;
}
