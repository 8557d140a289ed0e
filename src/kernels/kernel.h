// The small interface through which the harness and the BVH call a
// kernel: per-ray set-up once, then the per-triangle test for each triangle.
#pragma once

#include <concepts>
#include <cstdint>
#include <new>
#include <optional>
#include <span>
#include <type_traits>
#include <utility>

#include "geometry/lanes.h"
#include "geometry/ray.h"
#include "geometry/triangle.h"
#include "geometry/triangle_columns.h"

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
  std::uint64_t screened = 0;   // triangles a lane screen rejected (intersect_batch)
};

// Type-erased storage for a kernel's per-ray set-up, so that a traversal can prepare
// once and test triangles one at a time.
struct PreparedRay {
  alignas(16) unsigned char bytes[192];
};

class Kernel {
 public:
  virtual ~Kernel() = default;
  // Tests `ray` against every triangle of `tris`, writing one result per triangle.
  virtual void intersect(const Ray& ray, std::span<const Triangle> tris,
                         std::span<std::optional<KernelHit>> out, KernelStats& stats) const = 0;
  // The same on a batch: the answers are intersect()'s on `batch.triangles`, bit for bit
  // (a NaN's payload aside, which the compiler need not keep); a kernel may use
  // `batch.columns` (when given: the same triangles by columns) to screen several
  // triangles at once. Columns of another size are ignored.
  virtual void intersect_batch(const Ray& ray, const TriangleBatch& batch, std::span<std::optional<KernelHit>> out,
                               KernelStats& stats) const {
    intersect(ray, batch.triangles, out, stats);
  }
  // Per-ray set-up into `p`; then per-triangle tests; `set_tfar` narrows the range
  // (a traversal looking for the closest hit).
  virtual void prepare(const Ray& ray, PreparedRay& p) const = 0;
  virtual std::optional<KernelHit> test(const PreparedRay& p, const Triangle& tri, KernelStats& stats) const = 0;
  virtual void set_tfar(PreparedRay& p, float tfar) const = 0;
};

// An algorithm's lane screen: `Algo::rejected_lanes(prepared, columns, i)` has bit l set
// when `Algo::intersect` surely returns no hit for triangle i + l (l below lanes::kLanes),
// decided from the values the per-triangle test computes, computed lane by lane.
template <class Algo, class Pre>
concept HasLaneScreen = requires(const Pre& p, const TriangleColumns& c, std::size_t i) {
  { Algo::rejected_lanes(p, c, i) } -> std::same_as<unsigned>;
};

// Adapts an algorithm `Algo` with `Algo::prepare(ray)` (per-ray set-up) and
// `Algo::intersect(prepared, tri, stats)` (per-triangle test) to `Kernel`; with a lane
// screen, a batch's triangles go to the per-triangle test only where the screen does not
// reject them.
template <class Algo>
class KernelAdapter final : public Kernel {
  using Pre = decltype(Algo::prepare(std::declval<const Ray&>()));
  static_assert(sizeof(Pre) <= sizeof(PreparedRay::bytes) && alignof(Pre) <= 16);
  static_assert(std::is_trivially_copyable_v<Pre>);

 public:
  void intersect(const Ray& ray, std::span<const Triangle> tris,
                 std::span<std::optional<KernelHit>> out, KernelStats& stats) const override {
    const auto prepared = Algo::prepare(ray);
    for (std::size_t i = 0; i < tris.size(); ++i) out[i] = Algo::intersect(prepared, tris[i], stats);
  }
  void intersect_batch(const Ray& ray, const TriangleBatch& batch, std::span<std::optional<KernelHit>> out,
                       KernelStats& stats) const override {
    const auto prepared = Algo::prepare(ray);
    const std::span<const Triangle> tris = batch.triangles;
    std::size_t i = 0;
    // Whole groups of lanes through the screen; the rest (all of a batch without columns)
    // through the per-triangle test alone.
    if constexpr (HasLaneScreen<Algo, Pre>) {
      constexpr std::size_t L = lanes::kLanes;
      if (tris.size() >= L && batch.columns && batch.columns->size == tris.size()) {
        for (; i + L <= tris.size(); i += L) {
          const unsigned rejected = Algo::rejected_lanes(prepared, *batch.columns, i);
          stats.screened += lanes::count(rejected);
          for (std::size_t l = 0; l < L; ++l)
            out[i + l] = (rejected >> l) & 1u ? std::nullopt : Algo::intersect(prepared, tris[i + l], stats);
        }
      }
    }
    for (; i < tris.size(); ++i) out[i] = Algo::intersect(prepared, tris[i], stats);
  }

  void prepare(const Ray& ray, PreparedRay& p) const override { new (p.bytes) Pre(Algo::prepare(ray)); }
  std::optional<KernelHit> test(const PreparedRay& p, const Triangle& tri, KernelStats& stats) const override {
    return Algo::intersect(*std::launder(reinterpret_cast<const Pre*>(p.bytes)), tri, stats);
  }
  void set_tfar(PreparedRay& p, float tfar) const override {
    std::launder(reinterpret_cast<Pre*>(p.bytes))->tfar = decltype(Pre::tfar)(tfar);
  }
};

}  // namespace wtcheck
