#include "arguments.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>

#include "exercise/seeded_random.hpp"

namespace splinelab::cli {
namespace {

bool parse_integer(const std::string& text, long long lo, long long hi, long long& value) {
    if (text.empty()) return false;
    char* end = nullptr;
    errno = 0;
    const long long v = std::strtoll(text.c_str(), &end, 10);
    if (errno != 0 || *end != '\0' || v < lo || v > hi) return false;
    value = v;
    return true;
}

bool parse_number(const std::string& text, double& value) {
    if (text.empty()) return false;
    char* end = nullptr;
    const double v = std::strtod(text.c_str(), &end);
    if (*end != '\0' || !std::isfinite(v)) return false;
    value = v;
    return true;
}

struct CommandShape {
    const char* name;
    const char* files;  // for messages: "STATE.json"
    std::size_t count;  // files it takes
};

const CommandShape kCommands[] = {
    {"sample", "STATE.json", 1},
    {"info", "STATE.json", 1},
    {"state", "STATE.json", 1},
    {"svg", "STATE.json", 1},
    {"check", "EXERCISE.json ANSWER.json", 2},
    {"exercise", "EXERCISE.json", 1},
    {"compare", "SCENE.json SAMPLES.csv", 2},
};

const CommandShape* find_command(const std::string& name) {
    for (const auto& c : kCommands)
        if (name == c.name) return &c;
    return nullptr;
}

}  // namespace

Result<Arguments> parse_arguments(const std::vector<std::string>& args) {
    Arguments o;
    for (const auto& a : args)
        if (a == "--help" || a == "-h") {
            o.help = true;
            return o;
        }
    if (args.empty()) return make_error("missing command (try 'splinelab --help')");
    o.command = args[0];
    if (o.command == "help") {
        o.help = true;
        return o;
    }
    const CommandShape* shape = find_command(o.command);
    if (!shape)
        return make_error(
            "unknown command \"" + o.command +
            "\" (the commands are sample, info, state, svg, check, exercise, compare; try 'splinelab --help')");
    const std::string& cmd = o.command;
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
            o.files.push_back(name);
            continue;
        }
        auto take_value = [&]() {
            if (inline_value) return true;
            if (i + 1 >= args.size()) return false;
            value = args[++i];
            return true;
        };
        if (name == "--samples" && cmd == "sample") {
            if (!take_value() || !parse_integer(value, kMinSamples, kMaxSamples, o.samples))
                return make_error("--samples must be a whole number from 2 to 10000000, got \"" + value + "\"");
        } else if ((name == "--width" || name == "--height") && cmd == "svg") {
            long long v = 0;
            if (!take_value() || !parse_integer(value, 16, 20000, v))
                return make_error(name + " must be a whole number of pixels from 16 to 20000, got \"" + value + "\"");
            (name == "--width" ? o.svg.width : o.svg.height) = static_cast<double>(v);
        } else if (name == "--polygon" && cmd == "svg" && !inline_value) {
            o.svg.polygon = true;
        } else if (name == "--validate" && cmd == "check" && !inline_value) {
            o.validate = true;
        } else if (name == "--seed" && (cmd == "check" || cmd == "exercise")) {
            long long v = 0;
            if (!take_value() || !parse_integer(value, 0, static_cast<long long>(exercise::kMaxSeed), v))
                return make_error("--seed must be a whole number from 0 to " + std::to_string(exercise::kMaxSeed) +
                                  ", got \"" + value + "\"");
            o.seed = static_cast<std::uint64_t>(v);
        } else if (name == "--tolerance" && cmd == "compare") {
            if (!take_value() || !parse_number(value, o.tolerance) || o.tolerance < 0)
                return make_error("--tolerance must be a number of scene units, 0 or more, got \"" + value + "\"");
        } else {
            return make_error("unknown option \"" + args[i] + "\" for " + cmd + " (try 'splinelab --help')");
        }
    }
    const std::size_t want = o.validate ? 1 : shape->count;
    const std::string files = o.validate ? "EXERCISE.json" : shape->files;
    if (o.files.size() < want)
        return make_error("missing " + files + " for " + cmd +
                          (want == 1 ? "" : " (" + std::to_string(want) + " files)") + " ('-' reads stdin)");
    if (o.files.size() > want)
        return make_error("unexpected argument \"" + o.files[want] + "\" (" + cmd + (o.validate ? " --validate" : "") +
                          " takes " + files + ")");
    if (o.files.size() == 2 && o.files[0] == "-" && o.files[1] == "-")
        return make_error("only one of the files can be '-' (stdin)");
    return o;
}

}  // namespace splinelab::cli
