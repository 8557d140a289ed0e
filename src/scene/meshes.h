// Procedural closed meshes for scene campaigns. Vertices are computed in double,
// placed (center included) and rounded to float once, so shared vertices stay shared.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "geometry/triangle.h"

namespace wtcheck {

struct Mesh {
  std::vector<Vec3f> vertices;
  std::vector<std::array<std::uint32_t, 3>> faces;  // outward (counter-clockwise seen from outside)
  std::vector<Triangle> triangles() const;
};

// A UV sphere with about `approx_triangles` triangles: R rings and S = 2R slices
// give 2 S (R - 1) triangles (fans at the poles, split quads between).
Mesh uv_sphere(std::uint64_t approx_triangles, double radius, const Vec3d& center);

}  // namespace wtcheck
