#include "scene/meshes.h"

#include <algorithm>
#include <cmath>

namespace wtcheck {

Mesh uv_sphere(std::uint64_t approx_triangles, double radius, const Vec3d& center) {
  // 2 S (R - 1) = N with S = 2 (R - 1): R - 1 = sqrt(N / 4).
  const std::uint32_t rings = std::max<std::uint32_t>(2, std::uint32_t(std::lround(std::sqrt(double(approx_triangles) / 4.0))) + 1);
  const std::uint32_t slices = 2 * (rings - 1);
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

}  // namespace wtcheck
