// A kernel that forwards every call to another one; tests derive from it to change one
// answer. Its batch path is the per-triangle path (Kernel's default) unless a test
// overrides it.
#pragma once

#include "kernels/kernel.h"

namespace wtcheck::testing {

class ForwardingKernel : public Kernel {
 public:
  explicit ForwardingKernel(const Kernel& inner) : inner_(inner) {}
  void intersect(const Ray& ray, std::span<const Triangle> tris, std::span<std::optional<KernelHit>> out,
                 KernelStats& stats) const override {
    inner_.intersect(ray, tris, out, stats);
  }
  void prepare(const Ray& ray, PreparedRay& p) const override { inner_.prepare(ray, p); }
  std::optional<KernelHit> test(const PreparedRay& p, const Triangle& tri, KernelStats& stats) const override {
    return inner_.test(p, tri, stats);
  }
  void set_tfar(PreparedRay& p, float tfar) const override { inner_.set_tfar(p, tfar); }

 protected:
  const Kernel& inner() const { return inner_; }

 private:
  const Kernel& inner_;
};

}  // namespace wtcheck::testing
