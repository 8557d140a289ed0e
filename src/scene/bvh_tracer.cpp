#include "scene/tracer.h"

namespace wtcheck {
namespace {

class BvhTracer final : public SceneTracer {
 public:
  BvhTracer(const Bvh& bvh, const KernelInfo& k, TraversalKind t) : bvh_(bvh), kernel_(k), kind_(t) {}
  std::string kernel() const override { return std::string(kernel_.name); }
  std::string traversal() const override { return std::string(to_string(kind_)); }
  bool culls_backfaces() const override { return kernel_.culls_backfaces; }
  HitPointBound hit_point_bound() const override { return kernel_.hit_point_bound; }
  std::optional<TraceResult> trace(const Ray& ray, TraversalStats& ts, KernelStats& ks) const override {
    const auto h = wtcheck::trace(bvh_, ray, *kernel_.impl, kind_, ks, ts);
    if (!h) return std::nullopt;
    return TraceResult{h->hit.t, bvh_.order[h->triangle]};
  }
  bool all_hits(const Ray& ray, std::vector<TraceResult>& out) const override {
    thread_local std::vector<SceneHit> hits;
    KernelStats ks;
    TraversalStats ts;
    trace_all(bvh_, ray, *kernel_.impl, kind_, hits, ks, ts);
    out.clear();
    for (const SceneHit& h : hits) out.push_back(TraceResult{h.hit.t, bvh_.order[h.triangle]});
    return true;
  }

 private:
  const Bvh& bvh_;
  const KernelInfo& kernel_;
  TraversalKind kind_;
};

}  // namespace

std::unique_ptr<SceneTracer> make_bvh_tracer(const Bvh& bvh, const KernelInfo& kernel, TraversalKind kind) {
  return std::make_unique<BvhTracer>(bvh, kernel, kind);
}

bool is_scene_kernel(const std::string& name) {
  for (const char* k : kSceneKernels)
    if (name == k) return true;
  return false;
}

}  // namespace wtcheck
