// The surface demo's scene in words: the patch, the point at (u, v) with its normal, and the view.
// In the demo parts, not the shell: only the page module of its demo links
// it (with the math it reads), through the demo's DescriberRegistration.
#include <algorithm>

#include "i18n/translate.hpp"
#include "math/number_text.hpp"
#include "state/curve_scene.hpp"
#include "state/scenes/surface.hpp"
#include "ui/description.hpp"
#include "ui/scene_description.hpp"

namespace splinelab::ui {

using i18n::format;
using i18n::tr;
using i18n::trn;

std::string describe_surface(const Demo& demo) {
    namespace sf = state::surface;
    const auto doc = sf::read_surface(demo.save(), OrbitCamera{});
    if (!doc) return {};
    const auto patch = sf::surface_of(doc->net);
    if (!patch) return {};
    const int lines = doc->lines;
    // TRANSLATORS: {count} iso lines in each of the u and v directions.
    const char* drawn = doc->mode == sf::Mode::Shaded
                            ? trn("Bicubic Bezier patch on a 4 × 4 control net, drawn shaded with {count} iso line each way.",
                                  "Bicubic Bezier patch on a 4 × 4 control net, drawn shaded with {count} iso lines each way.",
                                  static_cast<unsigned long long>(std::max(lines, 0)))
                            : trn("Bicubic Bezier patch on a 4 × 4 control net, drawn as a wireframe with {count} iso "
                                  "line each way.",
                                  "Bicubic Bezier patch on a 4 × 4 control net, drawn as a wireframe with {count} iso "
                                  "lines each way.",
                                  static_cast<unsigned long long>(std::max(lines, 0)));
    std::string out = format(drawn, {{"count", lines}});
    out += " " + format(tr("At (u, v) = ({u}, {v}) the surface point is {point}, normal {normal}."),
                        {{"u", spoken_number(doc->u)},
                         {"v", spoken_number(doc->v)},
                         {"point", spoken_point(patch->evaluate(doc->u, doc->v))},
                         {"normal", spoken_point(patch->normal(doc->u, doc->v))}});
    // TRANSLATORS: {edge} is a boundary of the patch as an equation ("u = 0").
    if (const char* edge = sf::collapsed_edge(doc->net))
        out += " " + format(tr("The boundary {edge} is collapsed to one point: a curved triangle."), {{"edge", edge}});
    // TRANSLATORS: the camera's angles in degrees.
    return out + " " + format(tr("Seen from yaw {yaw}°, pitch {pitch}°."),
                              {{"yaw", spoken_number(doc->camera.yaw, 0)}, {"pitch", spoken_number(doc->camera.pitch, 0)}});
}

}  // namespace splinelab::ui
