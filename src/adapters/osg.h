// `osg` and `osg_double`: OpenSceneGraph (libopenscenegraph-dev) osgUtil::LineSegmentIntersector
// over a kd-tree of the mesh, with its float and its double precision hint.
#pragma once

#include <memory>

#include "geometry/indexed_mesh.h"
#include "scene/tracer.h"

namespace wtcheck {

std::unique_ptr<SceneTracer> make_osg_tracer(const IndexedMesh& mesh);
std::unique_ptr<SceneTracer> make_osg_double_tracer(const IndexedMesh& mesh);

}  // namespace wtcheck
