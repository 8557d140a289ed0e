#include "scene/secondary_effect.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>

#include "io/input_error.h"
#include "oracle/oracle.h"
#include "scene/ray_oracle.h"
#include "scene/sampling.h"

namespace wtcheck {
namespace {

// Leaves whose boxes, widened by 2^-24 of the largest coordinate magnitude of box and
// start, the half-line from `p` along `w` may meet, evaluated in double. The exact line
// starts within 2^-52 |p*| of `p` and has direction `w` exactly, so the widening covers
// both that and the slab test's rounding: every triangle the exact line meets at s >= 0
// is in a returned leaf, and so is every triangle whose closure holds p*.
void line_candidates(const Bvh& bvh, const Vec3d& p, const Vec3f& w, std::vector<std::uint32_t>& out) {
  out.clear();
  std::vector<std::uint32_t> stack{0};
  while (!stack.empty()) {
    const BvhNode& node = bvh.nodes[stack.back()];
    stack.pop_back();
    double big = 0;
    for (int k = 0; k < 3; ++k)
      big = std::max({big, std::fabs(double(node.box.lo[k])), std::fabs(double(node.box.hi[k])), std::fabs(p[k])});
    const double m = 0x1p-24 * big + 0x1p-120;
    double t0 = 0, t1 = INFINITY;
    bool meets = true;
    for (int k = 0; k < 3 && meets; ++k) {
      const double lo = double(node.box.lo[k]) - m, hi = double(node.box.hi[k]) + m;
      if (w[k] == 0.0f) {
        meets = p[k] >= lo && p[k] <= hi;
        continue;
      }
      double a = (lo - p[k]) / double(w[k]), b = (hi - p[k]) / double(w[k]);
      if (a > b) std::swap(a, b);
      t0 = std::max(t0, a);
      t1 = std::min(t1, b);
      meets = t0 <= t1;
    }
    if (!meets) continue;
    if (node.count > 0) {
      for (std::uint32_t i = 0; i < node.count; ++i) out.push_back(node.index + i);
    } else {
      stack.push_back(node.index + 1);
      stack.push_back(node.index);
    }
  }
}

// The unit geometric normal a renderer computes, in float: (b - a) x (c - a), normalised.
Vec3f float_normal(const Triangle& t) {
  const Vec3f e1 = t[1] - t[0], e2 = t[2] - t[0];
  const Vec3f n(e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2], e1[0] * e2[1] - e1[1] * e2[0]);
  const float l = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
  return l > 0 && std::isfinite(l) ? Vec3f(n[0] / l, n[1] / l, n[2] / l) : Vec3f(0, 0, 0);
}

Vec3d unit(const Vec3d& v) {
  const double l = std::sqrt(dot(v, v));
  return Vec3d(v[0] / l, v[1] / l, v[2] / l);
}

// The secondary direction in double, before rounding to float.
Vec3d direction(const SecondaryDirection& spec, const Ray& primary, const Vec3f& p, const Vec3f& normal,
                std::uint64_t seed, std::uint64_t i) {
  const Vec3d d = to_double(primary.dir), n = to_double(normal);
  switch (spec.kind) {
    case SecondaryDirection::Kind::reflect:
      return unit(d - (2 * dot(d, n)) * n);
    case SecondaryDirection::Kind::hemisphere: {
      // Uniform over the hemisphere the primary ray came from (the side opposite to d).
      Rng r = case_rng(seed, "secondary_visibility/hemisphere", i);
      const Vec3d u = random_direction(r);
      const double side = dot(d, n) < 0 ? 1.0 : -1.0;
      return dot(u, n) * side >= 0 ? u : -1.0 * u;
    }
    case SecondaryDirection::Kind::towards:
      return unit(spec.point - to_double(p));
  }
  return d;
}

bool valid(const std::optional<TraceResult>& h, const Ray& ray, std::size_t triangles) {
  return h && h->triangle < triangles && h->t > ray.tnear && h->t < ray.tfar;
}

// Where `tri` (a Bvh::triangles index) is among the candidates.
std::optional<std::size_t> position(const std::vector<std::uint32_t>& candidates, std::uint32_t tri) {
  const auto it = std::find(candidates.begin(), candidates.end(), tri);
  if (it == candidates.end()) return std::nullopt;
  return std::size_t(it - candidates.begin());
}

}  // namespace

SecondaryDirection parse_secondary_direction(const std::string& text, const std::string& source, const std::string& field) {
  SecondaryDirection d;
  d.text = text;
  if (text == "reflect") return d;
  if (text == "hemisphere") {
    d.kind = SecondaryDirection::Kind::hemisphere;
    return d;
  }
  if (text.rfind("towards:", 0) == 0) {
    d.kind = SecondaryDirection::Kind::towards;
    const std::string rest = text.substr(8);
    const char* s = rest.c_str();
    for (int k = 0; k < 3; ++k) {
      char* end = nullptr;
      const double v = std::strtod(s, &end);
      const char want = k < 2 ? ',' : '\0';
      if (end == s || *end != want || !std::isfinite(v))
        throw InputError(source, field, "towards:X,Y,Z needs three finite numbers, got " + quote_input(text));
      d.point[k] = v;
      s = end + (k < 2 ? 1 : 0);
    }
    return d;
  }
  throw InputError(source, field, "unknown direction " + quote_input(text) + "; valid: reflect, hemisphere, towards:X,Y,Z");
}

std::vector<SpawnPolicy> default_policies() {
  std::vector<SpawnPolicy> out;
  for (const char* p : kDefaultPolicies) out.push_back(parse_spawn_policy(p, "kDefaultPolicies", ""));
  return out;
}

std::vector<SecondaryDirection> default_directions() {
  std::vector<SecondaryDirection> out;
  for (const char* d : kDefaultDirections) out.push_back(parse_secondary_direction(d, "kDefaultDirections", ""));
  return out;
}

const char* to_string(SecondaryFinding f) {
  switch (f) {
    case SecondaryFinding::none: return "";
    case SecondaryFinding::self_hit: return "self_hit";
    case SecondaryFinding::skipped_hit: return "skipped_hit";
    case SecondaryFinding::missed_hit: return "missed_hit";
    case SecondaryFinding::false_hit: return "false_hit";
  }
  return "";
}

std::string SecondarySample::verdict() const {
  if (finding != SecondaryFinding::none) return to_string(finding);
  return origin_inside ? "origin_inside" : "";
}

Ray secondary_primary_ray(const Bvh& bvh, std::uint64_t seed, std::uint64_t i) {
  Rng r = case_rng(seed, "secondary_visibility", i);
  return ray_from_grown_box(bvh, r);
}

SecondaryLine secondary_line(const Bvh& bvh, const std::vector<std::uint32_t>& bvh_index, const SceneTracer& tracer,
                             const Ray& primary, const std::optional<TraceResult>& hit,
                             const SecondaryDirection& dir_spec, std::uint64_t seed, std::uint64_t i,
                             const std::optional<Vec3f>& w_override) {
  SecondaryLine L;
  L.primary = primary;
  if (!valid(hit, primary, bvh_index.size())) return L;
  L.triangle = bvh_index[hit->triangle];
  const Triangle& tri = bvh.triangles[L.triangle];
  L.p = ray_hit_point(primary, hit->t);
  L.normal = float_normal(tri);
  if (L.normal == Vec3f(0, 0, 0)) return L;
  if (const HitPointBound b = tracer.hit_point_bound()) L.bound = b(primary, tri, hit->t);
  L.dir = w_override ? *w_override : to_float(direction(dir_spec, primary, L.p, L.normal, seed, i));
  if (!std::isfinite(L.dir[0]) || !std::isfinite(L.dir[1]) || !std::isfinite(L.dir[2])) return L;
  const std::optional<Vec3d> estimate = oracle::exact_hit_point_estimate(primary, tri);
  if (!estimate) return L;
  line_candidates(bvh, *estimate, L.dir, L.candidates);
  if (!position(L.candidates, L.triangle)) L.candidates.push_back(L.triangle);
  std::vector<Triangle> tris;
  tris.reserve(L.candidates.size());
  for (std::uint32_t c : L.candidates) tris.push_back(bvh.triangles[c]);
  L.truth = oracle::secondary_truth(primary, tri, L.dir, tris);
  L.judged = L.truth.on_triangle && L.truth.leave_side != 0;
  return L;
}

SecondarySample judge_spawn(const Bvh& bvh, const std::vector<std::uint32_t>& bvh_index, const SceneTracer& tracer,
                            const SecondaryLine& L, const SpawnPolicy& policy) {
  SecondarySample s;
  const std::optional<Ray> ray = spawn_ray(policy, SpawnInput{L.p, L.normal, L.dir, L.bound});
  if (!ray) return s;
  s.spawned = true;
  s.secondary = *ray;
  const Triangle& tri = bvh.triangles[L.triangle];
  s.origin_inside = oracle::plane_side(tri, ray->org) == -L.truth.leave_side;
  KernelStats ks;
  TraversalStats ts;
  const auto t0 = std::chrono::steady_clock::now();
  s.hit = tracer.trace(*ray, ts, ks);
  s.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::optional<std::size_t> at;
  if (s.hit) {
    if (!valid(s.hit, *ray, bvh_index.size())) s.invalid_hit = true;
    else at = position(L.candidates, bvh_index[s.hit->triangle]);
  }
  const bool hit = s.hit && !s.invalid_hit;
  // A hit on the surface at the spawn point, although the line leaves it.
  if (at && L.truth.at_point[*at]) {
    s.finding = SecondaryFinding::self_hit;
    return s;
  }
  oracle::Stats stats;
  if (L.truth.any_first) {
    if (at && L.truth.first[*at]) return s;
    // The line's first hit is not reported. Skipped: it lies on the path from p* to where
    // the spawned ray starts. Missed: the tracer reports nothing although the spawned ray
    // robustly meets it. Another triangle reported instead is the spawned ray's own first
    // hit (it is displaced from the line), not judged here.
    for (std::size_t f = 0; f < L.candidates.size(); ++f) {
      if (!L.truth.first[f]) continue;
      const Triangle& first = bvh.triangles[L.candidates[f]];
      if (oracle::meets_start_path(L.primary, bvh.triangles[L.triangle], first, *ray)) {
        s.finding = SecondaryFinding::skipped_hit;
        return s;
      }
      if (!hit && robust_hit(oracle::classify(*ray, first, stats), false)) s.finding = SecondaryFinding::missed_hit;
    }
    return s;
  }
  if (hit) {
    const oracle::PairResult r = oracle::classify(*ray, bvh.triangles[bvh_index[s.hit->triangle]], stats);
    if (robust_miss(r, false)) s.finding = SecondaryFinding::false_hit;
  }
  return s;
}

}  // namespace wtcheck
