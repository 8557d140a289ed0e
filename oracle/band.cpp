#include "oracle/band.h"

#include <cmath>

#include "geometry/shear_axes.h"

namespace wtcheck::oracle {
namespace {

// An upper bound on |x1 y1| + |x2 y2| over the boxes: the magnitude of the two products
// of an edge function, which its float evaluation errs relative to.
[[gnu::always_inline]] inline double magnitude(const Enc& x1, const Enc& y1, const Enc& x2, const Enc& y2) {
  return ((std::fabs(x1.m) + x1.r) * (std::fabs(y1.m) + y1.r) + (std::fabs(x2.m) + x2.r) * (std::fabs(y2.m) + y2.r)) *
         kGrow;
}

}  // namespace

Band compute_band(const Ray& ray, const Triangle& tri, bool premise) {
  const ShearAxes ax = shear_axes(ray.dir);
  const BandRay s = band_ray(ray, ax);
  BandVertex v[3];
  for (int i = 0; i < 3; ++i) v[i] = band_vertex(ray, ax, s, tri[i]);
  const BandVertex* const pv[3] = {&v[0], &v[1], &v[2]};
  return compute_band(ray, pv, premise);
}

Band compute_band(const Ray& ray, const BandVertex* const v[3], bool premise) {
  // U, V, W on the perturbed boxes (edges opposite vertices 0, 1, 2).
  const Enc e[3] = {band_edge(*v[2], *v[1]), band_edge(*v[0], *v[2]), band_edge(*v[1], *v[0])};
  return compute_band(ray, v, e, premise);
}

Band compute_band(const Ray& ray, const BandVertex* const v[3], const Enc e[3], bool premise) {
  const Enc x[3] = {v[0]->x, v[1]->x, v[2]->x};
  const Enc y[3] = {v[0]->y, v[1]->y, v[2]->y};
  const Enc z[3] = {v[0]->z, v[1]->z, v[2]->z};
  Band b;
  for (int k = 0; k < 3; ++k) {
    b.robust[k] = sign(e[k]);
    b.zero_count += b.robust[k] == 0;
  }
  const Enc det = band_det(e);
  b.det_sign = sign(det);
  // With two robustly opposite edge signs no perturbation is hit: the depth is moot.
  const bool opposite = (b.robust[0] > 0 || b.robust[1] > 0 || b.robust[2] > 0) &&
                        (b.robust[0] < 0 || b.robust[1] < 0 || b.robust[2] < 0);
  if (b.det_sign == 0 || opposite) return b;
  // The magnitude M_k of each edge function's two products.
  const double m[3] = {magnitude(x[2], y[1], y[2], x[1]), magnitude(x[0], y[2], y[0], x[2]),
                       magnitude(x[1], y[0], y[1], x[0])};
  // Enclosure of T - bound det = sum_k U_k (z'_k - bound) over the perturbed vertices.
  // Inside the paper's premise (no underflow, no overflow) it is widened by the kernel's
  // float evaluation error of its depth test: each float U carries at most 2 eps M_k, and
  // T and bound * det add at most 3 eps of their terms (docs/band.md). Outside the premise
  // that analysis does not hold and nothing is added: the band is the perturbation alone.
  // The midpoint sum has at most 4u of its terms' magnitudes as error.
  const double eval = premise ? 8 * kEps : 0.0;
  auto depth = [&](double bound) {
    double n = 0.0, spread = 0.0, terms = 0.0, err_mag = 0.0;
    for (int k = 0; k < 3; ++k) {
      const double dzk = z[k].m - bound;
      const double rzk = z[k].r + kU * std::fabs(dzk);
      const double adz = std::fabs(dzk);
      n += e[k].m * dzk;
      spread += std::fabs(e[k].m) * rzk + adz * e[k].r + e[k].r * rzk;
      terms += std::fabs(e[k].m) * adz;
      err_mag += m[k] * (adz + rzk + std::fabs(bound));
    }
    return Enc{n, (spread + 4 * kU * terms + eval * err_mag) * kGrow};
  };
  // +1: t > bound robustly, -1: t < bound robustly, 0: undecided.
  auto side = [&](double bound) { return sign(depth(bound)) * b.det_sign; };
  // T - 0 det, which both the t enclosure and a range starting at 0 need.
  const Enc T = depth(0.0);
  // The kernel's t = fl(fl(T) * fl(1 / fl(det))): T within depth(0); det within the
  // perturbed range plus, inside the premise, 2 eps M_k per float edge value and 2 eps for
  // its two additions; the reciprocal and the product add (1 + eps)^2 < 1 + 3 eps and,
  // where t itself is subnormal, half an ulp of 2^-149 each.
  {
    double err_det = 0.0;
    if (premise)
      for (int k = 0; k < 3; ++k) err_det += 2 * kEps * m[k] + 2 * kEps * std::fabs(e[k].m) + 2 * kEps * e[k].r;
    const Enc dk{det.m, (det.r + err_det) * kGrow};
    if (sign(dk) != 0) {
      const double tl = T.m - T.r, th = T.m + T.r, dl = dk.m - dk.r, dh = dk.m + dk.r;
      // The least and the greatest of the four corner quotients, picked by the signs (the
      // determinant's is fixed): a rounded quotient is monotonic in each operand, so the
      // picked ones are the least and the greatest of the four computed.
      const bool dpos = dl > 0;
      const double lo = dpos ? tl / (tl >= 0 ? dh : dl) : th / (th >= 0 ? dh : dl);
      const double hi = dpos ? th / (th >= 0 ? dl : dh) : tl / (tl >= 0 ? dl : dh);
      // Outward: the quotients above round by at most u, the kernel's final steps by 3 eps.
      const double widen = 3 * kEps + 4 * kU;
      b.t_lo = lo - widen * std::fabs(lo) - kEta;
      b.t_hi = hi + widen * std::fabs(hi) + kEta;
      b.t_bounded = std::isfinite(b.t_lo) && std::isfinite(b.t_hi);
    }
  }
  const int near_side = ray.tnear == 0.0f ? sign(T) * b.det_sign : side(ray.tnear);
  const int far_side = std::isfinite(ray.tfar) ? side(ray.tfar) : -1;
  if (near_side > 0 && far_side < 0)
    b.range = RangeState::inside;
  else if (near_side < 0 || far_side > 0)
    b.range = RangeState::outside;
  return b;
}

}  // namespace wtcheck::oracle
