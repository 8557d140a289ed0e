#include "io/case_io.h"

#include <bit>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "geometry/fingerprint.h"
#include "io/input_error.h"
#include "io/json_file.h"

namespace wtcheck {

using nlohmann::json;

std::string hex_float(float f) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%a", double(f));
  return buf;
}

namespace {

json vec_to_json(const Vec3f& v) { return json::array({hex_float(v[0]), hex_float(v[1]), hex_float(v[2])}); }

const json& require(const json& j, const char* key, const std::string& source, const std::string& field) {
  if (!j.is_object()) throw InputError(source, field, "expected an object");
  auto it = j.find(key);
  if (it == j.end()) throw InputError(source, field.empty() ? key : field + "." + key, "missing");
  return *it;
}

Vec3f parse_vec(const json& j, const std::string& source, const std::string& field) {
  if (!j.is_array() || j.size() != 3) throw InputError(source, field, "expected an array of 3 numbers");
  Vec3f v;
  for (int k = 0; k < 3; ++k)
    v[k] = parse_float_field(j[k], source, field + "[" + std::to_string(k) + "]");
  return v;
}

json scene_to_json(const SceneRecord& s) {
  json leaves = json::array();
  for (const CaseLeaf& l : s.leaves)
    leaves.push_back({{"lo", vec_to_json(l.lo)}, {"hi", vec_to_json(l.hi)}, {"first", l.first}, {"count", l.count}});
  json j = {{"scene", s.scene},         {"effect", s.effect},
            {"kernel", s.kernel},       {"traversal", s.traversal},
            {"finding", s.finding},     {"ray_index", s.ray_index},
            {"bounds", {{"lo", vec_to_json(s.bounds_lo)}, {"hi", vec_to_json(s.bounds_hi)}}},
            {"leaves", leaves}};
  if (!s.geometry.empty()) {
    j["geometry"] = json::parse(s.geometry);
    j["mesh_hash"] = s.mesh_hash;
  }
  if (s.primary)
    j["secondary"] = {{"primary", {{"org", vec_to_json(s.primary->org)},
                                   {"dir", vec_to_json(s.primary->dir)},
                                   {"tnear", hex_float(s.primary->tnear)},
                                   {"tfar", hex_float(s.primary->tfar)}}},
                      {"policy", s.policy},
                      {"direction", s.direction}};
  return j;
}

std::string string_field(const json& j, const char* key, const std::string& source, const std::string& field) {
  const json& v = require(j, key, source, field);
  if (!v.is_string()) throw InputError(source, field + "." + key, "expected a string");
  return v.get<std::string>();
}

std::uint64_t count_field(const json& j, const char* key, const std::string& source, const std::string& field) {
  const json& v = require(j, key, source, field);
  if (!is_count(v)) throw InputError(source, field + "." + key, "expected a non-negative integer");
  return v.get<std::uint64_t>();
}

SceneRecord scene_from_json(const json& j, const std::string& source, std::size_t triangles) {
  const std::string f = "scene";
  if (!j.is_object()) throw InputError(source, f, "expected an object");
  SceneRecord s;
  s.scene = string_field(j, "scene", source, f);
  s.effect = string_field(j, "effect", source, f);
  s.kernel = string_field(j, "kernel", source, f);
  s.traversal = string_field(j, "traversal", source, f);
  s.finding = string_field(j, "finding", source, f);
  s.ray_index = count_field(j, "ray_index", source, f);
  const json& b = require(j, "bounds", source, f);
  s.bounds_lo = parse_vec(require(b, "lo", source, f + ".bounds"), source, f + ".bounds.lo");
  s.bounds_hi = parse_vec(require(b, "hi", source, f + ".bounds"), source, f + ".bounds.hi");
  const json& leaves = require(j, "leaves", source, f);
  if (!leaves.is_array()) throw InputError(source, f + ".leaves", "expected an array");
  for (std::size_t i = 0; i < leaves.size(); ++i) {
    const std::string lf = f + ".leaves[" + std::to_string(i) + "]";
    CaseLeaf l;
    l.lo = parse_vec(require(leaves[i], "lo", source, lf), source, lf + ".lo");
    l.hi = parse_vec(require(leaves[i], "hi", source, lf), source, lf + ".hi");
    const std::uint64_t first = count_field(leaves[i], "first", source, lf);
    const std::uint64_t count = count_field(leaves[i], "count", source, lf);
    if (count == 0 || first > triangles || count > triangles - first)
      throw InputError(source, lf, "the range [first, first + count) must be a non-empty range of the case's triangles");
    l.first = std::uint32_t(first);
    l.count = std::uint32_t(count);
    s.leaves.push_back(l);
  }
  // The whole scene's geometry (checked when a replay rebuilds it) and its fingerprint.
  if (auto g = j.find("geometry"); g != j.end()) {
    if (!g->is_object()) throw InputError(source, f + ".geometry", "expected an object (a scene file's geometry)");
    s.geometry = g->dump();
    s.mesh_hash = string_field(j, "mesh_hash", source, f);
    if (s.mesh_hash.size() != 16 || s.mesh_hash.find_first_not_of("0123456789abcdef") != std::string::npos)
      throw InputError(source, f + ".mesh_hash", "expected 16 lowercase hex digits");
  } else if (j.contains("mesh_hash")) {
    throw InputError(source, f + ".mesh_hash", "given without scene.geometry");
  }
  if (auto sec = j.find("secondary"); sec != j.end()) {
    const std::string sf = f + ".secondary";
    const json& pr = require(*sec, "primary", source, sf);
    Ray p;
    p.org = parse_vec(require(pr, "org", source, sf + ".primary"), source, sf + ".primary.org");
    p.dir = parse_vec(require(pr, "dir", source, sf + ".primary"), source, sf + ".primary.dir");
    if (p.dir == Vec3f()) throw InputError(source, sf + ".primary.dir", "the direction is the zero vector");
    p.tnear = parse_float_field(require(pr, "tnear", source, sf + ".primary"), source, sf + ".primary.tnear");
    p.tfar = parse_float_field(require(pr, "tfar", source, sf + ".primary"), source, sf + ".primary.tfar", true);
    if (!(p.tnear >= 0.0f) || !(p.tfar > p.tnear))
      throw InputError(source, sf + ".primary", "needs 0 <= tnear < tfar");
    s.primary = p;
    s.policy = string_field(*sec, "policy", source, sf);
    s.direction = string_field(*sec, "direction", source, sf);
  }
  return s;
}

}  // namespace

float parse_float_field(const json& j, const std::string& source, const std::string& field,
                        bool allow_inf) {
  float f;
  if (j.is_string()) {
    const std::string s = j.get<std::string>();
    char* end = nullptr;
    errno = 0;
    f = std::strtof(s.c_str(), &end);
    if (s.empty() || end != s.c_str() + s.size())
      throw InputError(source, field, quote_input(s) + " is not a number");
    // Also for tfar: an infinite tfar is written "inf", not as a number too large for float.
    if (errno == ERANGE && std::isinf(f))
      throw InputError(source, field, quote_input(s) + " overflows float");
  } else if (j.is_number()) {
    const double d = j.get<double>();
    f = float(d);
    if (std::isinf(f) && std::isfinite(d)) throw InputError(source, field, j.dump() + " overflows float");
  } else {
    throw InputError(source, field, "expected a number or a hex-float string");
  }
  if (std::isnan(f)) throw InputError(source, field, "NaN is not allowed");
  if (std::isinf(f) && !allow_inf) throw InputError(source, field, "infinity is not allowed");
  return f;
}

json case_to_json(const Case& c) {
  json tris = json::array();
  for (const Triangle& t : c.triangles) tris.push_back({vec_to_json(t[0]), vec_to_json(t[1]), vec_to_json(t[2])});
  json j = {{"format", kCaseFormat},
          {"ray",
           {{"org", vec_to_json(c.ray.org)},
            {"dir", vec_to_json(c.ray.dir)},
            {"tnear", hex_float(c.ray.tnear)},
            {"tfar", hex_float(c.ray.tfar)}}},
          {"triangles", tris},
          {"topology", std::string(to_string(c.topology))},
          {"generator", c.generator},
          {"seed", c.seed},
          {"index", c.index}};
  if (c.scene) j["scene"] = scene_to_json(*c.scene);
  return j;
}

Case case_from_json(const json& j, const std::string& source) {
  if (!j.is_object()) throw InputError(source, "", "expected a JSON object");
  const json& fmt = require(j, "format", source, "");
  if (!fmt.is_string() || fmt.get<std::string>() != kCaseFormat)
    throw InputError(source, "format", "expected \"" + std::string(kCaseFormat) + "\", got " + json_brief(fmt));
  Case c;
  const json& ray = require(j, "ray", source, "");
  c.ray.org = parse_vec(require(ray, "org", source, "ray"), source, "ray.org");
  c.ray.dir = parse_vec(require(ray, "dir", source, "ray"), source, "ray.dir");
  if (c.ray.dir == Vec3f()) throw InputError(source, "ray.dir", "the direction is the zero vector");
  c.ray.tnear = parse_float_field(require(ray, "tnear", source, "ray"), source, "ray.tnear");
  c.ray.tfar = parse_float_field(require(ray, "tfar", source, "ray"), source, "ray.tfar", true);
  if (c.ray.tnear < 0.0f) throw InputError(source, "ray.tnear", "must be >= 0");
  if (!(c.ray.tfar > c.ray.tnear)) throw InputError(source, "ray.tfar", "must be greater than tnear");
  const json& tris = require(j, "triangles", source, "");
  if (!tris.is_array() || tris.empty()) throw InputError(source, "triangles", "expected a non-empty array");
  for (std::size_t i = 0; i < tris.size(); ++i) {
    const std::string f = "triangles[" + std::to_string(i) + "]";
    if (!tris[i].is_array() || tris[i].size() != 3) throw InputError(source, f, "expected 3 vertices");
    Triangle t;
    for (int v = 0; v < 3; ++v) t[v] = parse_vec(tris[i][v], source, f + "[" + std::to_string(v) + "]");
    c.triangles.push_back(t);
  }
  const json& topo = require(j, "topology", source, "");
  const auto t = topo.is_string() ? topology_from_string(topo.get<std::string>()) : std::nullopt;
  if (!t) throw InputError(source, "topology", "expected one of single, shared_edge, fan, closed, mesh_patch");
  c.topology = *t;
  // Provenance is optional on input (hand-written cases need not have it).
  if (auto it = j.find("generator"); it != j.end()) {
    if (!it->is_string()) throw InputError(source, "generator", "expected a string");
    c.generator = it->get<std::string>();
  }
  for (const char* key : {"seed", "index"}) {
    if (auto it = j.find(key); it != j.end()) {
      if (!is_count(*it)) throw InputError(source, key, "expected a non-negative integer");
      (std::string(key) == "seed" ? c.seed : c.index) = it->get<std::uint64_t>();
    }
  }
  if (auto it = j.find("scene"); it != j.end()) c.scene = scene_from_json(*it, source, c.triangles.size());
  return c;
}

Case load_case(const std::filesystem::path& path) { return case_from_json(read_json_file(path), path.string()); }

std::string case_content_hash(const Case& c) {
  Fingerprint f;
  f.mix(c.ray.org);
  f.mix(c.ray.dir);
  f.mix(c.ray.tnear);
  f.mix(c.ray.tfar);
  f.mix(std::uint32_t(c.topology));
  for (const Triangle& t : c.triangles)
    for (int v = 0; v < 3; ++v) f.mix(t[v]);
  return f.hex();
}

}  // namespace wtcheck
