// Metamorphic relations every kernel should satisfy, checked by re-running the kernel
// on transformed copies of a case:
//  - cyclic: rotating each triangle's vertices (b, c, a) keeps every hit decision;
//  - winding: reversing each triangle (a, c, b) keeps a two-sided kernel's decisions;
//  - scale: multiplying the direction by 2 (or 1/2 when 2 would overflow) keeps the
//    decisions and scales t by exactly the inverse, when the scaled direction is exact;
//  - relabel: renaming the axes x -> y -> z in ray and triangles gives identical results
//    (decisions and the bits of t, u, v).
#pragma once

#include <optional>
#include <span>
#include <string_view>
#include <vector>

#include "geometry/case.h"
#include "geometry/triangle_columns.h"
#include "kernels/registry.h"

namespace wtcheck {

enum class Relation { cyclic, winding, scale, relabel };
inline constexpr int kRelationCount = 4;
std::string_view to_string(Relation r);

// Bit r set when relation r is violated on this case.
using RelationMask = unsigned;

struct MetamorphicResult {
  RelationMask violated = 0;
  // Violations on some triangle whose pair is outside the tolerance band (only those
  // can be held against a kernel that is exact for a slightly moved triangle).
  RelationMask outside_band = 0;
};

// The transformed copies of one case are made once (start) and run through every kernel
// judged on it (check_relations).
class MetamorphicChecker {
 public:
  // Makes the transformed copies of `c`, which must outlive the calls that follow, as
  // lists and as views of `columns` (the case's triangles by columns, which must too).
  void start(const Case& c, const TriangleColumns& columns);
  // `hits`: the kernel's answers on the case; `in_band[i]`: whether triangle i's pair is in
  // band for this kernel.
  MetamorphicResult check_relations(const KernelInfo& kernel, std::span<const std::optional<KernelHit>> hits,
                                    std::span<const char> in_band);

 private:
  const Case* case_ = nullptr;
  std::vector<Triangle> cyclic_, winding_, relabel_;
  TriangleColumns columns_, cyclic_columns_, winding_columns_, relabel_columns_;
  Ray relabel_ray_;
  // The direction scaled by a power of two when the scaled ray is exact (the range scaled too).
  std::optional<Ray> scaled_ray_;
  float scale_ = 1.0f;
  std::vector<std::optional<KernelHit>> out_;
};

}  // namespace wtcheck
