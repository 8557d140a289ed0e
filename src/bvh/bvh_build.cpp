#include "bvh/bvh.h"

#include <algorithm>
#include <array>

namespace wtcheck {
namespace {

constexpr int kBins = 16;

struct Ref {
  Aabb box;
  Vec3f centroid;
  std::uint32_t id;
};

struct Task {
  std::uint32_t node, begin, end;
};

}  // namespace

Bvh build_bvh(std::span<const Triangle> tris, unsigned max_leaf) {
  Bvh bvh;
  const std::uint32_t n = std::uint32_t(tris.size());
  std::vector<Ref> refs(n);
  for (std::uint32_t i = 0; i < n; ++i) {
    Aabb b;
    for (int v = 0; v < 3; ++v) b.grow(tris[i][v]);
    refs[i] = {b, Vec3f(0.5f * (b.lo[0] + b.hi[0]), 0.5f * (b.lo[1] + b.hi[1]), 0.5f * (b.lo[2] + b.hi[2])), i};
  }
  bvh.nodes.reserve(n ? 2 * (n / std::max(1u, max_leaf / 2)) + 1 : 1);
  bvh.nodes.emplace_back();
  std::vector<Task> stack{{0, 0, n}};
  while (!stack.empty()) {
    const Task t = stack.back();
    stack.pop_back();
    Aabb box, cbox;
    for (std::uint32_t i = t.begin; i < t.end; ++i) {
      box.grow(refs[i].box);
      cbox.grow(refs[i].centroid);
    }
    bvh.nodes[t.node].box = box;
    const std::uint32_t count = t.end - t.begin;
    auto make_leaf = [&] {
      bvh.nodes[t.node].index = t.begin;
      bvh.nodes[t.node].count = count;
    };
    // Longest centroid axis.
    int axis = 0;
    for (int k = 1; k < 3; ++k)
      if (cbox.hi[k] - cbox.lo[k] > cbox.hi[axis] - cbox.lo[axis]) axis = k;
    const float extent = cbox.hi[axis] - cbox.lo[axis];
    // One triangle, or centroids that cannot be told apart: a leaf.
    if (count <= 1 || !(extent > 0.0f)) {
      make_leaf();
      continue;
    }
    // Bin the centroids and sweep for the cheapest split.
    std::array<Aabb, kBins> bin_box;
    std::array<std::uint32_t, kBins> bin_count{};
    const float scale = float(kBins) / extent;
    auto bin_of = [&](const Ref& r) {
      const int b = int((r.centroid[axis] - cbox.lo[axis]) * scale);
      return std::clamp(b, 0, kBins - 1);
    };
    for (std::uint32_t i = t.begin; i < t.end; ++i) {
      const int b = bin_of(refs[i]);
      bin_box[b].grow(refs[i].box);
      ++bin_count[b];
    }
    std::array<float, kBins> left_cost{};
    Aabb acc;
    std::uint32_t acc_n = 0;
    for (int b = 0; b < kBins - 1; ++b) {
      acc.grow(bin_box[b]);
      acc_n += bin_count[b];
      left_cost[b] = acc.half_area() * float(acc_n);
    }
    float best = INFINITY;
    int best_bin = -1;
    acc = Aabb{};
    acc_n = 0;
    for (int b = kBins - 1; b > 0; --b) {
      acc.grow(bin_box[b]);
      acc_n += bin_count[b];
      const float cost = left_cost[b - 1] + acc.half_area() * float(acc_n);
      if (acc_n < count && acc_n > 0 && cost < best) {
        best = cost;
        best_bin = b;
      }
    }
    // SAH with unit intersection cost and unit traversal cost (the parent's box test).
    const float leaf_cost = box.half_area() * float(count);
    if (best_bin < 0 || (count <= max_leaf && best + box.half_area() >= leaf_cost)) {
      make_leaf();
      continue;
    }
    const auto mid_it = std::partition(refs.begin() + t.begin, refs.begin() + t.end,
                                       [&](const Ref& r) { return bin_of(r) < best_bin; });
    const std::uint32_t mid = std::uint32_t(mid_it - refs.begin());
    const std::uint32_t left = std::uint32_t(bvh.nodes.size());
    bvh.nodes.emplace_back();
    bvh.nodes.emplace_back();
    bvh.nodes[t.node].index = left;
    bvh.nodes[t.node].count = 0;
    stack.push_back({left + 1, mid, t.end});
    stack.push_back({left, t.begin, mid});
  }
  bvh.triangles.resize(n);
  bvh.order.resize(n);
  for (std::uint32_t i = 0; i < n; ++i) {
    bvh.order[i] = refs[i].id;
    bvh.triangles[i] = tris[refs[i].id];
  }
  return bvh;
}

}  // namespace wtcheck
