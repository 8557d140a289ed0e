// An indexed triangle mesh with float vertices (shared vertices bitwise shared).
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "geometry/triangle.h"

namespace wtcheck {

struct IndexedMesh {
  std::vector<Vec3f> vertices;
  std::vector<std::array<std::uint32_t, 3>> faces;  // outward: counter-clockwise seen from outside

  std::vector<Triangle> triangles() const {
    std::vector<Triangle> out;
    out.reserve(faces.size());
    for (const auto& f : faces) out.push_back(Triangle{{vertices[f[0]], vertices[f[1]], vertices[f[2]]}});
    return out;
  }
};

}  // namespace wtcheck
