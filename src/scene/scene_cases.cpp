#include "scene/scene_cases.h"

#include <algorithm>

namespace wtcheck {

Case scene_case(const Bvh& bvh, const Ray& ray, const RayAnalysis& a, std::optional<std::uint32_t> reported,
                SceneRecord record) {
  std::vector<std::uint32_t> keep;
  std::size_t k = 0;  // walks a.triangles, which lists the leaves' triangles in leaf order
  for (std::uint32_t n : a.leaves) {
    const BvhNode& node = bvh.nodes[n];
    bool near = reported && *reported >= node.index && *reported < node.index + node.count;
    for (std::uint32_t i = 0; i < node.count; ++i, ++k) near = near || !robust_miss(a.results[k], false);
    if (near) keep.push_back(n);
  }
  // The reported hit may lie outside every candidate (a robust miss far from the ray):
  // its leaf is found by range.
  if (reported && std::none_of(keep.begin(), keep.end(), [&](std::uint32_t n) {
        return *reported >= bvh.nodes[n].index && *reported < bvh.nodes[n].index + bvh.nodes[n].count;
      })) {
    for (std::uint32_t n = 0; n < bvh.nodes.size(); ++n)
      if (bvh.nodes[n].count > 0 && *reported >= bvh.nodes[n].index && *reported < bvh.nodes[n].index + bvh.nodes[n].count)
        keep.push_back(n);
  }
  if (keep.empty()) keep = a.leaves;  // nothing near: keep every candidate leaf
  // Still nothing (the ray meets no box at all): the leaf nearest the start of the tree,
  // so that the case has triangles to replay.
  if (keep.empty())
    for (std::uint32_t n = 0; n < bvh.nodes.size() && keep.empty(); ++n)
      if (bvh.nodes[n].count > 0) keep.push_back(n);
  Case c;
  c.ray = ray;
  c.topology = Topology::mesh_patch;
  c.generator = "scene:" + record.effect;
  c.index = record.ray_index;
  record.bounds_lo = bvh.bounds().lo;
  record.bounds_hi = bvh.bounds().hi;
  record.leaves.clear();
  for (std::uint32_t n : keep) {
    const BvhNode& node = bvh.nodes[n];
    record.leaves.push_back(CaseLeaf{node.box.lo, node.box.hi, std::uint32_t(c.triangles.size()), node.count});
    for (std::uint32_t i = node.index; i < node.index + node.count; ++i) c.triangles.push_back(bvh.triangles[i]);
  }
  c.scene = std::move(record);
  return c;
}

}  // namespace wtcheck
