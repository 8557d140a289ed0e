#include "scene/scene_file.h"

#include <cmath>
#include <cstdlib>

#include <fmt/format.h>

#include "bvh/traversal.h"
#include "io/input_error.h"
#include "io/json_file.h"
#include "kernels/registry.h"
#include "mesh_files/mesh_files.h"
#include "scene/meshes.h"

namespace wtcheck {
namespace {

using nlohmann::json;

// The reader of one scene file: every error names the file and the field.
struct Reader {
  std::string source;

  [[noreturn]] void fail(const std::string& field, const std::string& what) const {
    throw InputError(source, field, what);
  }
  void only_keys(const json& j, const std::string& field, std::initializer_list<const char*> keys) const {
    if (!j.is_object()) fail(field, "expected an object");
    for (const auto& [k, v] : j.items()) {
      bool known = false;
      for (const char* key : keys) known = known || k == key;
      if (!known) fail(field.empty() ? k.substr(0, 80) : field + "." + k.substr(0, 80), "unknown key");
    }
  }
  // A finite number: a JSON number, or a decimal or C99 hex-float string.
  double number(const json& j, const std::string& field) const {
    double x;
    if (j.is_number()) {
      x = j.get<double>();
    } else if (j.is_string()) {
      const std::string s = j.get<std::string>();
      char* end = nullptr;
      x = std::strtod(s.c_str(), &end);
      if (s.empty() || end != s.c_str() + s.size()) fail(field, quote_input(s) + " is not a number");
    } else {
      fail(field, "expected a number or a hex-float string");
    }
    if (!std::isfinite(x)) fail(field, "must be finite");
    return x;
  }
  std::uint64_t count(const json& j, const std::string& field, std::uint64_t max, bool allow_zero = false) const {
    if (!is_count(j)) fail(field, "expected a non-negative integer");
    const std::uint64_t n = j.get<std::uint64_t>();
    if (n == 0 && !allow_zero) fail(field, "must be positive");
    if (n > max) fail(field, fmt::format("must be at most {}", max));
    return n;
  }
  Vec3d vec3(const json& j, const std::string& field) const {
    if (!j.is_array() || j.size() != 3) fail(field, "expected an array of three numbers");
    return Vec3d(number(j[0], field + "[0]"), number(j[1], field + "[1]"), number(j[2], field + "[2]"));
  }
  std::string string(const json& j, const std::string& field) const {
    if (!j.is_string()) fail(field, "expected a string");
    return j.get<std::string>();
  }
  // "all" or an array of strings, each accepted by `valid`.
  template <class Valid>
  std::vector<std::string> names(const json& j, const std::string& field, Valid valid, const char* what) const {
    if (j.is_string() && j.get<std::string>() == "all") return {"all"};
    if (!j.is_array() || j.empty()) fail(field, "expected \"all\" or a non-empty array of names");
    std::vector<std::string> out;
    for (std::size_t i = 0; i < j.size(); ++i) {
      const std::string f = field + "[" + std::to_string(i) + "]";
      const std::string name = string(j[i], f);
      if (!valid(name)) fail(f, "unknown " + std::string(what) + " " + quote_input(name));
      out.push_back(name);
    }
    return out;
  }
};

bool procedural(const std::string& mesh) { return mesh != "file"; }

GeometrySpec read_geometry(const Reader& r, const json& j, const std::string& f, const std::filesystem::path& base) {
  r.only_keys(j, f, {"mesh", "triangles", "radius", "center", "path", "scale", "shift"});
  GeometrySpec g;
  if (!j.contains("mesh")) r.fail(f + ".mesh", "missing (uv_sphere, icosphere, needle_sphere or file)");
  g.mesh = r.string(j["mesh"], f + ".mesh");
  if (g.mesh != "uv_sphere" && g.mesh != "icosphere" && g.mesh != "needle_sphere" && g.mesh != "file")
    r.fail(f + ".mesh", "expected uv_sphere, icosphere, needle_sphere or file, got " + quote_input(g.mesh));
  const bool file = !procedural(g.mesh);
  for (const char* key : {"triangles", "radius", "center"})
    if (file && j.contains(key)) r.fail(f + "." + key, "applies to procedural meshes only");
  if (!file && j.contains("path")) r.fail(f + ".path", "applies to mesh: file only");
  if (j.contains("triangles")) g.triangles = r.count(j["triangles"], f + ".triangles", kMaxSceneTriangles);
  if (j.contains("radius")) g.radius = r.number(j["radius"], f + ".radius");
  if (!(g.radius > 0)) r.fail(f + ".radius", "must be positive");
  if (j.contains("center")) g.center = r.vec3(j["center"], f + ".center");
  if (file) {
    if (!j.contains("path")) r.fail(f + ".path", "missing");
    const std::filesystem::path p = r.string(j["path"], f + ".path");
    g.path = p.is_absolute() ? p : base / p;
  }
  if (j.contains("scale")) g.scale = r.number(j["scale"], f + ".scale");
  if (!(g.scale > 0)) r.fail(f + ".scale", "must be positive");
  if (j.contains("shift")) g.shift = r.vec3(j["shift"], f + ".shift");
  return g;
}

OriginSpec read_origin(const Reader& r, const json& j, const std::string& f) {
  OriginSpec o;
  if (j.is_string() && j.get<std::string>() == "center") return o;
  if (j.is_array()) {
    o.kind = OriginSpec::Kind::point;
    o.point = r.vec3(j, f);
    return o;
  }
  if (j.is_object() && j.contains("random")) {
    r.only_keys(j, f, {"random"});
    o.kind = OriginSpec::Kind::random;
    o.count = std::uint32_t(r.count(j["random"], f + ".random", 4096));
    return o;
  }
  r.fail(f, "expected \"center\", a point [x, y, z], or {\"random\": N}");
}

EffectSpec read_effect(const Reader& r, const json& j, const std::string& f) {
  r.only_keys(j, f, {"effect", "rays", "origin", "save", "policies", "directions"});
  EffectSpec e;
  if (!j.contains("effect")) r.fail(f + ".effect", "missing");
  const std::string name = r.string(j["effect"], f + ".effect");
  const auto kind = effect_from_string(name);
  if (!kind)
    r.fail(f + ".effect", "unknown effect " + quote_input(name) +
                              "; valid: interior_visibility, exact_closest_hit, grazing_visibility, hit_parity, "
                              "secondary_visibility");
  e.kind = *kind;
  if (j.contains("rays")) e.rays = r.count(j["rays"], f + ".rays", 10'000'000'000ull);
  if (j.contains("origin")) {
    if (e.kind == EffectKind::grazing_visibility) r.fail(f + ".origin", "grazing rays start outside the surface: no origin");
    if (!uses_origins(e.kind))
      r.fail(f + ".origin", std::string(to_string(e.kind)) + " rays start anywhere in the scene's box: no origin");
    e.origin = read_origin(r, j["origin"], f + ".origin");
  }
  if (j.contains("save")) e.save = std::size_t(r.count(j["save"], f + ".save", 10000, true));
  const bool secondary = e.kind == EffectKind::secondary_visibility;
  for (const char* key : {"policies", "directions"}) {
    if (!j.contains(key)) continue;
    const std::string kf = f + "." + key;
    if (!secondary) r.fail(kf, "applies to secondary_visibility only");
    if (!j[key].is_array() || j[key].empty()) r.fail(kf, "expected a non-empty array of names");
    for (std::size_t i = 0; i < j[key].size(); ++i) {
      const std::string ef = kf + "[" + std::to_string(i) + "]";
      const std::string text = r.string(j[key][i], ef);
      if (std::string(key) == "policies") e.policies.push_back(parse_spawn_policy(text, r.source, ef));
      else e.directions.push_back(parse_secondary_direction(text, r.source, ef));
    }
  }
  if (secondary && e.policies.empty()) e.policies = default_policies();
  if (secondary && e.directions.empty()) e.directions = default_directions();
  return e;
}

}  // namespace

SceneSpec scene_from_json(const json& j, const std::string& source, const std::filesystem::path& base,
                          const KernelNameCheck& also) {
  const Reader r{source};
  r.only_keys(j, "", {"format", "name", "geometry", "kernels", "traversals", "seed", "effects", "gate"});
  if (!j.contains("format") || !j["format"].is_string() || j["format"].get<std::string>() != kSceneFormat)
    r.fail("format", std::string("expected \"") + kSceneFormat + "\"");
  SceneSpec s;
  if (j.contains("name")) s.name = r.string(j["name"], "name");
  if (!j.contains("geometry")) r.fail("geometry", "missing");
  s.geometry = read_geometry(r, j["geometry"], "geometry", base);
  if (j.contains("kernels"))
    s.kernels = r.names(j["kernels"], "kernels",
                        [&](const std::string& n) {
                          return find_kernel(n) != nullptr || is_scene_kernel(n) || n.rfind("tracer:", 0) == 0 ||
                                 (also && also(n));
                        },
                        "kernel");
  if (j.contains("traversals"))
    s.traversals = r.names(j["traversals"], "traversals",
                           [](const std::string& n) { return traversal_from_string(n).has_value(); }, "traversal");
  if (j.contains("seed")) s.seed = r.count(j["seed"], "seed", UINT64_MAX, true);
  if (!j.contains("effects") || !j["effects"].is_array() || j["effects"].empty())
    r.fail("effects", "expected a non-empty array of effects");
  for (std::size_t i = 0; i < j["effects"].size(); ++i)
    s.effects.push_back(read_effect(r, j["effects"][i], "effects[" + std::to_string(i) + "]"));
  if (j.contains("gate")) {
    if (!j["gate"].is_array()) r.fail("gate", "expected an array of kernel+traversal names");
    for (std::size_t i = 0; i < j["gate"].size(); ++i) s.gate.push_back(r.string(j["gate"][i], "gate[" + std::to_string(i) + "]"));
  }
  return s;
}

GeometrySpec geometry_from_json(const json& j, const std::string& source, const std::string& field,
                                const std::filesystem::path& base) {
  return read_geometry(Reader{source}, j, field, base);
}

json geometry_to_json(const GeometrySpec& g) {
  const auto hex = [](double x) { return fmt::format("{:a}", x); };
  const auto vec = [&](const Vec3d& v) { return json::array({hex(v[0]), hex(v[1]), hex(v[2])}); };
  json j = {{"mesh", g.mesh}};
  if (procedural(g.mesh)) {
    j["triangles"] = g.triangles;
    j["radius"] = hex(g.radius);
    j["center"] = vec(g.center);
  } else {
    j["path"] = std::filesystem::absolute(g.path).lexically_normal().string();
  }
  j["scale"] = hex(g.scale);
  j["shift"] = vec(g.shift);
  return j;
}

SceneSpec load_scene_file(const std::filesystem::path& path, const KernelNameCheck& also) {
  return scene_from_json(read_json_file(path), path.string(), path.parent_path(), also);
}

Vec3d place_point(const GeometrySpec& g, const Vec3d& p) {
  return Vec3d(p[0] * g.scale + g.shift[0], p[1] * g.scale + g.shift[1], p[2] * g.scale + g.shift[2]);
}

IndexedMesh load_geometry(const GeometrySpec& g, const std::string& source, std::string& description) {
  const Vec3d center = place_point(g, g.center);
  const double radius = g.radius * g.scale;
  // Every vertex must be a finite float after scale and shift: the oracle and the BVH take
  // finite floats only. The error names the likeliest cause (the --mesh shorthand: its flag).
  const auto out_of_range = [&](const std::string& what) {
    const bool flags = source == "--mesh";
    const char* key = g.shift != Vec3d(0, 0, 0) ? "shift" : g.scale != 1.0 ? "scale" : g.mesh == "file" ? "path"
                      : g.center != Vec3d(0, 0, 0) && !flags ? "center" : "radius";
    if (flags) throw InputError(std::string(key) == "path" ? "--mesh" : "--" + std::string(key), "", what);
    throw InputError(source, "geometry." + std::string(key), what);
  };
  const auto finite_or_fail = [&](const IndexedMesh& m) {
    for (const Vec3f& v : m.vertices)
      if (!all_finite(v))
        out_of_range(fmt::format("a vertex lands at ({}, {}, {}) after scale and shift, outside the float range", v[0], v[1], v[2]));
  };
  if (procedural(g.mesh)) {
    if (!std::isfinite(float(radius)) || !all_finite(Vec3f(float(center[0]), float(center[1]), float(center[2]))))
      out_of_range(fmt::format("the sphere (center {},{},{}, radius {}) is outside the float range after scale and shift",
                               center[0], center[1], center[2], radius));
    IndexedMesh m = g.mesh == "uv_sphere"   ? uv_sphere(g.triangles, radius, center)
                    : g.mesh == "icosphere" ? icosphere(g.triangles, radius, center)
                                            : needle_sphere(g.triangles, radius, center);
    finite_or_fail(m);
    description = fmt::format("{}:{} radius {} center {},{},{}", g.mesh, m.faces.size(), radius, center[0], center[1],
                              center[2]);
    return m;
  }
  MeshFileResult file = read_mesh_file(g.path.string(), kMaxSceneTriangles);
  if (!file.mesh) throw InputError(source, "geometry.path", g.path.string() + ": " + file.error);
  IndexedMesh m = std::move(*file.mesh);
  for (Vec3f& v : m.vertices) {
    const Vec3d p = place_point(g, Vec3d(v[0], v[1], v[2]));
    v = Vec3f(float(p[0]), float(p[1]), float(p[2]));
  }
  finite_or_fail(m);
  const PremiseReport premise = check_closed_mesh(m);
  if (!premise.ok)
    throw InputError(source, "geometry.path",
                     g.path.string() + " fails the closed-mesh premise (a leak count would mean nothing): " + premise.problem);
  description = fmt::format("{} ({} triangles) scale {} shift {},{},{}", g.path.string(), m.faces.size(), g.scale,
                            g.shift[0], g.shift[1], g.shift[2]);
  return m;
}

}  // namespace wtcheck
