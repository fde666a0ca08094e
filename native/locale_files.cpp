#include "locale_files.hpp"

#include <cstdlib>
#include <fstream>
#include <iterator>
#include <vector>

#include "i18n/translate.hpp"

namespace splinelab::native {
namespace {

bool read_bytes(const std::string& path, std::string& out) {
    std::ifstream in(path, std::ios::binary);
    if (!in) return false;
    out.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    return true;
}

bool exists(const std::string& path) { return std::ifstream(path).good(); }

// A locale code as the files name it: "ko_KR.UTF-8" -> "ko", "en-XA" stays.
std::string file_locale(std::string code) {
    for (char& c : code)
        if (c == '_') c = '-';
    const std::size_t dot = code.find_first_of(".@");
    if (dot != std::string::npos) code.resize(dot);
    return code;
}

}  // namespace

std::string locale_folder() {
    if (const char* env = std::getenv("SPLINELAB_LOCALE_DIR"); env && *env) return env;
    return SPLINELAB_LOCALE_DIR;
}

std::string chosen_locale(const std::string& option, const std::string& folder) {
    if (!option.empty()) return file_locale(option);
    for (const char* var : {"LC_ALL", "LC_MESSAGES", "LANG"}) {
        const char* value = std::getenv(var);
        if (!value || !*value) continue;
        const std::string code = file_locale(value);
        for (const std::string& candidate : {code, code.substr(0, code.find('-'))})
            if (exists(folder + "/" + candidate + ".json")) return candidate;
        return {};  // the first variable set decides, as in gettext
    }
    return {};
}

Result<void> load_locale(ui::App& app, const std::string& locale, const std::string& folder) {
    if (locale.empty() || locale == "en") return app.set_locale({}, {});
    std::string catalog, font;
    if (!read_bytes(folder + "/" + locale + ".json", catalog))
        return make_error(ErrorCode::invalid, "lang", N_("No catalog for the language \"{locale}\" in {folder}."),
                          {{"locale", locale}, {"folder", folder}});
    read_bytes(folder + "/fonts/" + locale + ".ttf", font);  // optional: the UI font may cover the script
    return app.set_locale(catalog, std::vector<unsigned char>(font.begin(), font.end()));
}

}  // namespace splinelab::native
