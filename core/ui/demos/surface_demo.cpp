// Bicubic Bezier surfaces: a 4x4 control net, draggable in 3D, seen through
// an orbit camera. S(u,v) = sum_i sum_j B_i^3(u) B_j^3(v) P_ij, drawn as isoparametric
// lines or as flat-shaded triangles sorted back to front (painter's algorithm).
//
// The canvas's 2D world coordinates are the camera's image plane (see
// orbit_camera.hpp): the control points' projections are the handles, so
// picking, fit-to-view and the tests work as in every 2D demo. Dragging empty
// canvas orbits the camera instead of panning, and the wheel changes the
// camera distance instead of zooming the 2D view.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <numeric>

#include <imgui.h>

#include "math/bezier_surface.hpp"
#include "state/curve_scene.hpp"
#include "ui/legacy_demo.hpp"
#include "ui/orbit_camera.hpp"
#include "ui/point_editor.hpp"

namespace splinelab::ui {
namespace {

using Net = std::array<std::array<glm::dvec3, 4>, 4>;  // net[i][j]: row i (u), column j (v)

enum class Mode { Wireframe, Shaded };
enum class DragAxis { ViewPlane, X, Y, Z };

const std::vector<std::pair<const char*, Mode>> kModes = {{"wireframe", Mode::Wireframe}, {"shaded", Mode::Shaded}};
constexpr double kMaxCoordinate = 100.0;
constexpr int kShadeSamples = 21;  // per direction: 2 * 20 * 20 triangles

// [SECTION] presets

Net height_field(const std::function<double(int, int)>& z) {
    Net net;
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) net[std::size_t(i)][std::size_t(j)] = {-1.5 + i, -1.5 + j, z(i, j)};
    return net;
}

Net flat_net() { return height_field([](int, int) { return 0.0; }); }
Net saddle_net() { return height_field([](int i, int j) { return 0.4 * (j - 1.5) * (i - 1.5); }); }
Net bump_net() {
    return height_field([](int i, int j) { return (i == 1 || i == 2) && (j == 1 || j == 2) ? 1.6 : 0.0; });
}
Net wave_net() { return height_field([](int, int j) { return j % 2 == 0 ? 0.6 : -0.6; }); }
Net collapsed_net() {
    // Row 0 shrinks to one point: the boundary curve u = 0 is a single point,
    // so ∂S/∂v vanishes along it and the patch becomes a curved triangle.
    Net net = bump_net();
    for (auto& p : net[0]) p = {0.0, -1.5, 0.4};
    return net;
}

state::Json net_json(const Net& net) {
    state::Json rows = state::Json::array();
    for (const auto& row : net) {
        state::Json r = state::Json::array();
        for (const auto& p : row) r.push_back({p.x, p.y, p.z});
        rows.push_back(std::move(r));
    }
    return rows;
}

std::vector<std::vector<glm::dvec3>> net_rows(const Net& net) {
    std::vector<std::vector<glm::dvec3>> rows;
    for (const auto& row : net) rows.emplace_back(row.begin(), row.end());
    return rows;
}

// A surface colour: the series colour softened towards the background (a
// pastel in the light theme, muted in the dark one), times the brightness.
ImU32 shade(ImU32 color, ImU32 background, double intensity) {
    const ImVec4 c = ImGui::ColorConvertU32ToFloat4(color), b = ImGui::ColorConvertU32ToFloat4(background);
    const float k = static_cast<float>(std::clamp(intensity, 0.0, 1.0));
    const auto mix = [k](float x, float y) { return (0.6f * x + 0.4f * y) * k; };
    return ImGui::ColorConvertFloat4ToU32({mix(c.x, b.x), mix(c.y, b.y), mix(c.z, b.z), 1.0f});
}

class SurfaceDemo final : public LegacyDemo {
public:
    SurfaceDemo() {
        net_ = bump_net();
        camera_.yaw = -55.0;
        camera_.pitch = 28.0;
        camera_.distance = 8.0;
    }

    // [SECTION] panel

    void legacy_controls(Canvas&) override {
        ImGui::TextUnformatted("Render");
        if (ImGui::RadioButton("Wireframe", mode_ == Mode::Wireframe)) mode_ = Mode::Wireframe;
        ImGui::SameLine();
        if (ImGui::RadioButton("Shaded", mode_ == Mode::Shaded)) mode_ = Mode::Shaded;
        ImGui::SliderInt("iso lines", &lines_, 2, 24);
        float u = static_cast<float>(u_), v = static_cast<float>(v_);
        if (ImGui::SliderFloat("u", &u, 0.0f, 1.0f, "%.3f")) u_ = u;
        if (ImGui::SliderFloat("v", &v, 0.0f, 1.0f, "%.3f")) v_ = v;

        ImGui::Separator();
        ImGui::TextUnformatted("Drag control points");
        const std::pair<const char*, DragAxis> axes[] = {
            {"in view plane", DragAxis::ViewPlane}, {"x", DragAxis::X}, {"y", DragAxis::Y}, {"z", DragAxis::Z}};
        for (std::size_t k = 0; k < 4; ++k) {
            if (k > 0) ImGui::SameLine();
            if (ImGui::RadioButton(axes[k].first, drag_axis_ == axes[k].second)) drag_axis_ = axes[k].second;
        }
        const int sel = editor_.selected();
        if (sel >= 0 && sel < 16) {
            glm::dvec3& p = point(sel);
            double xyz[3] = {p.x, p.y, p.z};
            const double lo = -kMaxCoordinate, hi = kMaxCoordinate;
            ImGui::Text("%s", point_name(sel).c_str());
            ImGui::SameLine();
            if (ImGui::DragScalarN("##xyz", ImGuiDataType_Double, xyz, 3, 0.01f, &lo, &hi, "%.2f"))
                p = {xyz[0], xyz[1], xyz[2]};
        } else {
            ImGui::TextDisabled("Click a control point to see its coordinates.");
        }

        ImGui::Separator();
        ImGui::TextUnformatted("Orbit camera");
        float yaw = float(camera_.yaw), pitch = float(camera_.pitch), dist = float(camera_.distance);
        if (ImGui::SliderFloat("yaw", &yaw, -180.0f, 180.0f, "%.0f°")) camera_.yaw = yaw;
        if (ImGui::SliderFloat("pitch", &pitch, -float(OrbitCamera::kMaxPitch), float(OrbitCamera::kMaxPitch),
                               "%.0f°"))
            camera_.pitch = pitch;
        if (ImGui::SliderFloat("distance", &dist, float(OrbitCamera::kMinDistance), float(OrbitCamera::kMaxDistance),
                               "%.1f", ImGuiSliderFlags_Logarithmic))
            camera_.distance = dist;
        if (ImGui::Button("Look at the patch")) camera_.target = net_centre();
        ImGui::TextDisabled("Drag empty canvas: orbit. Wheel: distance.");
    }

    // [SECTION] canvas

    void legacy_draw(Canvas& canvas) override {
        interact(canvas);
        const auto surface = BezierSurface::from_net(net_rows(net_));
        if (!surface) {  // load_state validated the net, so only a bug gets here
            canvas.notice(surface.error());
            return;
        }
        refresh_tessellation(*surface);
        if (mode_ == Mode::Shaded) draw_shaded(canvas);
        else draw_wireframe(canvas, *surface);
        if (show_normals_) draw_normals(canvas);
        if (show_net_) draw_net(canvas);
        if (show_iso_) draw_iso(canvas, *surface);
        if (show_axes_) draw_axes(canvas);
        draw_points(canvas);
        if (const std::string note = degenerate_note(); !note.empty()) canvas.notice(note);
    }

    // [SECTION] state

    state::Json save_state() const override {
        return {{"net", net_json(net_)},
                {"camera",
                 {{"yaw", camera_.yaw},
                  {"pitch", camera_.pitch},
                  {"distance", camera_.distance},
                  {"target", {camera_.target.x, camera_.target.y, camera_.target.z}}}},
                {"mode", state::choice_name(mode_, kModes)},
                {"u", u_},
                {"v", v_},
                {"lines", lines_}};
    }

    std::string load_state(const state::Json& doc) override {
        std::vector<std::string> known = {"net", "camera", "mode", "u", "v", "lines"};
        known.insert(known.end(), state::kCommonFields.begin(), state::kCommonFields.end());
        if (auto ok = state::check_known_fields(doc, known); !ok) return ok.error();
        Net net;
        if (std::string err = read_net(doc, net); !err.empty()) return err;
        OrbitCamera camera = camera_;
        if (std::string err = read_camera(doc, camera); !err.empty()) return err;
        auto mode = state::read_choice(doc, "mode", Mode::Shaded, kModes);
        if (!mode) return mode.error();
        auto u = state::read_number(doc, "u", 0.35, 0.0, 1.0);
        if (!u) return u.error();
        auto v = state::read_number(doc, "v", 0.6, 0.0, 1.0);
        if (!v) return v.error();
        auto lines = state::read_int(doc, "lines", 7, 2, 24);
        if (!lines) return lines.error();
        net_ = net;
        camera_ = camera;
        mode_ = mode.value();
        u_ = u.value();
        v_ = v.value();
        lines_ = lines.value();
        editor_.select(-1);
        return "";
    }

    OverlayList overlays() override {
        return {{"net", "Control net", 'c', &show_net_},
                {"iso", "Iso-curves at u, v with S(u,v) and its tangents", 'i', &show_iso_},
                {"normals", "Normals", 'n', &show_normals_},
                {"axes", "Axes", 'x', &show_axes_}};
    }

    std::vector<std::string> formulas() const override {
        return {R"(S(u, v) = \sum_{i=0}^{3} \sum_{j=0}^{3} B_i^3(u)\,B_j^3(v)\,P_{ij})",
                R"(n(u, v) = \frac{S_u \times S_v}{\lVert S_u \times S_v \rVert})"};
    }

    std::string explanation() const override {
        return "A bicubic Bezier patch is the tensor product of two Bezier curves: "
               "S(u,v) = Σᵢ Σₖ Bᵢ³(u) Bₖ³(v) Pᵢₖ over a 4×4 net of control points. Fix u and the rows "
               "of the net blend into the four control points of a cubic in v: that isoparametric curve is "
               "what the wireframe draws, N times in each direction. The four corners lie on the surface, the "
               "edge rows of the net are the boundary curves, and the patch stays in the convex hull of its 16 "
               "points.\n\n"
               "Shading needs the normal n = (∂S/∂u × ∂S/∂v) / |∂S/∂u × ∂S/∂v|. Each triangle of the "
               "tessellation gets the Lambert brightness max(0, n·l) for a light l beside the eye, and the "
               "triangles are painted from the farthest to the nearest. Where an edge of the net collapses "
               "to a point one tangent vanishes and the cross product is zero; the normal there is the limit "
               "taken from inside the patch.";
    }

    std::vector<Preset> presets() const override {
        const auto preset = [this](const char* name, const Net& net) {
            state::Json fields = save_state();
            fields["net"] = net_json(net);
            fields["camera"] = {{"yaw", -55.0}, {"pitch", 28.0}, {"distance", 8.0}, {"target", {0.0, 0.0, 0.0}}};
            return Preset{name, fields};
        };
        return {preset("Bump", bump_net()), preset("Flat", flat_net()), preset("Saddle", saddle_net()),
                preset("Wave", wave_net()), preset("Collapsed edge (degenerate)", collapsed_net())};
    }

    std::vector<glm::dvec2> legacy_handles() const override {
        std::vector<glm::dvec2> out;
        for (const auto& row : net_)
            for (const auto& p : row) out.push_back(camera_.project(p).image);
        return out;
    }

private:
    glm::dvec3& point(int index) { return net_[std::size_t(index / 4)][std::size_t(index % 4)]; }

    static std::string point_name(int index) {
        static const char* digits[] = {"₀", "₁", "₂", "₃"};
        return std::string("P") + digits[index / 4] + digits[index % 4];
    }

    glm::dvec3 net_centre() const {
        glm::dvec3 lo(1e300), hi(-1e300);
        for (const auto& row : net_)
            for (const auto& p : row) {
                lo = glm::min(lo, p);
                hi = glm::max(hi, p);
            }
        return 0.5 * (lo + hi);
    }

    double net_size() const {
        glm::dvec3 lo(1e300), hi(-1e300);
        for (const auto& row : net_)
            for (const auto& p : row) {
                lo = glm::min(lo, p);
                hi = glm::max(hi, p);
            }
        return std::max(glm::length(hi - lo), 1e-3);
    }

    // [SECTION] interaction: drag points in 3D, orbit, zoom

    void interact(Canvas& canvas) {
        std::vector<glm::dvec2> image = legacy_handles();
        // The editor picks and drags the projected points. Its pan and zoom of
        // the 2D view are undone: here empty drags orbit and the wheel dollies.
        const View2D view = canvas.view();
        const double snap = canvas.snap();
        canvas.set_snap(0.0);
        EditorOptions opts;
        opts.allow_add = false;
        opts.allow_delete = false;
        const EditEvents ev = editor_.update(canvas, image, opts);
        canvas.set_snap(snap);
        canvas.view() = view;

        const int active = editor_.active();
        if (ev.moved && active >= 0 && active < 16) {
            glm::dvec3& p = point(active);
            const glm::dvec2 target = image[std::size_t(active)];
            glm::dvec3 moved = p;
            switch (drag_axis_) {
                case DragAxis::ViewPlane: moved = camera_.unproject(target, p); break;
                case DragAxis::X: moved = camera_.closest_on_line(target, p, {1, 0, 0}); break;
                case DragAxis::Y: moved = camera_.closest_on_line(target, p, {0, 1, 0}); break;
                case DragAxis::Z: moved = camera_.closest_on_line(target, p, {0, 0, 1}); break;
            }
            moved = glm::clamp(moved, glm::dvec3(-kMaxCoordinate), glm::dvec3(kMaxCoordinate));
            const bool finite = std::isfinite(moved.x) && std::isfinite(moved.y) && std::isfinite(moved.z);
            if (finite && camera_.project(moved).visible) p = moved;
        }

        const ImGuiIO& io = ImGui::GetIO();
        if (orbiting_) {
            if (ImGui::IsMouseDown(ImGuiMouseButton_Left)) {
                camera_.orbit(-0.4 * double(io.MouseDelta.x), 0.4 * double(io.MouseDelta.y));
                ImGui::SetMouseCursor(ImGuiMouseCursor_ResizeAll);
            } else {
                orbiting_ = false;
            }
        }
        if (canvas.hovered() && active < 0 && editor_.hovered() < 0 && ImGui::IsMouseClicked(ImGuiMouseButton_Left))
            orbiting_ = true;
        if (canvas.hovered() && io.MouseWheel != 0.0f) camera_.zoom(std::pow(1.15, -double(io.MouseWheel)));
    }

    // [SECTION] drawing

    void refresh_tessellation(const BezierSurface& surface) {
        if (tessellated_net_ && *tessellated_net_ == net_) return;
        auto t = surface.tessellate(kShadeSamples, kShadeSamples);
        if (!t) return;
        mesh_ = std::move(t).value();
        triangles_ = grid_triangle_indices(kShadeSamples, kShadeSamples);
        tessellated_net_ = net_;
    }

    // A 3D polyline, projected; segments with an end behind the eye are dropped.
    void polyline3(Canvas& canvas, const std::vector<glm::dvec3>& pts, ImU32 color, float width, bool dashed = false) {
        std::vector<glm::dvec2> run;
        const auto flush = [&] {
            if (dashed) canvas.dashed_polyline(run, color, width, 5.0f * canvas.ui_scale());
            else canvas.polyline(run, color, width);
            run.clear();
        };
        for (const auto& p : pts) {
            const auto q = camera_.project(p);
            if (!q.visible) {
                flush();
                continue;
            }
            run.push_back(q.image);
        }
        flush();
    }

    void arrow3(Canvas& canvas, glm::dvec3 from, glm::dvec3 to, ImU32 color, const char* name) {
        const auto a = camera_.project(from), b = camera_.project(to);
        if (!a.visible || !b.visible) return;
        canvas.arrow(a.image, b.image, color, 2.5f * canvas.ui_scale());
        canvas.label(b.image, name, color);
    }

    void draw_shaded(Canvas& canvas) {
        const Theme& th = canvas.theme();
        std::vector<OrbitCamera::Projected> proj(mesh_.positions.size());
        for (std::size_t k = 0; k < proj.size(); ++k) proj[k] = camera_.project(mesh_.positions[k]);
        struct Tri {
            double depth;
            std::uint32_t first;
        };
        std::vector<Tri> order;
        order.reserve(triangles_.size() / 3);
        for (std::uint32_t t = 0; t + 2 < triangles_.size(); t += 3) {
            const auto &a = proj[triangles_[t]], &b = proj[triangles_[t + 1]], &c = proj[triangles_[t + 2]];
            if (a.visible && b.visible && c.visible) order.push_back({a.depth + b.depth + c.depth, t});
        }
        // Painter's algorithm: farthest first, so nearer triangles cover them.
        std::sort(order.begin(), order.end(), [](const Tri& x, const Tri& y) { return x.depth > y.depth; });
        const glm::dvec3 eye = camera_.eye();
        const double grow = 0.5 / canvas.view().pixels_per_unit();
        // Above and to the left of the eye, so curvature shows as a gradient.
        const glm::dvec3 light = glm::normalize(-0.5 * camera_.forward() + 0.8 * camera_.up() - 0.6 * camera_.right());
        for (const Tri& tri : order) {
            const std::uint32_t i0 = triangles_[tri.first], i1 = triangles_[tri.first + 1], i2 = triangles_[tri.first + 2];
            // The surface normals at the corners are unit and never NaN (the
            // math library takes limits at degenerate points); average them.
            glm::dvec3 n = mesh_.normals[i0] + mesh_.normals[i1] + mesh_.normals[i2];
            n = glm::length(n) > 1e-9 ? glm::normalize(n) : mesh_.normals[i0];
            const glm::dvec3 centre = (mesh_.positions[i0] + mesh_.positions[i1] + mesh_.positions[i2]) / 3.0;
            const bool front = glm::dot(n, eye - centre) >= 0.0;
            if (!front) n = -n;  // two-sided lighting: the back is lit too, in its own colour
            const double lambert = std::max(0.0, glm::dot(n, light));
            const ImU32 fill =
                shade(front ? th.series_color(0) : th.series_color(1), th.background, 0.3 + 0.7 * lambert);
            // Grown by half a pixel, so anti-aliased edges of neighbours overlap
            // instead of letting the background show through as seams.
            std::vector<glm::dvec2> corners = {proj[i0].image, proj[i1].image, proj[i2].image};
            const glm::dvec2 mid = (corners[0] + corners[1] + corners[2]) / 3.0;
            for (auto& q : corners) {
                const double len = glm::length(q - mid);
                if (len > 0.0) q += (q - mid) * (grow / len);
            }
            canvas.filled_convex(corners, fill);
        }
    }

    void draw_wireframe(Canvas& canvas, const BezierSurface& surface) {
        const Theme& th = canvas.theme();
        constexpr int kSamples = 48;
        for (int k = 0; k < lines_; ++k) {
            const double w = double(k) / (lines_ - 1);
            const auto cu = surface.isoparametric_u(w), cv = surface.isoparametric_v(w);
            std::vector<glm::dvec3> a, b;
            for (int s = 0; s <= kSamples; ++s) {
                a.push_back(cu.evaluate(double(s) / kSamples));
                b.push_back(cv.evaluate(double(s) / kSamples));
            }
            polyline3(canvas, a, th.series_color(1), 1.8f * canvas.ui_scale());
            polyline3(canvas, b, th.series_color(0), 1.8f * canvas.ui_scale());
        }
    }

    void draw_normals(Canvas& canvas) {
        // At the tessellation's grid points, every other one in each direction.
        const double len = 0.08 * net_size();
        for (int a = 0; a < kShadeSamples; a += 2)
            for (int b = 0; b < kShadeSamples; b += 2) {
                const std::size_t k = std::size_t(a * kShadeSamples + b);
                polyline3(canvas, {mesh_.positions[k], mesh_.positions[k] + len * mesh_.normals[k]},
                          canvas.theme().tangent, 1.5f * canvas.ui_scale());
            }
    }

    void draw_net(Canvas& canvas) {
        const ImU32 c = canvas.theme().polygon;
        const float w = 1.5f * canvas.ui_scale();
        for (std::size_t i = 0; i < 4; ++i) {
            polyline3(canvas, std::vector<glm::dvec3>(net_[i].begin(), net_[i].end()), c, w, true);
            polyline3(canvas, {net_[0][i], net_[1][i], net_[2][i], net_[3][i]}, c, w, true);
        }
    }

    void draw_iso(Canvas& canvas, const BezierSurface& surface) {
        const Theme& th = canvas.theme();
        constexpr int kSamples = 64;
        std::vector<glm::dvec3> a, b;
        const auto cu = surface.isoparametric_u(u_), cv = surface.isoparametric_v(v_);
        for (int s = 0; s <= kSamples; ++s) {
            a.push_back(cu.evaluate(double(s) / kSamples));
            b.push_back(cv.evaluate(double(s) / kSamples));
        }
        polyline3(canvas, a, th.series_color(4), 3.0f * canvas.ui_scale());
        polyline3(canvas, b, th.series_color(3), 3.0f * canvas.ui_scale());
        const glm::dvec3 p = surface.evaluate(u_, v_);
        // Tangents drawn at a third of their length, like a cubic's Bezier handles.
        arrow3(canvas, p, p + surface.derivative_u(u_, v_) / 3.0, th.series_color(3), "∂S/∂u");
        arrow3(canvas, p, p + surface.derivative_v(u_, v_) / 3.0, th.series_color(4), "∂S/∂v");
        arrow3(canvas, p, p + 0.25 * net_size() * surface.normal(u_, v_), th.tangent, "n");
        const auto q = camera_.project(p);
        if (!q.visible) return;
        canvas.point(q.image, 5.5f * canvas.ui_scale(), th.marker, th.point_outline);
        char buf[40];
        std::snprintf(buf, sizeof buf, "S(%.2f, %.2f)", u_, v_);
        canvas.label(q.image, buf, th.text, {8, 22});
    }

    // A small triad at the corner of the net's bounding box, out of the way.
    void draw_axes(Canvas& canvas) {
        const char* names[] = {"x", "y", "z"};
        glm::dvec3 lo(1e300);
        for (const auto& row : net_)
            for (const auto& p : row) lo = glm::min(lo, p);
        const double len = 0.18 * net_size();
        for (int k = 0; k < 3; ++k) {
            glm::dvec3 e(0.0);
            e[k] = len;
            arrow3(canvas, lo, lo + e, canvas.theme().text, names[k]);
        }
    }

    void draw_points(Canvas& canvas) {
        const Theme& th = canvas.theme();
        const auto image = legacy_handles();
        for (int idx = 0; idx < 16; ++idx) {
            if (!camera_.project(point(idx)).visible) continue;
            const bool hot = idx == editor_.hovered() || idx == editor_.active();
            const float r = canvas.handle_radius() * (hot ? 1.35f : 1.0f);
            const ImU32 fill = idx == editor_.active() ? th.point_active : hot ? th.point_hover : th.point;
            canvas.point(image[std::size_t(idx)], r, fill, th.point_outline);
            if (hot || idx == editor_.selected()) {
                const glm::dvec3& p = point(idx);
                char buf[80];
                std::snprintf(buf, sizeof buf, " (%.2f, %.2f, %.2f)", p.x, p.y, p.z);
                canvas.label(image[std::size_t(idx)], point_name(idx) + buf, th.text);
            }
        }
    }

    std::string degenerate_note() const {
        const auto same = [](const std::array<glm::dvec3, 4>& edge) {
            for (const auto& p : edge)
                if (glm::length(p - edge[0]) > 1e-9) return false;
            return true;
        };
        const std::array<glm::dvec3, 4> col0{net_[0][0], net_[1][0], net_[2][0], net_[3][0]};
        const std::array<glm::dvec3, 4> col3{net_[0][3], net_[1][3], net_[2][3], net_[3][3]};
        const char* edge = same(net_[0]) ? "u = 0" : same(net_[3]) ? "u = 1" : same(col0) ? "v = 0"
                                                                   : same(col3)        ? "v = 1"
                                                                                       : nullptr;
        for (const auto& row : net_)
            for (const auto& p : row)
                if (!camera_.project(p).visible)
                    return "Some control points are behind the camera. Turn the wheel to move the camera back.";
        if (!edge) return "";
        return std::string("The edge ") + edge +
               " has collapsed to a point, so a tangent is zero there; its normal is the limit from inside.";
    }

    // [SECTION] state readers

    static std::string read_net(const state::Json& doc, Net& net) {
        if (!doc.contains("net")) return "missing field \"net\"";
        const state::Json& rows = doc["net"];
        if (!rows.is_array() || rows.size() != 4) return "\"net\" must be 4 rows of 4 points [x, y, z]";
        for (std::size_t i = 0; i < 4; ++i) {
            const state::Json& row = rows[i];
            if (!row.is_array() || row.size() != 4)
                return "\"net\"[" + std::to_string(i) + "] must be a row of 4 points [x, y, z]";
            for (std::size_t j = 0; j < 4; ++j) {
                const state::Json& p = row[j];
                const std::string where = "\"net\"[" + std::to_string(i) + "][" + std::to_string(j) + "]";
                bool ok = p.is_array() && p.size() == 3;
                for (std::size_t k = 0; ok && k < 3; ++k) ok = p[k].is_number();
                if (!ok) return where + " must be three numbers [x, y, z]";
                for (std::size_t k = 0; k < 3; ++k) {
                    const double c = p[k].get<double>();
                    if (!std::isfinite(c) || std::abs(c) > kMaxCoordinate)
                        return where + " must have coordinates from -100 to 100";
                    net[i][j][int(k)] = c;
                }
            }
        }
        return "";
    }

    static std::string read_camera(const state::Json& doc, OrbitCamera& camera) {
        if (!doc.contains("camera")) return "";
        const state::Json& cam = doc["camera"];
        const auto fail = [](const std::string& e) { return "\"camera\": " + e; };
        if (auto ok = state::check_known_fields(cam, {"yaw", "pitch", "distance", "target"}); !ok)
            return fail(ok.error());
        auto yaw = state::read_number(cam, "yaw", camera.yaw, -180.0, 180.0);
        if (!yaw) return fail(yaw.error());
        auto pitch = state::read_number(cam, "pitch", camera.pitch, -OrbitCamera::kMaxPitch, OrbitCamera::kMaxPitch);
        if (!pitch) return fail(pitch.error());
        auto distance = state::read_number(cam, "distance", camera.distance, OrbitCamera::kMinDistance,
                                           OrbitCamera::kMaxDistance);
        if (!distance) return fail(distance.error());
        glm::dvec3 target = camera.target;
        if (cam.contains("target")) {
            const state::Json& t = cam["target"];
            bool ok = t.is_array() && t.size() == 3;
            for (std::size_t k = 0; ok && k < 3; ++k)
                ok = t[k].is_number() && std::isfinite(t[k].get<double>()) &&
                     std::abs(t[k].get<double>()) <= kMaxCoordinate;
            if (!ok) return fail("\"target\" must be three numbers [x, y, z] from -100 to 100");
            target = {t[0].get<double>(), t[1].get<double>(), t[2].get<double>()};
        }
        camera.yaw = yaw.value();
        camera.pitch = pitch.value();
        camera.distance = distance.value();
        camera.target = target;
        return "";
    }

    Net net_{};
    OrbitCamera camera_;
    Mode mode_ = Mode::Shaded;
    DragAxis drag_axis_ = DragAxis::ViewPlane;
    double u_ = 0.35, v_ = 0.6;
    int lines_ = 7;
    bool orbiting_ = false;
    bool show_net_ = true;
    bool show_iso_ = true;
    bool show_normals_ = false;
    bool show_axes_ = true;
    PointEditor editor_;

    std::optional<Net> tessellated_net_;
    SurfaceTessellation mesh_;
    std::vector<std::uint32_t> triangles_;
};

}  // namespace

SPLINELAB_REGISTER_LEGACY_DEMO(120, "surface", "Bezier surfaces",
                        "A bicubic patch in 3D: drag its 4×4 control net, orbit, wireframe and shaded views",
                        SurfaceDemo);

}  // namespace splinelab::ui
