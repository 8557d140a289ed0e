// The built-in kernels, listed once: the registry instantiates each of them in the
// pinned build, and src/kernels/flag_variant.cpp instantiates the same list again under
// other compiler flags (the NAME@fma and NAME@fastmath kernels).
#pragma once

#include "kernels/hit_point.h"
#include "kernels/moller_trumbore.h"
#include "kernels/plucker.h"
#include "kernels/watertight.h"
#include "kernels/watertight_probe.h"
#include "kernels/watertight_single.h"

namespace wtcheck {

using WatertightTwoSided = Watertight<float, false, FallbackMode::cast>;
using WatertightCull = Watertight<float, true, FallbackMode::cast>;
using WatertightNoFallback = Watertight<float, false, FallbackMode::none>;
using WatertightWideFallback = Watertight<float, false, FallbackMode::wide>;
using WatertightSingleTwoSided = WatertightSingle<float, false>;
using WatertightSingleCull = WatertightSingle<float, true>;
using MollerTrumboreFloat = MollerTrumbore<float>;
using MollerTrumboreDouble = MollerTrumbore<double>;
using PluckerFloat = Plucker<float>;

}  // namespace wtcheck

// X(name, algorithm, culls_backfaces, edge probe or nullptr, hit-point bound or nullptr)
#define WTCHECK_FOR_EACH_BUILTIN_KERNEL(X)                                    \
  X(watertight, WatertightTwoSided, false, &watertight_probe<true>, &watertight_hit_point_bound)           \
  X(watertight_cull, WatertightCull, true, &watertight_probe<true>, &watertight_hit_point_bound)           \
  X(watertight_nofallback, WatertightNoFallback, false, &watertight_probe<false>, &watertight_hit_point_bound) \
  X(watertight_widefallback, WatertightWideFallback, false, nullptr, &watertight_hit_point_bound)           \
  X(watertight_single, WatertightSingleTwoSided, false, nullptr, &watertight_hit_point_bound)              \
  X(watertight_single_cull, WatertightSingleCull, true, nullptr, &watertight_hit_point_bound)              \
  X(moller_trumbore, MollerTrumboreFloat, false, nullptr, &moller_trumbore_hit_point_bound<float>)                     \
  X(moller_trumbore_double, MollerTrumboreDouble, false, nullptr, &moller_trumbore_hit_point_bound<double>)             \
  X(plucker, PluckerFloat, false, nullptr, &plucker_hit_point_bound<float>)
