#include "command_line.hpp"

#include <cstdio>
#include <cstdlib>

namespace splinelab::native {

// i18n: not shown (the terminal, like the CLI, stays English)
const char* usage() {
    return "usage: splinelab-app [--demo ID] [--scale 1..3] [--theme light|dark] [--embed] [--lang CODE]\n"
           "                     [--state FILE.json] [--exercise FILE.json [--seed N]]\n"
           "                     [--size WxH] [--select POINT]\n"
           "                     [--screenshot OUT.png [--frames N]] [--hear OUT.wav] [--list-demos]\n";
}

// Its errors go to the terminal with the usage, in English like the CLI.  i18n: not shown
CommandLine parse_command_line(int argc, char** argv) {
    CommandLine cl;
    for (int i = 1; i < argc; ++i) {
        const std::string arg = argv[i];
        const auto value = [&](const char* name) -> std::string {
            if (i + 1 >= argc) {
                cl.error = std::string(name) + " needs a value";  // i18n: not shown
                return {};
            }
            return argv[++i];
        };
        if (arg == "--help" || arg == "-h") cl.help = true;
        else if (arg == "--list-demos") cl.list_demos = true;
        else if (arg == "--demo") cl.options.emplace_back("demo", value("--demo"));
        else if (arg == "--scale") cl.options.emplace_back("scale", value("--scale"));
        else if (arg == "--theme") cl.options.emplace_back("theme", value("--theme"));
        else if (arg == "--embed") cl.options.emplace_back("embed", "1");
        else if (arg == "--select") cl.options.emplace_back("select", value("--select"));
        else if (arg == "--state") cl.state_file = value("--state");
        else if (arg == "--exercise") cl.exercise_file = value("--exercise");
        else if (arg == "--seed") cl.seed = value("--seed");
        else if (arg == "--lang") cl.lang = value("--lang");
        else if (arg == "--screenshot") cl.screenshot = value("--screenshot");
        else if (arg == "--hear") cl.hear = value("--hear");
        else if (arg == "--frames") cl.frames = std::atoi(value("--frames").c_str());
        else if (arg == "--size") {
            const std::string s = value("--size");
            if (std::sscanf(s.c_str(), "%dx%d", &cl.width, &cl.height) != 2 || cl.width < 64 || cl.height < 64 ||
                cl.width > 8192 || cl.height > 8192)
                cl.error = "--size must be WxH between 64 and 8192, got \"" + s + "\"";  // i18n: not shown
        } else cl.error = "unknown argument \"" + arg + "\"";  // i18n: not shown
        if (!cl.error.empty()) break;
    }
    if (cl.frames < 1 || cl.frames > 1000) cl.error = "--frames must be 1..1000";  // i18n: not shown
    if (!cl.seed.empty() && cl.exercise_file.empty() && cl.error.empty()) cl.error = "--seed needs --exercise";  // i18n: not shown
    return cl;
}

}  // namespace splinelab::native
