#include "scene/meshes.h"

#include <algorithm>
#include <cmath>
#include <unordered_map>
#include <utility>
#include <vector>

namespace wtcheck {

namespace {

// R rings (poles included as rings 0 and R) and S slices: 2 S (R - 1) triangles.
Mesh uv_grid(std::uint32_t rings, std::uint32_t slices, double radius, const Vec3d& center) {
  Mesh m;
  auto put = [&](double x, double y, double z) {
    m.vertices.push_back(Vec3f(float(center[0] + radius * x), float(center[1] + radius * y), float(center[2] + radius * z)));
  };
  put(0, 0, 1);  // north pole: vertex 0
  for (std::uint32_t r = 1; r < rings; ++r) {
    const double theta = M_PI * double(r) / double(rings);
    for (std::uint32_t s = 0; s < slices; ++s) {
      const double phi = 2 * M_PI * double(s) / double(slices);
      put(std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta));
    }
  }
  put(0, 0, -1);  // south pole
  const std::uint32_t south = std::uint32_t(m.vertices.size() - 1);
  auto ring_vertex = [&](std::uint32_t r, std::uint32_t s) { return 1 + (r - 1) * slices + s % slices; };
  for (std::uint32_t s = 0; s < slices; ++s) m.faces.push_back({0, ring_vertex(1, s), ring_vertex(1, s + 1)});
  for (std::uint32_t r = 1; r + 1 < rings; ++r) {
    for (std::uint32_t s = 0; s < slices; ++s) {
      const std::uint32_t a = ring_vertex(r, s), b = ring_vertex(r + 1, s), c = ring_vertex(r + 1, s + 1),
                          d = ring_vertex(r, s + 1);
      m.faces.push_back({a, b, c});
      m.faces.push_back({a, c, d});
    }
  }
  for (std::uint32_t s = 0; s < slices; ++s)
    m.faces.push_back({south, ring_vertex(rings - 1, s + 1), ring_vertex(rings - 1, s)});
  return m;
}

}  // namespace

Mesh uv_sphere(std::uint64_t approx_triangles, double radius, const Vec3d& center) {
  // 2 S (R - 1) = N with S = 2 (R - 1): R - 1 = sqrt(N / 4).
  const std::uint32_t rings = std::max<std::uint32_t>(3, std::uint32_t(std::lround(std::sqrt(double(approx_triangles) / 4.0))) + 1);
  return uv_grid(rings, 2 * (rings - 1), radius, center);
}

Mesh needle_sphere(std::uint64_t approx_triangles, double radius, const Vec3d& center) {
  constexpr std::uint32_t kRings = 8;
  const std::uint32_t slices =
      std::max<std::uint32_t>(3, std::uint32_t(std::lround(double(approx_triangles) / (2.0 * (kRings - 1)))));
  return uv_grid(kRings, slices, radius, center);
}

Mesh icosphere(std::uint64_t approx_triangles, double radius, const Vec3d& center) {
  unsigned levels = 0;
  while (levels < 12 && 20.0 * std::pow(4.0, levels + 0.5) < double(approx_triangles)) ++levels;
  // The icosahedron on the unit sphere, counter-clockwise from outside, in double.
  const double g = (1.0 + std::sqrt(5.0)) / 2.0;
  std::vector<Vec3d> v = {{-1, g, 0}, {1, g, 0}, {-1, -g, 0}, {1, -g, 0}, {0, -1, g}, {0, 1, g},
                          {0, -1, -g}, {0, 1, -g}, {g, 0, -1}, {g, 0, 1}, {-g, 0, -1}, {-g, 0, 1}};
  std::vector<std::array<std::uint32_t, 3>> f = {{0, 11, 5}, {0, 5, 1}, {0, 1, 7},   {0, 7, 10}, {0, 10, 11},
                                                 {1, 5, 9},  {5, 11, 4}, {11, 10, 2}, {10, 7, 6}, {7, 1, 8},
                                                 {3, 9, 4},  {3, 4, 2},  {3, 2, 6},   {3, 6, 8},  {3, 8, 9},
                                                 {4, 9, 5},  {2, 4, 11}, {6, 2, 10},  {8, 6, 7},  {9, 8, 1}};
  auto unit = [](const Vec3d& p) {
    const double l = std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);
    return Vec3d(p[0] / l, p[1] / l, p[2] / l);
  };
  for (Vec3d& p : v) p = unit(p);
  for (unsigned l = 0; l < levels; ++l) {
    // One midpoint per edge, shared by both faces of the edge.
    std::unordered_map<std::uint64_t, std::uint32_t> mid;
    mid.reserve(f.size() * 3 / 2);
    auto midpoint = [&](std::uint32_t a, std::uint32_t b) {
      const auto [lo, hi] = std::minmax(a, b);
      const std::uint64_t key = (std::uint64_t(lo) << 32) | hi;
      const auto it = mid.find(key);
      if (it != mid.end()) return it->second;
      v.push_back(unit(Vec3d((v[a][0] + v[b][0]) / 2, (v[a][1] + v[b][1]) / 2, (v[a][2] + v[b][2]) / 2)));
      return mid[key] = std::uint32_t(v.size() - 1);
    };
    std::vector<std::array<std::uint32_t, 3>> next;
    next.reserve(4 * f.size());
    for (const auto& t : f) {
      const std::uint32_t ab = midpoint(t[0], t[1]), bc = midpoint(t[1], t[2]), ca = midpoint(t[2], t[0]);
      next.push_back({t[0], ab, ca});
      next.push_back({t[1], bc, ab});
      next.push_back({t[2], ca, bc});
      next.push_back({ab, bc, ca});
    }
    f = std::move(next);
  }
  Mesh m;
  m.vertices.reserve(v.size());
  for (const Vec3d& p : v)
    m.vertices.push_back(Vec3f(float(center[0] + radius * p[0]), float(center[1] + radius * p[1]),
                               float(center[2] + radius * p[2])));
  m.faces = std::move(f);
  return m;
}

}  // namespace wtcheck
