#include "campaign/patch_topology.h"

#include <algorithm>
#include <bit>
#include <cstdint>
#include <utility>

namespace wtcheck {

PatchTopology analyze_patch(std::span<const Triangle> tris, std::span<const char> include) {
  PatchTopology p;
  p.vertex_id.assign(tris.size(), {-1, -1, -1});
  p.edge_id.assign(tris.size(), {-1, -1, -1});
  using Key = std::array<std::uint32_t, 3>;
  std::vector<Key> vertices;
  std::vector<std::pair<int, int>> edges;
  auto vid = [&](const Vec3f& v) {
    const Key k{std::bit_cast<std::uint32_t>(v[0]), std::bit_cast<std::uint32_t>(v[1]),
                std::bit_cast<std::uint32_t>(v[2])};
    auto it = std::find(vertices.begin(), vertices.end(), k);
    if (it != vertices.end()) return int(it - vertices.begin());
    vertices.push_back(k);
    p.vertex_use.push_back(0);
    return int(vertices.size() - 1);
  };
  for (std::size_t t = 0; t < tris.size(); ++t) {
    if (!include.empty() && !include[t]) continue;
    for (int c = 0; c < 3; ++c) {
      p.vertex_id[t][c] = vid(tris[t][c]);
      ++p.vertex_use[p.vertex_id[t][c]];
    }
    for (int k = 0; k < 3; ++k) {
      int a = p.vertex_id[t][(k + 1) % 3], b = p.vertex_id[t][(k + 2) % 3];
      if (a > b) std::swap(a, b);
      auto it = std::find(edges.begin(), edges.end(), std::make_pair(a, b));
      if (it == edges.end()) {
        edges.emplace_back(a, b);
        p.edge_use.push_back(0);
        it = edges.end() - 1;
      }
      p.edge_id[t][k] = int(it - edges.begin());
      ++p.edge_use[p.edge_id[t][k]];
    }
  }
  return p;
}

}  // namespace wtcheck
