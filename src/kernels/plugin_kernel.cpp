#include "kernels/plugin_kernel.h"

#include <new>

namespace wtcheck {
wtcheck_ray to_plugin_ray(const Ray& r) {
  wtcheck_ray p;
  for (int i = 0; i < 3; ++i) p.org[i] = r.org[i], p.dir[i] = r.dir[i];
  p.tnear = r.tnear;
  p.tfar = r.tfar;
  return p;
}

namespace {

const wtcheck_ray& prepared(const PreparedRay& p) { return *std::launder(reinterpret_cast<const wtcheck_ray*>(p.bytes)); }

}  // namespace

void PluginKernel::intersect(const Ray& ray, std::span<const Triangle> tris, std::span<std::optional<KernelHit>> out,
                             KernelStats& stats) const {
  PreparedRay p;
  prepare(ray, p);
  for (std::size_t i = 0; i < tris.size(); ++i) out[i] = test(p, tris[i], stats);
}

void PluginKernel::prepare(const Ray& ray, PreparedRay& p) const { new (p.bytes) wtcheck_ray(to_plugin_ray(ray)); }

std::optional<KernelHit> PluginKernel::test(const PreparedRay& p, const Triangle& tri, KernelStats&) const {
  wtcheck_hit h{0.0f, 0.0f, 0.0f};
  if (!fn_(&prepared(p), tri[0].v, tri[1].v, tri[2].v, &h)) return std::nullopt;
  // The ABI's hit point is (1-u-v) a + u b + v c; the harness's w weights a.
  return KernelHit{h.t, h.u, h.v, 1.0f - h.u - h.v};
}

void PluginKernel::set_tfar(PreparedRay& p, float tfar) const {
  std::launder(reinterpret_cast<wtcheck_ray*>(p.bytes))->tfar = tfar;
}

}  // namespace wtcheck
