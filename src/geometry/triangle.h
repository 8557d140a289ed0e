// A single-precision triangle; the winding a -> b -> c defines its front face.
#pragma once

#include "geometry/vec3.h"

namespace wtcheck {

struct Triangle {
  Vec3f v[3];
  const Vec3f& operator[](int i) const { return v[i]; }
  Vec3f& operator[](int i) { return v[i]; }
  bool operator==(const Triangle&) const = default;
};

}  // namespace wtcheck
