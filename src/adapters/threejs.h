// `threejs` (scene) and `threejs_ray` (campaign): three.js through the process protocol,
// peers/threejs/peer.mjs run by Node.js (npm `three` and `three-mesh-bvh`, pinned by
// peers/threejs/package-lock.json and installed by scripts/setup.sh).
#pragma once

#include <memory>
#include <optional>
#include <string>

#include "geometry/indexed_mesh.h"
#include "scene/tracer.h"

namespace wtcheck {

inline constexpr const char* kThreejsRayKernel = "threejs_ray";

// The command that starts the peer, when this build found Node.js and the installed packages.
std::optional<std::string> threejs_command();

// The scene adapter: a THREE.Mesh with three-mesh-bvh's accelerated raycast.
std::unique_ptr<SceneTracer> make_threejs_tracer(const IndexedMesh& mesh);

}  // namespace wtcheck
