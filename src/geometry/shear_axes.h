// The axis permutation of the paper's shear transform (Appendix A): kz is the
// dimension of largest |dir| (first wins ties), kx and ky follow cyclically and
// are swapped when dir[kz] < 0 so that the transform preserves winding.
#pragma once

#include <cmath>
#include <utility>

#include "geometry/vec3.h"

namespace wtcheck {

struct ShearAxes {
  int kx = 0, ky = 1, kz = 2;
};

template <class Real>
ShearAxes shear_axes(const Vec3<Real>& dir) {
  ShearAxes a;
  a.kz = 0;
  if (std::fabs(dir[1]) > std::fabs(dir[a.kz])) a.kz = 1;
  if (std::fabs(dir[2]) > std::fabs(dir[a.kz])) a.kz = 2;
  a.kx = a.kz + 1 == 3 ? 0 : a.kz + 1;
  a.ky = a.kx + 1 == 3 ? 0 : a.kx + 1;
  if (dir[a.kz] < Real(0)) std::swap(a.kx, a.ky);
  return a;
}

}  // namespace wtcheck
