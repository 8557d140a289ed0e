// A scene tracer answers "what does this ray hit first" for a whole scene: either one
// of our kernels through one of our traversals, or a scene-level kernel that brings its
// own acceleration structure and traversal (Embree).
#pragma once

#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "bvh/bvh.h"
#include "bvh/traversal.h"
#include "kernels/registry.h"

namespace wtcheck {

struct TraceResult {
  float t = 0.0f;
  std::uint32_t triangle = 0;  // index into the scene's input triangles
};

class SceneTracer {
 public:
  virtual ~SceneTracer() = default;
  virtual std::string kernel() const = 0;
  virtual std::string traversal() const = 0;
  virtual std::optional<TraceResult> trace(const Ray& ray, TraversalStats& ts, KernelStats& ks) const = 0;
  // A batch of rays (a tracer behind an ABI or a process answers a batch in one call).
  virtual void trace_many(std::span<const Ray> rays, std::span<std::optional<TraceResult>> out, TraversalStats& ts,
                          KernelStats& ks) const {
    for (std::size_t i = 0; i < rays.size(); ++i) out[i] = trace(rays[i], ts, ks);
  }
  // Every hit in the ray's (tnear, tfar), in any order, into `out` (cleared first); false
  // when the tracer cannot list them (a tracer ABI table without all_hits, a program).
  virtual bool all_hits(const Ray& ray, std::vector<TraceResult>& out) const {
    out.clear();
    (void)ray;
    return false;
  }
  // The library behind the tracer and its version, for the reports ("" for our own).
  virtual std::string library() const { return ""; }
  // Whether `trace` counts box and triangle tests (Embree does not expose them).
  virtual bool counts_tests() const { return true; }
  // Whether the kernel reports front faces only (the oracle's cull-mode obligations apply).
  virtual bool culls_backfaces() const { return false; }
  // The kernel's claimed error bound for the hit point o + t d (kernels/hit_point.h), or
  // null: a tracer whose internals are not ours claims none.
  virtual HitPointBound hit_point_bound() const { return nullptr; }
};

// The traversal name of tracers that bring their own (users' ray casters).
inline constexpr const char* kNativeTraversal = "native";

// A tracer that answers batches only (behind an ABI or a process): one ray is a batch of one.
class BatchSceneTracer : public SceneTracer {
 public:
  std::optional<TraceResult> trace(const Ray& ray, TraversalStats& ts, KernelStats& ks) const final {
    std::optional<TraceResult> out;
    trace_many(std::span(&ray, 1), std::span(&out, 1), ts, ks);
    return out;
  }
  void trace_many(std::span<const Ray> rays, std::span<std::optional<TraceResult>> out, TraversalStats& ts,
                  KernelStats& ks) const override = 0;
  bool counts_tests() const override { return false; }
  std::string traversal() const override { return kNativeTraversal; }
};

// One of our kernels through one of our traversals of `bvh` (which must outlive it).
std::unique_ptr<SceneTracer> make_bvh_tracer(const Bvh& bvh, const KernelInfo& kernel, TraversalKind kind);

// Scene-level kernels: `embree` (default scene flags) and `embree_robust`
// (RTC_SCENE_FLAG_ROBUST), built over the same triangles.
inline constexpr const char* kSceneKernels[] = {"embree", "embree_robust"};
bool is_scene_kernel(const std::string& name);
std::unique_ptr<SceneTracer> make_scene_kernel(const std::string& name, const std::vector<Triangle>& tris);

}  // namespace wtcheck
