// What `wtcheck bench` measures, built once before any benchmark runs: the cases of every
// generator (exactly the campaign's: same seed, same indices), and the paper's spheres with
// their BVH, one tracer per kernel and traversal (Embree's two included) and the rays.
#pragma once

#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "bvh/bvh.h"
#include "geometry/indexed_mesh.h"
#include "generators/generator.h"
#include "geometry/case.h"
#include "geometry/triangle_columns.h"
#include "kernels/registry.h"
#include "scene/tracer.h"

namespace wtcheck::bench {

// The kernel every per-pair time is divided by, and the tracer every rays/s figure is.
inline constexpr const char* kReferenceKernel = "moller_trumbore";
inline constexpr const char* kReferenceTracer = "embree_robust";

struct GeneratorCases {
  const GeneratorInfo* generator = nullptr;
  std::vector<Case> cases;    // case i is generator->fill(seed, i)
  std::vector<TriangleColumnStore> columns;  // case i's triangles by columns
  std::uint64_t pairs = 0;    // triangles over all cases
  // Pairs where CGAL::do_intersect and the oracle's hit/miss differ (the baseline ignores
  // the ray's range and rounds org + dir; see oracle/cgal_baseline.h).
  std::uint64_t cgal_disagreements = 0;
};

GeneratorCases make_cases(const GeneratorInfo& g, std::uint64_t seed, std::uint64_t count);

// The paper's Table 2 spheres (UV spheres of radius 1, rays from the centre).
struct SphereSpec {
  const char* name;
  std::uint64_t triangles;
  double shift;  // along x
};
// The two 40K spheres, or (all) the 4M ones too.
std::span<const SphereSpec> sphere_specs(bool all);

struct SphereScene {
  SphereSpec spec{};
  std::uint64_t triangles = 0;
  IndexedMesh mesh;
  Bvh bvh;
  // Every kernel through every traversal (kernel-major), then embree and embree_robust, the
  // adapters and the users' tracers (--tracer, --tracer-cmd).
  std::vector<std::unique_ptr<SceneTracer>> tracers;
  std::vector<Ray> rays;  // interior_visibility's rays from the centre (scene/effects.h)
};

std::unique_ptr<SphereScene> make_sphere(const SphereSpec& spec, std::span<const KernelInfo* const> kernels,
                                         std::uint64_t rays, std::uint64_t seed);

// The name of a tracer's benchmark row: "<kernel>+<traversal>".
std::string tracer_name(const SceneTracer& t);

}  // namespace wtcheck::bench
