// The small interface through which the harness (and later the BVH) calls a
// kernel: per-ray set-up once, then the per-triangle test for each triangle.
#pragma once

#include <cstdint>
#include <optional>
#include <span>

#include "geometry/ray.h"
#include "geometry/triangle.h"

namespace wtcheck {

// A reported hit; the hit point is w a + u b + v c, where the kernel's own w is
// reported too (it need not equal 1 - u - v in float).
struct KernelHit {
  float t = 0.0f;
  float u = 0.0f;
  float v = 0.0f;
  float w = 0.0f;
};

// Counters a kernel updates while it runs.
struct KernelStats {
  std::uint64_t fallbacks = 0;  // times the higher-precision edge fallback ran
};

class Kernel {
 public:
  virtual ~Kernel() = default;
  // Tests `ray` against every triangle of `tris`, writing one result per triangle.
  virtual void intersect(const Ray& ray, std::span<const Triangle> tris,
                         std::span<std::optional<KernelHit>> out, KernelStats& stats) const = 0;
};

// Adapts an algorithm `Algo` with `Algo::prepare(ray)` (per-ray set-up) and
// `Algo::intersect(prepared, tri, stats)` (per-triangle test) to `Kernel`.
template <class Algo>
class KernelAdapter final : public Kernel {
 public:
  void intersect(const Ray& ray, std::span<const Triangle> tris,
                 std::span<std::optional<KernelHit>> out, KernelStats& stats) const override {
    const auto prepared = Algo::prepare(ray);
    for (std::size_t i = 0; i < tris.size(); ++i) out[i] = Algo::intersect(prepared, tris[i], stats);
  }
};

}  // namespace wtcheck
