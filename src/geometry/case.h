// A test case: one ray and a patch of triangles with its topology.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "geometry/ray.h"
#include "geometry/triangle.h"

namespace wtcheck {

// How the triangles of a patch are connected. Cracks are judged on the union
// of the patch, so the generator states what the patch is meant to be.
enum class Topology { single, shared_edge, fan, closed };

inline std::string_view to_string(Topology t) {
  switch (t) {
    case Topology::single: return "single";
    case Topology::shared_edge: return "shared_edge";
    case Topology::fan: return "fan";
    case Topology::closed: return "closed";
  }
  return "single";
}

inline std::optional<Topology> topology_from_string(std::string_view s) {
  for (Topology t : {Topology::single, Topology::shared_edge, Topology::fan, Topology::closed})
    if (to_string(t) == s) return t;
  return std::nullopt;
}

struct Case {
  Ray ray;
  std::vector<Triangle> triangles;
  Topology topology = Topology::single;
  std::string generator;  // provenance only: replay does not need it
  std::uint64_t seed = 0;
  std::uint64_t index = 0;
};

}  // namespace wtcheck
