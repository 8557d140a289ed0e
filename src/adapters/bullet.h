// `bullet`: Bullet Physics (Debian's libbullet-dev, single precision): a
// btBvhTriangleMeshShape in a btCollisionWorld, queried with rayTest.
#pragma once

#include <memory>

#include "geometry/indexed_mesh.h"
#include "scene/tracer.h"

namespace wtcheck {

std::unique_ptr<SceneTracer> make_bullet_tracer(const IndexedMesh& mesh);

}  // namespace wtcheck
