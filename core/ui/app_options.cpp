#include "app_options.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include "i18n/translate.hpp"

namespace splinelab::ui {

using i18n::format;
using i18n::tr;

AppOptions parse_app_options(const KeyValues& pairs, std::vector<std::string>& warnings) {
    AppOptions o;
    for (const auto& [key, value] : pairs) {
        if (key == "demo") {
            o.demo = value;
        } else if (key == "scale") {
            char* end = nullptr;
            const double s = std::strtod(value.c_str(), &end);
            if (end == value.c_str() || *end != '\0' || !std::isfinite(s) || s < 1.0 || s > 3.0)
                warnings.push_back(format(tr("scale must be a number from 1 to 3, got \"{value}\""), {{"value", value}}));
            else
                o.ui_scale = static_cast<float>(s);
        } else if (key == "theme") {
            if (value == "dark" || value == "light") o.dark = value == "dark";
            // TRANSLATORS: "light" and "dark" are the option's values in the link: keep them.
            else warnings.push_back(format(tr("theme must be light or dark, got \"{value}\""), {{"value", value}}));
        } else if (key == "embed") {
            o.embed = value.empty() || value == "1" || value == "true";
        } else if (key == "notice") {
            o.notice = value.substr(0, 300);
        } else if (key == "select") {
            char* end = nullptr;
            const long i = std::strtol(value.c_str(), &end, 10);
            if (end == value.c_str() || *end != '\0' || i < 0 || i > 100000)
                warnings.push_back(format(tr("select must be a point index from 0, got \"{value}\""), {{"value", value}}));
            else
                o.select = static_cast<int>(i);
        } else if (key == "state") {
            o.state_json = value;
        } else if (key == "lang") {
            o.lang = value.substr(0, 35);  // a BCP 47 tag; the page chooses the catalog from it
        } else {
            warnings.push_back(format(tr("unknown option \"{name}\""), {{"name", key}}));
        }
    }
    return o;
}

}  // namespace splinelab::ui
