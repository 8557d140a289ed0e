// The exact t's enclosures in double (docs/band.md, "The exact t"): where one of them
// rounds to a single float, that float is the exact t rounded, and no exact rational is
// made. Pure double arithmetic under the default rounding mode; no CGAL.
#include <cmath>
#include <utility>

#include "oracle/frame.h"

namespace wtcheck::oracle {

// The inputs are floats and exact differences of floats, multiples of 2^-149 below 2^130
// in magnitude: no product underflows or overflows.
std::pair<double, double> t_enclosure(const Ray& ray, const Triangle& tri) {
  constexpr double u = 0x1p-53;
  double a[3], e1[3], e2[3];
  for (int k = 0; k < 3; ++k) {
    a[k] = double(tri[0][k]) - double(ray.org[k]);
    e1[k] = double(tri[1][k]) - double(tri[0][k]);
    e2[k] = double(tri[2][k]) - double(tri[0][k]);
  }
  // n = e1 x e2, each component within (2u + u^2) N_k of its computed value.
  double n[3], N[3];
  for (int i = 0; i < 3; ++i) {
    const int j = (i + 1) % 3, k = (i + 2) % 3;
    const double p = e1[j] * e2[k], q = e1[k] * e2[j];
    n[i] = p - q;
    N[i] = std::fabs(p) + std::fabs(q);
  }
  // A dot product with n errs by less than 6u sum |x_k| N_k (gamma(3) for the sum, the
  // error of n); 2u of the value is added as a margin, and 2^-48 for the bound's rounding.
  auto dot = [&](const double* x, double& value, double& err) {
    value = x[0] * n[0] + x[1] * n[1] + x[2] * n[2];
    err = (6 * u * (std::fabs(x[0]) * N[0] + std::fabs(x[1]) * N[1] + std::fabs(x[2]) * N[2]) +
           2 * u * std::fabs(value)) * (1 + 0x1p-48);
  };
  const double d[3] = {ray.dir[0], ray.dir[1], ray.dir[2]};
  double an, ea, dn, ed;
  dot(a, an, ea);
  dot(d, dn, ed);
  const double ra = ea / std::fabs(an), rd = ed / std::fabs(dn);
  if (!(an != 0.0 && rd <= 0.5 && ra <= 0.5)) return {-1.0, 1.0};
  // t = (an / dn) (1 + alpha) / (1 + beta), |alpha| <= ra, |beta| <= rd <= 1/2: within
  // (ra + rd) / (1 - rd) <= 2 (ra + rd) of the quotient, which rounds by u; the rest of
  // the 6u covers the rounding of ra, rd, the radius and the two ends.
  const double t = an / dn;
  const double w = ((2 * (ra + rd) + 6 * u) * std::fabs(t)) * (1 + 0x1p-48);
  return {t - w, t + w};
}

std::pair<double, double> vertex_t_enclosure(const Ray& ray, const Triangle& tri, int vertex) {
  const float ad[3] = {std::fabs(ray.dir[0]), std::fabs(ray.dir[1]), std::fabs(ray.dir[2])};
  const int k = ad[0] >= ad[1] && ad[0] >= ad[2] ? 0 : ad[1] >= ad[2] ? 1 : 2;
  // The quotient is the exact t rounded once, within half an ulp of it; |t| 2^-52 is at
  // least an ulp and exact (t is 0 or above 2^-300 in magnitude), and t -/+ it round to
  // no nearer than an ulp away.
  const double t = (double(tri[vertex][k]) - double(ray.org[k])) / double(ray.dir[k]);
  const double w = std::fabs(t) * 0x1p-52;
  return {t - w, t + w};
}

}  // namespace wtcheck::oracle
