// What an instrumented watertight-family float kernel exposes for one ray/triangle pair:
// the transformed vertices and the edge functions U, V, W before and after the double
// fallback. Claims 1-3 of the paper are checked on these values (src/verify/).
#pragma once

#include "geometry/ray.h"
#include "geometry/triangle.h"

namespace wtcheck {

struct EdgeSample {
  float Ax = 0, Ay = 0, Bx = 0, By = 0, Cx = 0, Cy = 0;  // sheared x, y of the vertices
  float U0 = 0, V0 = 0, W0 = 0;                          // single-precision edge functions
  bool fell_back = false;                                // some of them was exactly 0
  double Uw = 0, Vw = 0, Ww = 0;                         // the double fallback's values
  float U = 0, V = 0, W = 0;                             // what the edge tests use
};

using EdgeProbe = EdgeSample (*)(const Ray&, const Triangle&);

}  // namespace wtcheck
