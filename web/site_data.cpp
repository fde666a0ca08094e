// What the site generator (scripts/make_site.mjs) asks the registry at build
// time: the demos' page text and each demo's gallery thumbnail. A separate
// node-only module (splinelab_site_data.js), so the page's module does not
// carry the thumbnail renderer (first-visit bytes).
#include <string>

#include <emscripten.h>

#include "state/json_fields.hpp"
#include "ui/demo.hpp"
#include "ui/thumbnail.hpp"

namespace {

std::string& reply_buffer() {
    static std::string buffer;  // valid until the next call
    return buffer;
}

}  // namespace

extern "C" {
EMSCRIPTEN_KEEPALIVE const char* splinelab_thumbnail_svg(const char* id) {
    reply_buffer() = splinelab::ui::render_demo_svg(id ? id : "", 480, 300);
    return reply_buffer().c_str();
}
EMSCRIPTEN_KEEPALIVE const char* splinelab_demos() {
    splinelab::state::Json list = splinelab::state::Json::array();
    for (const auto* d : splinelab::ui::DemoRegistry::instance().list()) {
        list.push_back({{"id", d->id}, {"title", d->title}, {"summary", d->summary},
                        {"explanation", d->explanation}, {"formulas", d->formulas}, {"module", d->module}});
    }
    reply_buffer() = list.dump();
    return reply_buffer().c_str();
}
}
