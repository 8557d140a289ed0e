// A binned-SAH bounding volume hierarchy over float triangles. The triangles are
// stored reordered so that every leaf is a contiguous range.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "geometry/triangle.h"

namespace wtcheck {

struct Aabb {
  Vec3f lo{INFINITY, INFINITY, INFINITY};
  Vec3f hi{-INFINITY, -INFINITY, -INFINITY};
  void grow(const Vec3f& p) {
    for (int k = 0; k < 3; ++k) {
      lo[k] = p[k] < lo[k] ? p[k] : lo[k];
      hi[k] = p[k] > hi[k] ? p[k] : hi[k];
    }
  }
  // Component-wise, so that growing by an empty box (lo = +inf, hi = -inf) changes nothing.
  void grow(const Aabb& b) {
    for (int k = 0; k < 3; ++k) {
      lo[k] = b.lo[k] < lo[k] ? b.lo[k] : lo[k];
      hi[k] = b.hi[k] > hi[k] ? b.hi[k] : hi[k];
    }
  }
  float half_area() const {
    const float dx = hi[0] - lo[0], dy = hi[1] - lo[1], dz = hi[2] - lo[2];
    return dx < 0 ? 0.0f : dx * dy + dy * dz + dz * dx;
  }
};

// 32 bytes: a leaf holds triangles [index, index + count); an inner node (count == 0)
// has its children at index and index + 1.
struct BvhNode {
  Aabb box;
  std::uint32_t index = 0;
  std::uint32_t count = 0;
};

struct Bvh {
  std::vector<BvhNode> nodes;        // nodes[0] is the root
  std::vector<Triangle> triangles;   // in leaf order
  std::vector<std::uint32_t> order;  // triangles[i] is input triangle order[i]
  const Aabb& bounds() const { return nodes[0].box; }
};

// The inverse of Bvh::order: out[input triangle] is its index in Bvh::triangles (tracers
// report input indices, the exact side works in leaf order).
inline std::vector<std::uint32_t> leaf_order_index(const Bvh& bvh) {
  std::vector<std::uint32_t> out(bvh.order.size());
  for (std::size_t i = 0; i < bvh.order.size(); ++i) out[bvh.order[i]] = std::uint32_t(i);
  return out;
}

// Builds with 16 SAH bins per node on the longest centroid axis; leaves hold at most
// `max_leaf` triangles (fewer when splitting is cheaper).
Bvh build_bvh(std::span<const Triangle> tris, unsigned max_leaf = 4);

}  // namespace wtcheck
