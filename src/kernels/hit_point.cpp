#include "kernels/hit_point.h"

#include <cmath>

#include "kernels/moller_trumbore.h"
#include "kernels/watertight.h"

namespace wtcheck {
namespace {

constexpr double kEps = 0x1p-24;     // unit roundoff of float
constexpr double kU = 0x1p-53;       // unit roundoff of double
constexpr double kEta = 0x1p-150;    // the absolute error of a float product or quotient that underflows
constexpr double kGrow = 1 + 0x1p-40;  // absorbs the double rounding of the bound's own arithmetic

constexpr double gamma(int n, double u = kEps) { return n * u / (1 - n * u); }

// The box around p = fl(o + fl(t d)) from a bound `dt` on |t - t*|: p_k is within
// g1 (|fl(t d_k)| + |p_k|) of o_k + t d_k, which is within dt |d_k| of p*_k.
std::optional<Vec3d> box_from_t_error(const Ray& ray, float t, double dt) {
  const Vec3f p = ray_hit_point(ray, t);
  Vec3d delta;
  for (int k = 0; k < 3; ++k) {
    const float m = t * ray.dir[k];
    delta[k] = (gamma(1) * (std::fabs(double(m)) + std::fabs(double(p[k]))) + 2 * kEta + dt * std::fabs(double(ray.dir[k]))) * kGrow;
    if (!std::isfinite(delta[k])) return std::nullopt;
  }
  return delta;
}

// |t - t*| for a t the kernel computed as num / den, rounded with relative error at most
// `gt` (and `eta` when tiny), where |num - num*| <= e_num, |den - den*| <= e_den and
// |den*| >= den_lo > 0: t is within gt tau + eta of num / den (tau >= |num / den|), which is
// within (tau e_den + e_num) / den_lo of num* / den*. nullopt when den_lo is not positive or
// an error is not finite (no claim for the hit).
std::optional<double> quotient_error(float t, double gt, double eta, double e_num, double e_den, double den_lo) {
  if (!(den_lo > 0) || !std::isfinite(e_num) || !std::isfinite(e_den)) return std::nullopt;
  const double tau = (std::fabs(double(t)) + kEta) / (1 - gt);
  return gt * tau + kEta + eta + (tau * e_den + e_num) / den_lo;
}

// Unit roundoff and underflow error of the kernel's arithmetic type.
template <class Real>
struct Arith;
template <>
struct Arith<float> {
  static constexpr double u = kEps, eta = kEta;
};
template <>
struct Arith<double> {
  // Half an ulp of the smallest subnormal, 2^-1075, is not a double: its upper neighbour.
  static constexpr double u = kU, eta = 0x1p-1074;
};

}  // namespace

template <class Real>
std::optional<Vec3d> moller_trumbore_hit_point_bound(const Ray& ray, const Triangle& tri, float t) {
  if (!std::isfinite(t)) return std::nullopt;
  constexpr double u = Arith<Real>::u, eta = Arith<Real>::eta;
  const auto g = [](int n) { return gamma(n, u); };
  using V = Vec3<Real>;
  // The kernel's own values, by the same operations in Real.
  const V v0(tri[0]), dir(ray.dir);
  const V e1 = V(tri[1]) - v0, e2 = V(tri[2]) - v0, s = V(ray.org) - v0;
  const V p = cross(dir, e2), q = cross(s, e1);
  const Real det = dot(e1, p);
  // Each difference is within g1 of its own magnitude of the exact one; each cross-product
  // component within g4 of the magnitudes of its two products (rounding and the operands'
  // errors), each dot product within g3 of its terms plus its operands' errors.
  const auto a = [](Real x) { return std::fabs(double(x)); };
  double eP[3], eQ[3], e_det = 12 * eta, e_T = 12 * eta, terms_det = 0, terms_T = 0;
  for (int k = 0; k < 3; ++k) {
    const int i = (k + 1) % 3, j = (k + 2) % 3;
    eP[k] = g(3) * (a(dir[i]) * a(e2[j]) + a(dir[j]) * a(e2[i])) + 3 * eta;  // d is exact: only e2 errs
    eQ[k] = g(4) * (a(s[i]) * a(e1[j]) + a(s[j]) * a(e1[i])) + 3 * eta;
    const double Pbar = a(p[k]) + eP[k], Qbar = a(q[k]) + eQ[k];
    terms_det += a(e1[k]) * a(p[k]);
    terms_T += a(e2[k]) * a(q[k]);
    e_det += a(e1[k]) * (eP[k] + g(1) * Pbar);
    e_T += a(e2[k]) * (eQ[k] + g(1) * Qbar);
  }
  e_det += g(3) * terms_det;
  e_T += g(3) * terms_T;
  // t = fl(T fl(1 / det)) in Real, then rounded to float.
  const double gt = g(2) + (sizeof(Real) > sizeof(float) ? kEps * (1 + g(2)) : 0.0);
  const std::optional<double> dt = quotient_error(t, gt, eta, e_T, e_det, a(det) - e_det);
  return dt ? box_from_t_error(ray, t, *dt) : std::nullopt;
}
template std::optional<Vec3d> moller_trumbore_hit_point_bound<float>(const Ray&, const Triangle&, float);

template <class Real>
std::optional<Vec3d> plucker_hit_point_bound(const Ray& ray, const Triangle& tri, float t) {
  if (!std::isfinite(t)) return std::nullopt;
  constexpr double u = Arith<Real>::u, eta = Arith<Real>::eta;
  const auto g = [](int n) { return gamma(n, u); };
  using V = Vec3<Real>;
  // The kernel's own values: n = (b - a) x (c - a), t = (n . (a - o)) / (n . d).
  const V a0(tri[0]), dir(ray.dir);
  const V e1 = V(tri[1]) - a0, e2 = V(tri[2]) - a0, w = a0 - V(ray.org);
  const V n = cross(e1, e2);
  const Real den = dot(n, dir);
  const auto m = [](Real x) { return std::fabs(double(x)); };
  double e_num = 12 * eta, e_den = 12 * eta, terms_num = 0, terms_den = 0;
  for (int k = 0; k < 3; ++k) {
    const int i = (k + 1) % 3, j = (k + 2) % 3;
    // Both edges err by g1: a component of n is within g4 of its two products.
    const double eN = g(4) * (m(e1[i]) * m(e2[j]) + m(e1[j]) * m(e2[i])) + 3 * eta;
    terms_num += m(n[k]) * m(w[k]);
    terms_den += m(n[k]) * m(dir[k]);
    e_num += g(1) * m(n[k]) * m(w[k]) + (1 + g(1)) * m(w[k]) * eN;  // w errs by g1, n by eN
    e_den += m(dir[k]) * eN;                                          // d is exact
  }
  e_num += g(3) * terms_num;
  e_den += g(3) * terms_den;
  // t = fl(num / den) in Real, then rounded to float.
  const double gt = g(1) + (sizeof(Real) > sizeof(float) ? kEps * (1 + g(1)) : 0.0);
  const std::optional<double> dt = quotient_error(t, gt, eta, e_num, e_den, m(den) - e_den);
  return dt ? box_from_t_error(ray, t, *dt) : std::nullopt;
}
template std::optional<Vec3d> plucker_hit_point_bound<float>(const Ray&, const Triangle&, float);
template std::optional<Vec3d> moller_trumbore_hit_point_bound<double>(const Ray&, const Triangle&, float);

std::optional<Vec3d> watertight_hit_point_bound(const Ray& ray, const Triangle& tri, float t) {
  if (!std::isfinite(t)) return std::nullopt;
  // The kernel's own float values: the same operations under the same flags.
  const WatertightRay<float> r = watertight_prepare<float>(ray);
  if (!std::isfinite(r.Sx) || !std::isfinite(r.Sy) || !std::isfinite(r.Sz)) return std::nullopt;
  KernelStats unused;
  const WatertightEdges<float> e = watertight_edges<float, false>(r, tri, unused);
  const Vec3f* rel[3] = {&e.Ak, &e.Bk, &e.Ck};  // components in the order kx, ky, kz
  const double x[3] = {e.Ax, e.Bx, e.Cx}, y[3] = {e.Ay, e.By, e.Cy};
  // Errors of the sheared coordinates against the exact shear of the exact differences:
  // x = fl(A_x - fl(Sx A_z)) is within g1 |A_x| + g4 |fl(Sx A_z)| + g1 |x| (plus the
  // underflow of Sx and of the product) of (a_x - Sx* a_z); z = fl(Sz A_z) within g4 |z|.
  double ex[3], ey[3], ez[3], zbar[3];
  for (int i = 0; i < 3; ++i) {
    const float Az = (*rel[i])[2];
    const double tiny = 4 * kEta * (1 + std::fabs(double(Az)));
    const float Px = r.Sx * Az, Py = r.Sy * Az, z = r.Sz * Az;
    if (!std::isfinite(z) || !std::isfinite(x[i]) || !std::isfinite(y[i])) return std::nullopt;
    ex[i] = gamma(1) * std::fabs((*rel[i])[0]) + gamma(4) * std::fabs(Px) + gamma(1) * std::fabs(x[i]) + tiny;
    ey[i] = gamma(1) * std::fabs((*rel[i])[1]) + gamma(4) * std::fabs(Py) + gamma(1) * std::fabs(y[i]) + tiny;
    ez[i] = gamma(4) * std::fabs(z) + tiny;
    zbar[i] = std::fabs(z) * (1 + gamma(8)) + tiny;  // bounds |z*| and the kernel's z in float or double
  }
  // Edge functions e_k = x_a y_b - y_a x_b, (a, b) = (k + 2, k + 1): the kernel's value is
  // within r (its rounding, in float or after a fallback) of the exact value on the float
  // coordinates, which is within p (the coordinates' errors) of the exact edge function.
  double Ubar[3], eU[3], sum_products = 0, sum_pert = 0, det_d = 0;
  for (int k = 0; k < 3; ++k) {
    const int a = (k + 2) % 3, b = (k + 1) % 3;
    const double p1 = x[a] * y[b], p2 = y[a] * x[b];  // exact in double
    const double rnd = gamma(2) * (std::fabs(p1) + std::fabs(p2)) + 3 * kEta;
    const double pert = std::fabs(x[a]) * ey[b] + (std::fabs(y[b]) + ey[b]) * ex[a] + std::fabs(y[a]) * ex[b] +
                        (std::fabs(x[b]) + ex[b]) * ey[a];
    const double Ud = p1 - p2;
    Ubar[k] = std::fabs(Ud) * (1 + 2 * kU) + rnd;
    eU[k] = rnd + pert;
    sum_pert += pert;
    sum_products += std::fabs(p1) + std::fabs(p2);
    det_d += Ud;
  }
  // |det*| from below: the double sum's rounding and the coordinates' errors removed.
  const double det_lo = std::fabs(det_d) - 4 * kU * sum_products - sum_pert;
  // The kernel's det and T against the exact det* and T*.
  const double e_det = eU[0] + eU[1] + eU[2] + gamma(2) * (Ubar[0] + Ubar[1] + Ubar[2]);
  double e_T = 3 * 4 * kEta;
  for (int k = 0; k < 3; ++k) e_T += gamma(3) * Ubar[k] * zbar[k] + Ubar[k] * ez[k] + zbar[k] * eU[k];
  // t = fl(T fl(1 / det)) (or the wide fallback's double quotient rounded to float): two
  // roundings of T / det.
  const std::optional<double> dt = quotient_error(t, gamma(2), 0.0, e_T, e_det, det_lo);
  return dt ? box_from_t_error(ray, t, *dt) : std::nullopt;
}

}  // namespace wtcheck
