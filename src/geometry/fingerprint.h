// Content fingerprints: FNV-1a over the bits of floats and integers, printed as 16
// lowercase hex digits. Case file names and the mesh a saved scene case rebuilds use it.
#pragma once

#include <bit>
#include <cstdint>
#include <cstdio>
#include <string>

#include "geometry/indexed_mesh.h"
#include "geometry/vec3.h"

namespace wtcheck {

struct Fingerprint {
  std::uint64_t h = 0xcbf29ce484222325ull;
  void mix(std::uint32_t w) {
    for (int b = 0; b < 4; ++b) h = (h ^ ((w >> (8 * b)) & 0xffu)) * 0x100000001b3ull;
  }
  void mix(float f) { mix(std::bit_cast<std::uint32_t>(f)); }
  void mix(const Vec3f& v) {
    for (int k = 0; k < 3; ++k) mix(v[k]);
  }
  std::string hex() const {
    char buf[17];
    std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
    return buf;
  }
};

// The mesh bit for bit: vertex and face counts, vertices, then faces.
inline std::string mesh_fingerprint(const IndexedMesh& m) {
  Fingerprint f;
  f.mix(std::uint32_t(m.vertices.size()));
  f.mix(std::uint32_t(m.faces.size()));
  for (const Vec3f& v : m.vertices) f.mix(v);
  for (const auto& face : m.faces)
    for (std::uint32_t i : face) f.mix(i);
  return f.hex();
}

}  // namespace wtcheck
