// The instrumented 2D stage of the float watertight kernels: the values the sign checks
// of `wtcheck verify` and of campaigns read, computed by the code the kernel runs.
#pragma once

#include <span>

#include "kernels/edge_probe.h"
#include "kernels/watertight.h"

namespace wtcheck {

// `out[i]` for `tris[i]`, the ray's set-up made once (an EdgeProbe::Plain).
template <bool Fallback>
void watertight_probe(const Ray& ray, std::span<const Triangle> tris, std::span<EdgeSample> out) {
  KernelStats stats;
  const WatertightRay<float> r = watertight_prepare<float>(ray);
  for (std::size_t i = 0; i < tris.size(); ++i) {
    const auto e = watertight_edges<float, Fallback>(r, tris[i], stats);
    EdgeSample& s = out[i];
    s.Ax = e.Ax, s.Ay = e.Ay, s.Bx = e.Bx, s.By = e.By, s.Cx = e.Cx, s.Cy = e.Cy;
    s.U0 = e.U0, s.V0 = e.V0, s.W0 = e.W0;
    s.fell_back = e.fell_back;
    s.Uw = e.Uw, s.Vw = e.Vw, s.Ww = e.Ww;
    s.U = e.U, s.V = e.V, s.W = e.W;
  }
}

}  // namespace wtcheck
