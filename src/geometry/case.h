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
enum class Topology { single, shared_edge, fan, closed, mesh_patch };

inline std::string_view to_string(Topology t) {
  switch (t) {
    case Topology::single: return "single";
    case Topology::shared_edge: return "shared_edge";
    case Topology::fan: return "fan";
    case Topology::closed: return "closed";
    case Topology::mesh_patch: return "mesh_patch";
  }
  return "single";
}

inline std::optional<Topology> topology_from_string(std::string_view s) {
  for (Topology t : {Topology::single, Topology::shared_edge, Topology::fan, Topology::closed, Topology::mesh_patch})
    if (to_string(t) == s) return t;
  return std::nullopt;
}

// Where a case cut from a scene came from, and the part of the acceleration structure
// needed to replay the traversal: the scene bounds (the conservative traversal's error
// terms depend on them) and the BVH leaves the ray reached near the failure, each with
// its box and its range of this case's triangles. Leaf boxes contain their parents'
// children only, so a leaf that passes the slab test has ancestors that pass it too
// (the slab test is monotone in the box); replaying the leaves replays the traversal.
struct CaseLeaf {
  Vec3f lo, hi;
  std::uint32_t first = 0, count = 0;
};

struct SceneRecord {
  std::string scene;      // description of the mesh
  std::string effect;     // interior_visibility, exact_closest_hit, grazing_visibility
  std::string kernel;     // the kernel and traversal that failed
  std::string traversal;  // "standard", "conservative", "ize", or the scene kernel's own
  std::string finding;    // leak, wrong_closest, false_hit
  std::uint64_t ray_index = 0;
  Vec3f bounds_lo, bounds_hi;
  std::vector<CaseLeaf> leaves;
  // The whole scene, for tracers that need it rebuilt: the scene file's "geometry" object
  // as JSON text (empty when not recorded) and the fingerprint of the mesh it makes.
  std::string geometry;
  std::string mesh_hash;
  // secondary_visibility: the primary ray the case's (secondary) ray was spawned from, and
  // the policy and direction spec it was spawned with.
  std::optional<Ray> primary;
  std::string policy, direction;
};

struct Case {
  Ray ray;
  std::vector<Triangle> triangles;
  Topology topology = Topology::single;
  std::string generator;  // provenance only: replay does not need it
  std::uint64_t seed = 0;
  std::uint64_t index = 0;
  std::optional<SceneRecord> scene;  // set for cases saved by `wtcheck scene`
};

}  // namespace wtcheck
