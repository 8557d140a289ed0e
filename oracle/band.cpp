#include "oracle/band.h"

#include <cmath>

#include "geometry/shear_axes.h"
#include "oracle/ball.h"

namespace wtcheck::oracle {
namespace {

constexpr double kEps = 0x1p-24;   // unit roundoff of float
constexpr double kEta = 0x1p-149;  // smallest subnormal float: bounds two half-ulp floors

}  // namespace

Band compute_band(const Ray& ray, const Triangle& tri) {
  const ShearAxes ax = shear_axes(ray.dir);
  const double dz = ray.dir[ax.kz];
  // Exact shear constants Dx/Dz and Dy/Dz, enclosed.
  const Ball Sx = divide({ray.dir[ax.kx], 0.0}, dz), Sy = divide({ray.dir[ax.ky], 0.0}, dz);
  Ball x[3], y[3], z[3];
  for (int v = 0; v < 3; ++v) {
    const Ball X = Ball{tri[v][ax.kx], 0.0} - Ball{ray.org[ax.kx], 0.0};
    const Ball Y = Ball{tri[v][ax.ky], 0.0} - Ball{ray.org[ax.ky], 0.0};
    const Ball Z = Ball{tri[v][ax.kz], 0.0} - Ball{ray.org[ax.kz], 0.0};
    const double mz = mag(Z);
    // Section 3.3: the float x' is within 5 eps (|x - Px| + |z - Pz|) of the exact one;
    // with subnormal results each of the two rounded products adds at most 2^-150.
    const double floor_xy = kEta * (1.0 + 2.0 * mz);
    x[v] = widen(X - Sx * Z, (5.0 * kEps * (mag(X) + mz) + floor_xy) * kBallGrow);
    y[v] = widen(Y - Sy * Z, (5.0 * kEps * (mag(Y) + mz) + floor_xy) * kBallGrow);
    // z' = Sz (z - Pz): three roundings, (1 + eps)^3 - 1 < 4 eps, plus the floors.
    const Ball zs = divide(Z, dz);
    z[v] = widen(zs, (4.0 * kEps * mag(zs) + kEta * (1.0 + 2.0 * mz)) * kBallGrow);
  }
  Band b;
  for (int v = 0; v < 3; ++v) {
    b.box[v][0] = lower(x[v]);
    b.box[v][1] = upper(x[v]);
    b.box[v][2] = lower(y[v]);
    b.box[v][3] = upper(y[v]);
  }
  // U, V, W on the perturbed boxes (edges opposite vertices 0, 1, 2). Each variable
  // occurs once, so these enclosures are the exact ranges up to rounding.
  const Ball e[3] = {x[2] * y[1] - y[2] * x[1], x[0] * y[2] - y[0] * x[2], x[1] * y[0] - y[1] * x[0]};
  for (int k = 0; k < 3; ++k) {
    b.robust[k] = sign(e[k]);
    b.zero_count += b.robust[k] == 0;
  }
  const int sdet = sign(e[0] + e[1] + e[2]);
  b.det_sign = sdet;
  if (sdet == 0) return b;
  // Magnitudes of the products in each edge function, for the kernel's evaluation error.
  const double m[3] = {mag(x[2]) * mag(y[1]) + mag(y[2]) * mag(x[1]),
                       mag(x[0]) * mag(y[2]) + mag(y[0]) * mag(x[2]),
                       mag(x[1]) * mag(y[0]) + mag(y[1]) * mag(x[0])};
  // Sign of (T - bound det) relative to det, widened by the float evaluation error of
  // the kernel's depth test: U, V, W carry at most 2 eps M_k + 2 eta each, and T and
  // bound * det add at most 3 eps of their terms (docs/band.md).
  auto side = [&](double bound) {
    Ball n{0.0, 0.0};
    double err_mag = 0.0, err_cnt = 1.0;
    for (int k = 0; k < 3; ++k) {
      const Ball zk = z[k] - Ball{bound, 0.0};
      n = n + e[k] * zk;
      err_mag += m[k] * (mag(zk) + std::fabs(bound));
      err_cnt += mag(zk) + std::fabs(bound);
    }
    const double err = (8.0 * kEps * err_mag + 8.0 * kEta * err_cnt) * kBallGrow;
    return sign(widen(n, err)) * sdet;  // +1: t > bound robustly, -1: t < bound robustly
  };
  const int near_side = side(ray.tnear);
  const int far_side = std::isfinite(ray.tfar) ? side(ray.tfar) : -1;
  if (near_side > 0 && far_side < 0)
    b.range = RangeState::inside;
  else if (near_side < 0 || far_side > 0)
    b.range = RangeState::outside;
  return b;
}

}  // namespace wtcheck::oracle
