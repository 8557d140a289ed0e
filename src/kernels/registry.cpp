#include "kernels/registry.h"

#include "kernels/moller_trumbore.h"
#include "kernels/plucker.h"
#include "kernels/watertight.h"

namespace wtcheck {
namespace {

constexpr std::string_view kWoop2013 =
    "Woop, Benthin, Wald. Watertight Ray/Triangle Intersection. JCGT 2(1), 2013";
constexpr std::string_view kMoller1997 =
    "Moller, Trumbore. Fast, Minimum Storage Ray-Triangle Intersection. JGT 2(1), 1997";
constexpr std::string_view kKinChoi1995 =
    "Kin, Choi. Efficient Ray-Triangle Intersection Using Plucker Coordinates. 1995; "
    "Jones. Intersecting a Ray and a Triangle with Plucker Coordinates. Ray Tracing News 13(1), 2000";

const KernelAdapter<Watertight<float, false, true>> watertight_impl;
const KernelAdapter<Watertight<float, true, true>> watertight_cull_impl;
const KernelAdapter<Watertight<float, false, false>> watertight_nofallback_impl;
const KernelAdapter<MollerTrumbore<float>> moller_trumbore_impl;
const KernelAdapter<MollerTrumbore<double>> moller_trumbore_double_impl;
const KernelAdapter<Plucker<float>> plucker_impl;

template <bool Fallback>
EdgeSample watertight_probe(const Ray& ray, const Triangle& tri) {
  KernelStats stats;
  const auto e = watertight_edges<float, Fallback>(watertight_prepare<float>(ray), tri, stats);
  EdgeSample s;
  s.Ax = e.Ax, s.Ay = e.Ay, s.Bx = e.Bx, s.By = e.By, s.Cx = e.Cx, s.Cy = e.Cy;
  s.U0 = e.U0, s.V0 = e.V0, s.W0 = e.W0;
  s.fell_back = e.fell_back;
  s.Uw = e.Uw, s.Vw = e.Vw, s.Ww = e.Ww;
  s.U = e.U, s.V = e.V, s.W = e.W;
  return s;
}

const KernelInfo kKernels[] = {
    {"watertight", "two-sided watertight test with double fallback on zero edges (Appendix A)",
     kWoop2013, false, &watertight_impl, &watertight_probe<true>},
    {"watertight_cull", "watertight test with backface culling and double fallback", kWoop2013, true, &watertight_cull_impl,
     &watertight_probe<true>},
    {"watertight_nofallback", "two-sided watertight test without the double fallback (Sec. 3.2)",
     kWoop2013, false, &watertight_nofallback_impl, &watertight_probe<false>},
    {"moller_trumbore", "Moller-Trumbore as published: float, |det| < 1e-6 rejected, u+v <= 1",
     kMoller1997, false, &moller_trumbore_impl},
    {"moller_trumbore_double", "Moller-Trumbore as published, in double precision", kMoller1997, false, &moller_trumbore_double_impl},
    {"plucker", "Plucker-coordinate world-space edge tests in float (Kin and Choi)", kKinChoi1995, false, &plucker_impl},
};

}  // namespace

std::span<const KernelInfo> all_kernels() { return kKernels; }

const KernelInfo* find_kernel(std::string_view name) {
  for (const KernelInfo& k : kKernels)
    if (k.name == name) return &k;
  return nullptr;
}

std::string kernel_names() {
  std::string s;
  for (const KernelInfo& k : kKernels) {
    if (!s.empty()) s += ", ";
    s += k.name;
  }
  return s;
}

}  // namespace wtcheck
