#include "campaign/patch_topology.h"

#include <algorithm>
#include <bit>
#include <tuple>

namespace wtcheck {
namespace {

// Scratch space reused across calls on the same thread.
struct Scratch {
  std::vector<std::tuple<std::uint32_t, std::uint32_t, std::uint32_t, int>> corners;
  std::vector<std::tuple<int, int, int>> edges;
};
thread_local Scratch scratch;

// A lone triangle: its three corners are distinct vertices unless they coincide.
void analyze_single(const Triangle& t, PatchTopology& p) {
  p.vertex_id.assign(1, {0, 1, 2});
  for (int c = 1; c < 3; ++c)
    for (int b = 0; b < c; ++b)
      if (t[c] == t[b]) {
        p.vertex_id[0][c] = p.vertex_id[0][b];
        break;
      }
  p.vertex_use.assign(3, 0);
  for (int c = 0; c < 3; ++c) ++p.vertex_use[p.vertex_id[0][c]];
  p.edge_id.assign(1, {0, 1, 2});
  p.edge_use.assign(3, 1);
  p.edge_slots.assign(3, {-1, -1});
  for (int k = 0; k < 3; ++k) p.edge_slots[k][0] = k;
}

}  // namespace

void analyze_patch(std::span<const Triangle> tris, std::span<const char> include, PatchTopology& p) {
  const std::size_t n = tris.size();
  if (n == 1 && (include.empty() || include[0])) return analyze_single(tris[0], p);
  auto included = [&](std::size_t t) { return include.empty() || include[t]; };
  p.vertex_id.assign(n, {-1, -1, -1});
  p.edge_id.assign(n, {-1, -1, -1});
  p.edge_use.clear();
  p.vertex_use.clear();
  p.edge_slots.clear();
  // Vertex ids: sort the corners by their coordinate bits, equal bits share an id.
  auto& corners = scratch.corners;
  corners.clear();
  for (std::size_t t = 0; t < n; ++t) {
    if (!included(t)) continue;
    for (int c = 0; c < 3; ++c)
      corners.emplace_back(std::bit_cast<std::uint32_t>(tris[t][c][0]), std::bit_cast<std::uint32_t>(tris[t][c][1]),
                           std::bit_cast<std::uint32_t>(tris[t][c][2]), int(3 * t + c));
  }
  std::sort(corners.begin(), corners.end());
  for (std::size_t i = 0; i < corners.size(); ++i) {
    const auto& [x, y, z, slot] = corners[i];
    if (i == 0 || std::make_tuple(x, y, z) != std::make_tuple(std::get<0>(corners[i - 1]),
                                                             std::get<1>(corners[i - 1]),
                                                             std::get<2>(corners[i - 1])))
      p.vertex_use.push_back(0);
    p.vertex_id[slot / 3][slot % 3] = int(p.vertex_use.size() - 1);
    ++p.vertex_use.back();
  }
  // Edge ids: sort the (lower id, higher id) pairs.
  auto& edges = scratch.edges;
  edges.clear();
  for (std::size_t t = 0; t < n; ++t) {
    if (!included(t)) continue;
    for (int k = 0; k < 3; ++k) {
      const int a = p.vertex_id[t][(k + 1) % 3], b = p.vertex_id[t][(k + 2) % 3];
      edges.emplace_back(std::min(a, b), std::max(a, b), int(3 * t + k));
    }
  }
  std::sort(edges.begin(), edges.end());
  for (std::size_t i = 0; i < edges.size(); ++i) {
    const auto& [a, b, slot] = edges[i];
    if (i == 0 || a != std::get<0>(edges[i - 1]) || b != std::get<1>(edges[i - 1])) {
      p.edge_use.push_back(0);
      p.edge_slots.push_back({-1, -1});
    }
    p.edge_id[slot / 3][slot % 3] = int(p.edge_use.size() - 1);
    if (p.edge_use.back() < 2) p.edge_slots.back()[p.edge_use.back()] = slot;
    ++p.edge_use.back();
  }
}

}  // namespace wtcheck
