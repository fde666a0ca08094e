// Switching the language: the catalog becomes the one tr() reads, and the
// font atlas is rebuilt with the glyphs its texts use (core/ui/fonts.cpp).
#include "app.hpp"
#include "fonts.hpp"
#include "i18n/catalog.hpp"
#include "state/json_fields.hpp"

namespace splinelab::ui {

Result<void> App::set_locale(std::string_view catalog_json, std::vector<unsigned char> font_ttf) {
    if (catalog_json.empty()) {
        i18n::install(i18n::Catalog());
        set_locale_font({}, {});
    } else {
        Result<i18n::Catalog> catalog = i18n::Catalog::parse(catalog_json);
        if (!catalog) return catalog.failure();
        const std::string glyph_text = catalog->all_text();
        i18n::install(std::move(catalog).value());
        set_locale_font(std::move(font_ttf), glyph_text);
    }
    font_key_ = 0.0f;  // prepare_frame rebuilds the atlas
    if (exercise_) {
        exercise_->relocalize();
        exercise_->update_live(state::Json::parse(exercise_accepted_, nullptr, false));
        ++exercise_revision_;  // the page redraws its exercise texts
    }
    return {};
}

std::string App::locale() const { return i18n::active_locale(); }

}  // namespace splinelab::ui
