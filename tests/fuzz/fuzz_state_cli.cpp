// libFuzzer target: a state document through everything the CLI does with it.
// The input is the document text; the CLI's own commands (native/cli) read
// it, build the curve, and run sample, info and svg on what they accept.
// A crash, a sanitizer report, a leak or a hang is a finding; a refused
// document is the expected answer to garbage.
//
// With SPLINELAB_FUZZ_FINITE=1 in the environment, an accepted document whose
// output contains nan or inf also counts as a finding: every number the CLI
// prints must be finite.
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include "cli/commands.hpp"
#include "cli/curve_document.hpp"

namespace {

// The commands write to a FILE*: a memory stream, so that the output can be
// checked for non-finite numbers without touching the disk.
struct Capture {
    char* data = nullptr;
    std::size_t size = 0;
    std::FILE* file = open_memstream(&data, &size);
    ~Capture() {
        if (file) std::fclose(file);
        std::free(data);
    }
    std::string text() {
        std::fflush(file);
        return std::string(data ? data : "", size);
    }
};

bool check_finite_output() {
    const char* v = std::getenv("SPLINELAB_FUZZ_FINITE");
    return v && std::strcmp(v, "1") == 0;
}

void expect_finite(const std::string& output, const char* command) {
    for (const char* bad : {"nan", "inf"}) {
        if (output.find(bad) != std::string::npos) {
            std::fprintf(stderr, "fuzz_state_cli: %s printed \"%s\" for an accepted document\n", command, bad);
            std::abort();
        }
    }
}

template <class Run>
void run_command(const char* command, Run&& run) {
    static const bool finite = check_finite_output();
    Capture out;
    if (!out.file) return;
    const splinelab::Result<bool> done = run(out.file);
    if (done && finite) expect_finite(out.text(), command);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string text(reinterpret_cast<const char*>(data), size);
    using namespace splinelab::cli;
    run_command("sample", [&](std::FILE* out) { return run_sample(parse_local_document(text), 33, out); });
    run_command("info", [&](std::FILE* out) { return run_info(parse_local_document(text), out); });
    SvgOptions svg;
    svg.polygon = true;
    run_command("svg", [&](std::FILE* out) { return run_svg(parse_local_document(text), svg, out); });
    return 0;
}
