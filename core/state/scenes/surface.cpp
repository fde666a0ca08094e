#include "surface.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <string>

#include "i18n/translate.hpp"
#include "state/overlay_names.hpp"
#include "state/curve_scene.hpp"

namespace splinelab::state::surface {
namespace {

const std::vector<std::pair<const char*, Mode>> kModes = {{"wireframe", Mode::Wireframe}, {"shaded", Mode::Shaded}};

// "100", for messages that quote the bound.
const std::string bound = std::to_string(int(limits::kMaxSurfaceCoordinate));

Net height_field(const std::function<double(int, int)>& z) {
    Net net;
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) net[std::size_t(i)][std::size_t(j)] = {-1.5 + i, -1.5 + j, z(i, j)};
    return net;
}

Result<Net> read_net(const state::Json& doc) {
    if (!doc.contains("net")) return make_error(ErrorCode::parse, "net", N_("missing field {field}"), {{"field", "\"net\""}});
    const state::Json& rows = doc["net"];
    const auto fail = [](const char* text_template, MessageArgs args) {
        return make_error(ErrorCode::wrong_type, "net", text_template, std::move(args));
    };
    if (!rows.is_array() || rows.size() != 4) return fail(N_("\"net\" must be 4 rows of 4 points [x, y, z]"), {});
    Net net;
    for (std::size_t i = 0; i < 4; ++i) {
        const state::Json& row = rows[i];
        if (!row.is_array() || row.size() != 4)
            return fail(N_("\"net\"[{row}] must be a row of 4 points [x, y, z]"), {{"row", std::to_string(i)}});
        for (std::size_t j = 0; j < 4; ++j) {
            const state::Json& p = row[j];
            const std::string where = "\"net\"[" + std::to_string(i) + "][" + std::to_string(j) + "]";
            bool ok = p.is_array() && p.size() == 3;
            for (std::size_t k = 0; ok && k < 3; ++k) ok = p[k].is_number();
            if (!ok) return fail(N_("{place} must be three numbers [x, y, z]"), {{"place", where}});
            for (std::size_t k = 0; k < 3; ++k) {
                const double c = p[k].get<double>();
                if (!std::isfinite(c) || std::abs(c) > limits::kMaxSurfaceCoordinate)
                    return make_error(ErrorCode::out_of_range, "net", N_("{place} must have coordinates from -{bound} to {bound}"),
                                      {{"place", where}, {"bound", bound}});
                net[i][j][int(k)] = c;
            }
        }
    }
    return net;
}

Result<OrbitCamera> read_camera(const state::Json& doc, OrbitCamera camera) {
    if (!doc.contains("camera")) return camera;
    const state::Json& cam = doc["camera"];
    const auto fail = [](const Error& e) {
        return within_error(e, "camera", N_("{place}: {message}"), {{"place", "\"camera\""}});
    };
    if (auto ok = state::check_known_fields(cam, {"yaw", "pitch", "distance", "target"}); !ok) return fail(ok.failure());
    auto yaw = state::read_number(cam, "yaw", camera.yaw, -limits::kMaxCameraYaw, limits::kMaxCameraYaw);
    if (!yaw) return fail(yaw.failure());
    auto pitch = state::read_number(cam, "pitch", camera.pitch, -limits::kMaxCameraPitch, limits::kMaxCameraPitch);
    if (!pitch) return fail(pitch.failure());
    auto distance =
        state::read_number(cam, "distance", camera.distance, limits::kMinCameraDistance, limits::kMaxCameraDistance);
    if (!distance) return fail(distance.failure());
    if (cam.contains("target")) {
        const state::Json& t = cam["target"];
        bool ok = t.is_array() && t.size() == 3;
        for (std::size_t k = 0; ok && k < 3; ++k)
            ok = t[k].is_number() && std::isfinite(t[k].get<double>()) && std::abs(t[k].get<double>()) <= limits::kMaxSurfaceCoordinate;
        if (!ok)
            return fail(make_error(ErrorCode::invalid, {}, N_("\"target\" must be three numbers [x, y, z] from -{bound} to {bound}"),
                                   {{"bound", bound}}));
        camera.target = {t[0].get<double>(), t[1].get<double>(), t[2].get<double>()};
    }
    camera.yaw = yaw.value();
    camera.pitch = pitch.value();
    camera.distance = distance.value();
    return camera;
}

}  // namespace

Result<SurfaceDoc> read_surface(const state::Json& fields, const OrbitCamera& current) {
    std::vector<std::string> known = {"net", "camera", "mode", "u", "v", "lines"};
    known.insert(known.end(), state::kCommonFields.begin(), state::kCommonFields.end());
    if (auto ok = state::check_known_fields(fields, known); !ok) return ok.failure();
    if (auto ok = state::check_overlays("surface", fields); !ok) return ok.failure();
    auto net = read_net(fields);
    if (!net) return net.failure();
    auto camera = read_camera(fields, current);
    if (!camera) return camera.failure();
    auto mode = state::read_choice(fields, "mode", Mode::Shaded, kModes);
    if (!mode) return mode.failure();
    auto u = state::read_number(fields, "u", 0.35, 0.0, 1.0);
    if (!u) return u.failure();
    auto v = state::read_number(fields, "v", 0.6, 0.0, 1.0);
    if (!v) return v.failure();
    auto lines = state::read_int(fields, "lines", 7, limits::kMinIsoLines, limits::kMaxIsoLines);
    if (!lines) return lines.failure();
    return SurfaceDoc{net.value(), camera.value(), mode.value(), u.value(), v.value(), lines.value()};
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

state::Json write_surface(const SurfaceDoc& d) {
    const OrbitCamera& c = d.camera;
    return {{"net", net_json(d.net)},
            {"camera",
             {{"yaw", c.yaw},
              {"pitch", c.pitch},
              {"distance", c.distance},
              {"target", {c.target.x, c.target.y, c.target.z}}}},
            {"mode", state::choice_name(d.mode, kModes)},
            {"u", d.u},
            {"v", d.v},
            {"lines", d.lines}};
}

Result<BezierSurface> surface_of(const Net& net) {
    std::vector<std::vector<glm::dvec3>> rows;
    for (const auto& row : net) rows.emplace_back(row.begin(), row.end());
    return BezierSurface::from_net(rows);
}

std::pair<glm::dvec3, glm::dvec3> net_box(const Net& net) {
    glm::dvec3 lo(1e300), hi(-1e300);
    for (const auto& row : net)
        for (const auto& p : row) {
            lo = glm::min(lo, p);
            hi = glm::max(hi, p);
        }
    return {lo, hi};
}

double net_size(const Net& net) {
    const auto [lo, hi] = net_box(net);
    return std::max(glm::length(hi - lo), 1e-3);
}

const char* collapsed_edge(const Net& n) {
    const auto same = [](const std::array<glm::dvec3, 4>& edge) {
        for (const auto& p : edge)
            if (glm::length(p - edge[0]) > 1e-9) return false;
        return true;
    };
    const std::array<glm::dvec3, 4> col0{n[0][0], n[1][0], n[2][0], n[3][0]};
    const std::array<glm::dvec3, 4> col3{n[0][3], n[1][3], n[2][3], n[3][3]};
    return same(n[0]) ? "u = 0" : same(n[3]) ? "u = 1" : same(col0) ? "v = 0" : same(col3) ? "v = 1" : nullptr;
}

Net flat_net() { return height_field([](int, int) { return 0.0; }); }
Net saddle_net() { return height_field([](int i, int j) { return 0.4 * (j - 1.5) * (i - 1.5); }); }
Net bump_net() {
    return height_field([](int i, int j) { return (i == 1 || i == 2) && (j == 1 || j == 2) ? 1.6 : 0.0; });
}
Net wave_net() { return height_field([](int, int j) { return j % 2 == 0 ? 0.6 : -0.6; }); }
Net collapsed_net() {
    Net net = bump_net();
    for (auto& p : net[0]) p = {0.0, -1.5, 0.4};
    return net;
}

}  // namespace splinelab::state::surface
