// Which edges and vertices of a patch are shared and which edges form its outer
// boundary. Vertices are identified by bitwise-equal coordinates. Edge k of a
// triangle is the one opposite vertex k (the paper's U, V, W for k = 0, 1, 2).
#pragma once

#include <array>
#include <span>
#include <vector>

#include "geometry/triangle.h"

namespace wtcheck {

struct PatchTopology {
  std::vector<std::array<int, 3>> vertex_id;  // per triangle, per corner
  std::vector<std::array<int, 3>> edge_id;    // per triangle, per edge
  std::vector<int> edge_use;                  // triangles using each edge
  std::vector<int> vertex_use;                // triangles using each vertex
};

// Analyses the triangles whose `include` flag is set (all when empty); the
// others get no ids and count for nothing.
PatchTopology analyze_patch(std::span<const Triangle> tris, std::span<const char> include = {});

}  // namespace wtcheck
