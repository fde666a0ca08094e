// Desktop command line: --key value pairs become the same key=value options
// the web page reads from its URL, plus the native-only screenshot flags.
#pragma once

#include <string>
#include <vector>

#include "ui/app_options.hpp"

namespace splinelab::native {

struct CommandLine {
    splinelab::ui::KeyValues options;  // --demo, --scale, --theme, --embed
    std::string state_file;            // --state FILE (read and passed on as state=...)
    std::string exercise_file;         // --exercise FILE: opened as an exercise (App::open_exercise)
    std::string seed;                  // --seed N or text: the exercise's variant
    std::string lang;                  // --lang CODE: the UI's language (else the environment's)
    std::string screenshot;            // --screenshot out.png
    std::string hear;                  // --hear out.wav: the audio trace ("y" key) as a file, no window
    int width = 1280, height = 800;    // --size WxH
    int frames = 3;                    // --frames N before the screenshot
    std::string error;                 // non-empty: print usage and exit 2
    bool help = false;
    bool list_demos = false;           // --list-demos: print the registered ids
};

CommandLine parse_command_line(int argc, char** argv);
const char* usage();

}  // namespace splinelab::native
