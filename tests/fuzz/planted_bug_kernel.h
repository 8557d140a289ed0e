// A deliberately broken copy of the two-sided watertight kernel, compiled only into the
// planted-bug fuzz target (WTCHECK_FUZZ_PLANTED_BUG; never into the default build). It
// shows that the differential target finds a real watertightness bug (docs/fuzzing.md).
//
// The bug: one comparison of the edge test flipped from `U < 0` to `U <= 0`, so an exact
// zero on edge U (the ray exactly through edge b -> c) counts as outside for front faces.
// A single triangle only misses an in-band edge hit (tolerated), but where edge U is the
// shared edge of two front faces both triangles miss: a crack.
#pragma once

#include "kernels/kernel.h"
#include "kernels/registry.h"
#include "kernels/watertight.h"
#include "kernels/watertight_probe.h"

namespace wtcheck::fuzz {

struct WatertightPlantedBug {
  static WatertightRay<float> prepare(const Ray& ray) { return watertight_prepare<float>(ray); }
  static std::optional<KernelHit> intersect(const WatertightRay<float>& r, const Triangle& tri, KernelStats& stats) {
    // The 2D stage is the real one (so the sign checks see correct values); only the
    // edge test below differs from watertight_intersect<float, false, true>.
    const WatertightEdges<float> e = watertight_edges<float, true>(r, tri, stats);
    const float U = e.U, V = e.V, W = e.W;
    if ((U <= 0.0f || V < 0.0f || W < 0.0f) && (U > 0.0f || V > 0.0f || W > 0.0f)) return std::nullopt;  // planted
    const float det = U + V + W;
    if (det == 0.0f) return std::nullopt;
    const float T = U * (r.Sz * e.Ak[2]) + V * (r.Sz * e.Bk[2]) + W * (r.Sz * e.Ck[2]);
    const float sT = det < 0.0f ? -T : T;
    const float sdet = det < 0.0f ? -det : det;
    if (sT <= r.tnear * sdet || sT >= r.tfar * sdet) return std::nullopt;
    const float rcp = 1.0f / det;
    return KernelHit{T * rcp, V * rcp, W * rcp, U * rcp};
  }
};

inline const KernelInfo& planted_bug_kernel() {
  static const KernelAdapter<WatertightPlantedBug> impl;
  static const KernelInfo info{"watertight_planted_bug", "watertight with U < 0 flipped to U <= 0 (fuzzer self-test)",
                               "tests/fuzz/planted_bug_kernel.h", false, &impl, &watertight_probe<true>};
  return info;
}

}  // namespace wtcheck::fuzz
