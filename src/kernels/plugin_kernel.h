// A kernel behind the plugin ABI (include/wtcheck/plugin.h) as a harness Kernel.
#pragma once

#include "kernels/kernel.h"
#include "wtcheck/plugin.h"

namespace wtcheck {

// The ABIs' ray (include/wtcheck/ray.h) of a harness ray.
wtcheck_ray to_plugin_ray(const Ray& r);

class PluginKernel final : public Kernel {
 public:
  explicit PluginKernel(wtcheck_intersect_fn fn) : fn_(fn) {}
  void intersect(const Ray& ray, std::span<const Triangle> tris, std::span<std::optional<KernelHit>> out,
                 KernelStats& stats) const override;
  void prepare(const Ray& ray, PreparedRay& p) const override;
  std::optional<KernelHit> test(const PreparedRay& p, const Triangle& tri, KernelStats& stats) const override;
  void set_tfar(PreparedRay& p, float tfar) const override;

 private:
  wtcheck_intersect_fn fn_;
};

}  // namespace wtcheck
