// Which edges and vertices of a patch are shared. Vertices are identified by
// bitwise-equal coordinates. Edge k of a triangle is the one opposite vertex k (the
// paper's U, V, W for k = 0, 1, 2).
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
  // For each edge, the first two (3 * triangle + edge index) slots that use it.
  std::vector<std::array<int, 2>> edge_slots;
};

// Analyses the triangles whose `include` flag is set (all when empty) into `out`,
// reusing its storage; the others get id -1 and count for nothing.
void analyze_patch(std::span<const Triangle> tris, std::span<const char> include, PatchTopology& out);

}  // namespace wtcheck
