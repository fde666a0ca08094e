// The desktop app's language: --lang CODE, else the environment's
// (LC_ALL, LC_MESSAGES, LANG) when the build has a catalog for it; the
// catalog and the locale's font are the files the build makes in its
// locale/ folder (cmake/Catalogs.cmake), the same ones the site serves.
#pragma once

#include <string>

#include "ui/app.hpp"

namespace splinelab::native {

// The folder with <locale>.json and fonts/<locale>.ttf: $SPLINELAB_LOCALE_DIR,
// else the build's own.
std::string locale_folder();

// The locale to use: `option` if given, else the environment's language
// when the folder has it ("ko_KR.UTF-8" -> "ko"), else "" (English).
std::string chosen_locale(const std::string& option, const std::string& folder);

// Installs the locale's catalog and font in the app; "" and "en" are English.
Result<void> load_locale(ui::App& app, const std::string& locale, const std::string& folder);

}  // namespace splinelab::native
