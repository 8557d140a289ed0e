// A single-precision ray o + t d with the open parameter range (tnear, tfar).
#pragma once

#include <limits>

#include "geometry/vec3.h"

namespace wtcheck {

struct Ray {
  Vec3f org;
  Vec3f dir;
  float tnear = 0.0f;
  float tfar = std::numeric_limits<float>::infinity();
  bool operator==(const Ray&) const = default;
};

}  // namespace wtcheck
