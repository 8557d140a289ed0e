// Procedural closed meshes for scene campaigns. Vertices are computed in double,
// placed (center included) and rounded to float once, so shared vertices stay shared.
#pragma once

#include <cstdint>

#include "geometry/indexed_mesh.h"

namespace wtcheck {

using Mesh = IndexedMesh;

// A UV sphere with about `approx_triangles` triangles: R rings and S = 2 (R - 1) slices
// give 2 S (R - 1) = 4 (R - 1)^2 triangles (fans of S at each pole, 2 S per band between);
// at least R = 3 (16 triangles: with R = 2 the two fans coincide).
Mesh uv_sphere(std::uint64_t approx_triangles, double radius, const Vec3d& center);

// A vertex-rich closed sphere of needles: 8 rings and S = N / 14 slices, so the two poles
// are fans of S triangles and every triangle is a needle (for N = 40,000: 2,857 slices,
// triangles about 180 times longer than wide).
Mesh needle_sphere(std::uint64_t approx_triangles, double radius, const Vec3d& center);

// An icosphere: the icosahedron subdivided L times (20 * 4^L triangles, L chosen so the
// count is nearest to `approx_triangles` in ratio), vertices projected onto the sphere.
Mesh icosphere(std::uint64_t approx_triangles, double radius, const Vec3d& center);

}  // namespace wtcheck
