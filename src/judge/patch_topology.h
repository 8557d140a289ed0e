// Which edges and vertices of a patch are shared. Vertices are identified by
// bitwise-equal coordinates (so -0 and +0 are different vertices). Edge k of a triangle is
// the one opposite vertex k (the paper's U, V, W for k = 0, 1, 2), directed from vertex
// k+1 to vertex k+2. A slot names one use of an edge: 3 * triangle + k.
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "geometry/triangle.h"

namespace wtcheck {

struct PatchTopology {
  std::vector<std::array<int, 3>> vertex_id;  // per triangle, per corner (-1: excluded)
  std::vector<std::array<int, 3>> edge_id;    // per triangle, per edge (-1: excluded)
  std::vector<int> edge_use;                  // triangles using each edge
  std::vector<int> vertex_use;                // corners at each vertex
  std::vector<int> vertex_corner;             // the first corner (3 * triangle + c) of each vertex
  // For each edge, the first two slots (in slot order) that use it; -1 when fewer.
  std::vector<std::array<int, 2>> edge_slots;
  // The shared-edge matching: every pair of uses {a, b} (a < b) of one proper edge by two
  // different triangles; one pair for a manifold edge, every pair for an edge used three
  // or more times.
  std::vector<std::array<int, 2>> shared_pairs;

  // Whether the edge in `slot` joins two distinct vertices.
  bool proper(int slot) const {
    const auto& ids = vertex_id[std::size_t(slot / 3)];
    return ids[(slot % 3 + 1) % 3] != ids[(slot % 3 + 2) % 3];
  }
  // Whether the edges in slots a and b (the same edge) are traversed in opposite directions.
  bool opposite(int a, int b) const {
    return vertex_id[std::size_t(a / 3)][(a % 3 + 1) % 3] == vertex_id[std::size_t(b / 3)][(b % 3 + 2) % 3];
  }
};

// Analyses the triangles whose `include` flag is set (all when empty) into `out`,
// reusing its storage; the others get id -1 and count for nothing. Ids are given in
// order of first use. A whole patch whose vertex ids are those of the last whole patch
// of its size analysed on the thread (the same mesh placed anew) is checked against that
// analysis and given it, instead of being analysed again.
void analyze_patch(std::span<const Triangle> tris, std::span<const char> include, PatchTopology& out);
// How many whole-patch analyses this thread has taken from a previous patch so far.
std::uint64_t patch_analyses_reused();

// The topology of the triangles of `all`'s patch whose `include` flag is set, from `all`
// (no vertex is compared again): the same ids, uses counted over the included triangles
// only (and shared_pairs among them); the others get id -1.
void restrict_patch(const PatchTopology& all, std::span<const char> include, PatchTopology& out);

}  // namespace wtcheck
