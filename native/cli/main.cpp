// splinelab: the command-line tool. Reads one state document (the format of
// docs/state-format.md, the same as the URL and the app's files) and samples
// the curve, summarises it, or draws it as SVG.
//
//   splinelab sample STATE.json [--samples N]
//   splinelab info   STATE.json
//   splinelab svg    STATE.json [--polygon] [--width W] [--height H]
//
// Exit codes: 0 done, 2 bad usage or invalid state (one line on stderr).
#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "commands.hpp"
#include "state/scene_document.hpp"

namespace {

constexpr int kExitUsage = 2;

const char* const kUsage =
    "usage: splinelab <command> STATE.json [options]\n"
    "\n"
    "Reads a Spline Lab state document (docs/state-format.md; '-' reads stdin;\n"
    "at most 256 MiB).\n"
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
    "\n"
    "The curve demos: bezier, lagrange, hermite, catmull-rom, natural-cubic,\n"
    "natural-cubic-closed, bspline, nurbs, subdivision.\n"
    "Exit status: 0 on success, 2 on bad usage or an invalid state.\n";

int fail(const std::string& message) {
    std::string line = message;
    for (char& c : line)
        if (c == '\n' || c == '\r') c = ' ';
    std::fprintf(stderr, "splinelab: %s\n", line.c_str());
    return kExitUsage;
}

// Reads at most one byte more than the local-file limit (256 MiB; links and
// messages keep 1 MiB), so that an oversized document is refused, not read whole.
bool read_state(const std::string& path, std::string& text, std::string& error) {
    std::FILE* f = path == "-" ? stdin : std::fopen(path.c_str(), "rb");
    if (!f) {
        error = "cannot read " + path + ": " + std::strerror(errno);
        return false;
    }
    const std::size_t cap = splinelab::state::limits::kMaxLocalFileBytes + 1;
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
        error = path + ": state is too large (limit " + std::to_string(splinelab::state::limits::kMaxLocalFileBytes) + " bytes)";
        return false;
    }
    return true;
}

bool parse_integer(const std::string& text, long long lo, long long hi, long long& value) {
    if (text.empty()) return false;
    char* end = nullptr;
    errno = 0;
    const long long v = std::strtoll(text.c_str(), &end, 10);
    if (errno != 0 || *end != '\0' || v < lo || v > hi) return false;
    value = v;
    return true;
}

struct Options {
    std::string command;
    std::string state_path;
    bool have_state = false;
    long long samples = splinelab::cli::kDefaultSamples;
    splinelab::cli::SvgOptions svg;
    bool help = false;
};

// Options may come before or after the state path; "--name value" and
// "--name=value" both work.
bool parse_arguments(int argc, char** argv, Options& o, std::string& error) {
    std::vector<std::string> args(argv + 1, argv + argc);
    for (const auto& a : args)
        if (a == "--help" || a == "-h") {
            o.help = true;
            return true;
        }
    if (args.empty()) {
        error = "missing command (try 'splinelab --help')";
        return false;
    }
    o.command = args[0];
    if (o.command == "help") {
        o.help = true;
        return true;
    }
    if (o.command != "sample" && o.command != "info" && o.command != "state" && o.command != "svg") {
        error = "unknown command \"" + o.command +
                "\" (the commands are sample, info, state, svg; try 'splinelab --help')";
        return false;
    }
    for (std::size_t i = 1; i < args.size(); ++i) {
        std::string name = args[i], value;
        bool inline_value = false;
        if (name.size() > 2 && name.compare(0, 2, "--") == 0) {
            const auto eq = name.find('=');
            if (eq != std::string::npos) {
                value = name.substr(eq + 1);
                name = name.substr(0, eq);
                inline_value = true;
            }
        } else {
            if (o.have_state) {
                error = "unexpected argument \"" + name + "\" (one state file per call)";
                return false;
            }
            o.state_path = name;
            o.have_state = true;
            continue;
        }
        auto take_value = [&]() {
            if (inline_value) return true;
            if (i + 1 >= args.size()) return false;
            value = args[++i];
            return true;
        };
        const bool is_svg = o.command == "svg";
        if (name == "--samples" && o.command == "sample") {
            if (!take_value() || !parse_integer(value, splinelab::cli::kMinSamples, splinelab::cli::kMaxSamples, o.samples)) {
                error = "--samples must be a whole number from 2 to 10000000, got \"" + value + "\"";
                return false;
            }
        } else if ((name == "--width" || name == "--height") && is_svg) {
            long long v = 0;
            if (!take_value() || !parse_integer(value, 16, 20000, v)) {
                error = name + " must be a whole number of pixels from 16 to 20000, got \"" + value + "\"";
                return false;
            }
            (name == "--width" ? o.svg.width : o.svg.height) = static_cast<double>(v);
        } else if (name == "--polygon" && is_svg && !inline_value) {
            o.svg.polygon = true;
        } else {
            error = "unknown option \"" + args[i] + "\" for " + o.command + " (try 'splinelab --help')";
            return false;
        }
    }
    if (!o.have_state) {
        error = "missing STATE.json for " + o.command + " ('-' reads stdin)";
        return false;
    }
    return true;
}

}  // namespace

int main(int argc, char** argv) {
    Options o;
    std::string error;
    if (!parse_arguments(argc, argv, o, error)) return fail(error);
    if (o.help) {
        std::fputs(kUsage, stdout);
        return 0;
    }
    std::string text;
    if (!read_state(o.state_path, text, error)) return fail(error);

    splinelab::Result<bool> done = false;
    if (o.command == "sample") done = splinelab::cli::run_sample(text, o.samples, stdout);
    else if (o.command == "info") done = splinelab::cli::run_info(text, stdout);
    else if (o.command == "state") done = splinelab::cli::run_state(text, stdout);
    else done = splinelab::cli::run_svg(text, o.svg, stdout);
    const std::string where = o.state_path == "-" ? "<stdin>" : o.state_path;
    if (!done) return fail(where + ": " + done.error());
    if (std::fflush(stdout) != 0) return fail("cannot write the output");
    return 0;
}
