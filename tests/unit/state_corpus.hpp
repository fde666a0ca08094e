// The scene documents every reader test runs over: each example of
// docs/state-format.md and the fuzz regressions of both state targets
// (tests/fuzz/regression/{state_cli,app_load}), by name, in a fixed order.
// Needs SPLINELAB_STATE_FORMAT_DOC and SPLINELAB_FUZZ_REGRESSION_DIR.
#pragma once

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

namespace splinelab::test {

struct StateDocument {
    std::string name;
    std::string text;
};

inline std::string file_text(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

inline std::vector<StateDocument> state_corpus() {
    std::vector<StateDocument> out;
    const std::string doc = file_text(SPLINELAB_STATE_FORMAT_DOC);
    const std::regex block("```json\\n([\\s\\S]*?)```");
    int n = 0;
    for (auto it = std::sregex_iterator(doc.begin(), doc.end(), block); it != std::sregex_iterator(); ++it)
        out.push_back({"docs/state-format.md example " + std::to_string(n++), (*it)[1].str()});
    for (const char* target : {"state_cli", "app_load"}) {
        const std::filesystem::path dir = std::filesystem::path(SPLINELAB_FUZZ_REGRESSION_DIR) / target;
        std::vector<std::filesystem::path> files;
        for (const auto& entry : std::filesystem::directory_iterator(dir))
            if (entry.path().extension() == ".json") files.push_back(entry.path());
        std::sort(files.begin(), files.end());
        for (const auto& path : files) out.push_back({std::string(target) + "/" + path.filename().string(), file_text(path)});
    }
    return out;
}

}  // namespace splinelab::test
