#include "campaign/shrink.h"

#include <bit>
#include <cmath>
#include <cstdint>
#include <algorithm>
#include <functional>
#include <optional>
#include <vector>

#include "judge/judge.h"

namespace wtcheck {
namespace {

// Simplicity of a float: fewer significant bits first, then a smaller exponent.
std::pair<int, int> complexity(float f) {
  if (f == 0.0f) return {0, 0};
  int e;
  std::frexp(f, &e);
  return {significant_bits(f), std::abs(e - 1)};
}

// Keeps the `bits` leading significant bits of f (rounding toward zero).
float truncate_bits(float f, int bits) {
  if (f == 0.0f || !std::isfinite(f)) return f;
  int e;
  const float m = std::frexp(f, &e);  // |m| in [0.5, 1)
  const float scale = std::ldexp(1.0f, bits);
  return std::ldexp(std::trunc(m * scale) / scale, e);
}

std::vector<float> candidates(float x) {
  std::vector<float> c = {0.0f, std::copysign(1.0f, x)};
  for (int b : {1, 2, 3, 4, 6, 8, 12, 16, 20}) c.push_back(truncate_bits(x, b));
  // Smaller exponents: the same significand, halved towards 1 in magnitude.
  int e;
  std::frexp(x, &e);
  if (e > 1) c.push_back(std::ldexp(x, -(e - 1) / 2));
  if (e < 0) c.push_back(std::ldexp(x, (-e) / 2));
  return c;
}

}  // namespace

int total_significant_bits(const Case& c) {
  int b = 0;
  for (int k = 0; k < 3; ++k) b += significant_bits(c.ray.org[k]) + significant_bits(c.ray.dir[k]);
  for (const Triangle& t : c.triangles)
    for (int v = 0; v < 3; ++v)
      for (int k = 0; k < 3; ++k) b += significant_bits(t[v][k]);
  return b;
}

int significant_bits(float f) {
  if (f == 0.0f || !std::isfinite(f)) return 0;
  std::uint32_t m = std::bit_cast<std::uint32_t>(f) & 0x7fffffu;
  const bool normal = (std::bit_cast<std::uint32_t>(f) & 0x7f800000u) != 0;
  if (normal) m |= 0x800000u;
  return 32 - std::countl_zero(m) - std::countr_zero(m);
}

Case shrink_case(const Case& input, const KernelInfo& kernel, int kind, ShrinkStats& stats,
                 std::uint64_t max_evaluations) {
  Case c = input;
  stats.triangles_before = c.triangles.size();
  stats.bits_before = total_significant_bits(c);
  auto fails = [&](const Case& x) {
    ++stats.evaluations;
    return judge_case(kernel, x).fails(kind);
  };
  auto budget = [&] { return stats.evaluations < max_evaluations; };

  bool changed = true;
  while (changed && budget()) {
    changed = false;
    // Drop triangles, last first.
    for (std::size_t i = c.triangles.size(); i-- > 0 && c.triangles.size() > 1 && budget();) {
      Case x = c;
      x.triangles.erase(x.triangles.begin() + std::ptrdiff_t(i));
      if (fails(x)) {
        c = std::move(x);
        changed = true;
      }
    }
    // Simplify one coordinate: `get` reads it, `set` writes it everywhere it occurs.
    // Returns the accepted value, if any.
    auto simplify = [&](float cur, const std::function<void(Case&, float)>& set) -> std::optional<float> {
      for (float cand : candidates(cur)) {
        if (!budget()) return std::nullopt;
        if (!(complexity(cand) < complexity(cur)) || !std::isfinite(cand)) continue;
        Case x = c;
        set(x, cand);
        if (x.ray.dir == Vec3f()) continue;
        if (fails(x)) {
          c = std::move(x);
          changed = true;
          return cand;
        }
      }
      return std::nullopt;
    };
    for (int k = 0; k < 3; ++k) {
      simplify(c.ray.org[k], [k](Case& x, float f) { x.ray.org[k] = f; });
      simplify(c.ray.dir[k], [k](Case& x, float f) { x.ray.dir[k] = f; });
    }
    // Distinct vertices, with all their copies.
    std::vector<Vec3f> distinct;
    for (const Triangle& t : c.triangles)
      for (int v = 0; v < 3; ++v)
        if (std::find(distinct.begin(), distinct.end(), t[v]) == distinct.end()) distinct.push_back(t[v]);
    for (Vec3f cur : distinct) {
      for (int k = 0; k < 3; ++k) {
        const Vec3f at = cur;
        const auto accepted = simplify(at[k], [at, k](Case& x, float f) {
          for (Triangle& t : x.triangles)
            for (int v = 0; v < 3; ++v)
              if (t[v] == at) t[v][k] = f;
        });
        if (accepted) cur[k] = *accepted;  // follow the vertex to its new place
      }
    }
  }
  stats.triangles_after = c.triangles.size();
  stats.bits_after = total_significant_bits(c);
  return c;
}

}  // namespace wtcheck
