// What an instrumented watertight-family float kernel exposes for one ray/triangle pair:
// the transformed vertices and the edge functions U, V, W before and after the double
// fallback. Claims 1-3 of the paper are checked on these values (src/judge/sign_checks.h).
#pragma once

#include <cstddef>
#include <span>

#include "geometry/ray.h"
#include "geometry/triangle.h"

namespace wtcheck {

struct EdgeSample {
  float Ax = 0, Ay = 0, Bx = 0, By = 0, Cx = 0, Cy = 0;  // sheared x, y of the vertices
  float U0 = 0, V0 = 0, W0 = 0;                          // single-precision edge functions
  bool fell_back = false;                                // some of them was exactly 0
  double Uw = 0, Vw = 0, Ww = 0;                         // the double fallback's values
  float U = 0, V = 0, W = 0;                             // what the edge tests use
};

// A kernel's probe: a plain function over one ray and several triangles (the ray's set-up
// made once, as the kernel makes it), or a function of one pair with a context (a kernel
// built under other compiler flags, reached through src/kernels/variant_abi.h). Empty for
// kernels without a watertight 2D stage.
class EdgeProbe {
 public:
  using Plain = void (*)(const Ray&, std::span<const Triangle>, std::span<EdgeSample>);
  using Bound = void (*)(const void* ctx, const Ray&, const Triangle&, EdgeSample&);
  constexpr EdgeProbe() = default;
  constexpr EdgeProbe(std::nullptr_t) {}
  constexpr EdgeProbe(Plain f) : plain_(f) {}
  constexpr EdgeProbe(Bound f, const void* ctx) : bound_(f), ctx_(ctx) {}
  explicit operator bool() const { return plain_ != nullptr || bound_ != nullptr; }
  // The same probe: kernels that share a 2D stage (watertight and watertight_cull) share it.
  bool operator==(const EdgeProbe&) const = default;
  EdgeSample operator()(const Ray& ray, const Triangle& tri) const {
    EdgeSample s;
    if (plain_)
      plain_(ray, {&tri, 1}, {&s, 1});
    else
      bound_(ctx_, ray, tri, s);
    return s;
  }
  // `out[i]` for `tris[i]`.
  void each(const Ray& ray, std::span<const Triangle> tris, std::span<EdgeSample> out) const {
    if (plain_) return plain_(ray, tris, out);
    for (std::size_t i = 0; i < tris.size(); ++i) bound_(ctx_, ray, tris[i], out[i]);
  }

 private:
  Plain plain_ = nullptr;
  Bound bound_ = nullptr;
  const void* ctx_ = nullptr;
};

}  // namespace wtcheck
