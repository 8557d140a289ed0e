/* The two-sided watertight ray/triangle test of Woop, Benthin and Wald, "Watertight
 * Ray/Triangle Intersection" (JCGT 2013), Section 3 and Appendix A, in plain C: shared by
 * the example kernel plugin and the example brute-force tracer. */
#ifndef EXAMPLE_WATERTIGHT_KERNEL_H
#define EXAMPLE_WATERTIGHT_KERNEL_H

#include <math.h>

#include "wtcheck/plugin.h"

static inline int watertight_intersect(const wtcheck_ray *ray, const float a[3], const float b[3], const float c[3],
                     wtcheck_hit *hit) {
  const float *d = ray->dir;
  /* The dimension where the direction is largest becomes z; x and y are swapped when it
   * points backwards, to keep the winding. */
  int kz = 0;
  if (fabsf(d[1]) > fabsf(d[kz])) kz = 1;
  if (fabsf(d[2]) > fabsf(d[kz])) kz = 2;
  int kx = kz == 2 ? 0 : kz + 1;
  int ky = kx == 2 ? 0 : kx + 1;
  if (d[kz] < 0.0f) {
    const int k = kx;
    kx = ky;
    ky = k;
  }
  /* Shear constants. */
  const float Sx = d[kx] / d[kz], Sy = d[ky] / d[kz], Sz = 1.0f / d[kz];
  /* Vertices relative to the ray origin, sheared and scaled. */
  float A[3], B[3], C[3];
  for (int i = 0; i < 3; ++i) {
    A[i] = a[i] - ray->org[i];
    B[i] = b[i] - ray->org[i];
    C[i] = c[i] - ray->org[i];
  }
  const float Ax = A[kx] - Sx * A[kz], Ay = A[ky] - Sy * A[kz];
  const float Bx = B[kx] - Sx * B[kz], By = B[ky] - Sy * B[kz];
  const float Cx = C[kx] - Sx * C[kz], Cy = C[ky] - Sy * C[kz];
  /* 2D edge functions; an exact zero is decided again in double, where products are exact. */
  float U = Cx * By - Cy * Bx, V = Ax * Cy - Ay * Cx, W = Bx * Ay - By * Ax;
  if (U == 0.0f || V == 0.0f || W == 0.0f) {
    U = (float)((double)Cx * (double)By - (double)Cy * (double)Bx);
    V = (float)((double)Ax * (double)Cy - (double)Ay * (double)Cx);
    W = (float)((double)Bx * (double)Ay - (double)By * (double)Ax);
  }
  /* Both sides: a hit when all three have one sign (zero counts as inside). */
  if ((U < 0.0f || V < 0.0f || W < 0.0f) && (U > 0.0f || V > 0.0f || W > 0.0f)) return 0;
  const float det = U + V + W;
  if (det == 0.0f) return 0;
  /* Scaled hit distance, tested on (tnear, tfar) without a division. */
  const float T = U * (Sz * A[kz]) + V * (Sz * B[kz]) + W * (Sz * C[kz]);
  const float sT = det < 0.0f ? -T : T, sdet = det < 0.0f ? -det : det;
  if (sT <= ray->tnear * sdet || sT >= ray->tfar * sdet) return 0;
  const float rcp = 1.0f / det;
  hit->t = T * rcp;
  hit->u = V * rcp;
  hit->v = W * rcp;
  return 1;
}

#endif /* EXAMPLE_WATERTIGHT_KERNEL_H */
