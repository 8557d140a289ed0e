#include "verify/exact_shear.h"

#include <gmp.h>

#include <cmath>
#include <initializer_list>

namespace wtcheck {
namespace {

// Thread-local GMP integers, initialised once per thread.
struct Scratch {
  mpz_t x, px, z, pz, dx, dz, c, xp, zp, n, t, bound, lim;
  Scratch() {
    for (mpz_ptr p : {x, px, z, pz, dx, dz, c, xp, zp, n, t, bound, lim}) mpz_init2(p, 640);
  }
  ~Scratch() {
    for (mpz_ptr p : {x, px, z, pz, dx, dz, c, xp, zp, n, t, bound, lim}) mpz_clear(p);
  }
};
Scratch& scratch() {
  thread_local Scratch s;
  return s;
}

// f 2^149, an integer for every finite float (exact in double: at most 2^277).
void scaled(mpz_t out, float f) { mpz_set_d(out, std::ldexp(double(f), 149)); }

// 0 < |v| < 2^23 |scale| (v and scale integers): a nonzero value below 2^-126.
bool tiny(const mpz_t v, const mpz_t scale, mpz_t tmp) {
  if (mpz_sgn(v) == 0) return false;
  mpz_mul_2exp(tmp, scale, 23);
  mpz_abs(tmp, tmp);
  return mpz_cmpabs(v, tmp) < 0;
}

}  // namespace

ShearCheck check_shear_coordinate(float computed, float x, float px, float z, float pz, float dx, float dz) {
  Scratch& s = scratch();
  scaled(s.x, x), scaled(s.px, px), scaled(s.z, z), scaled(s.pz, pz), scaled(s.dx, dx), scaled(s.dz, dz);
  scaled(s.c, computed);
  mpz_sub(s.xp, s.x, s.px);
  mpz_sub(s.zp, s.z, s.pz);
  // N = C DZ - XP DZ + DX ZP: (x' - exact) Dz, scaled by 2^298.
  mpz_sub(s.n, s.c, s.xp);
  mpz_mul(s.n, s.n, s.dz);
  mpz_mul(s.t, s.dx, s.zp);
  mpz_add(s.n, s.n, s.t);
  mpz_abs(s.n, s.n);
  mpz_mul_2exp(s.n, s.n, 24);
  // 5 (|XP| + |ZP|) |DZ|: the bound times |Dz| 2^24, at the same scale.
  mpz_abs(s.bound, s.xp);
  mpz_abs(s.t, s.zp);
  mpz_add(s.bound, s.bound, s.t);
  mpz_mul(s.bound, s.bound, s.dz);
  mpz_abs(s.bound, s.bound);
  mpz_mul_ui(s.bound, s.bound, 5);
  ShearCheck r;
  r.violated = mpz_cmp(s.n, s.bound) > 0;
  r.ratio = mpz_sgn(s.bound) == 0 ? (mpz_sgn(s.n) == 0 ? 0.0 : INFINITY) : mpz_get_d(s.n) / mpz_get_d(s.bound);
  // Underflow: x - Px, z - Pz and x' are compared with 2^-126 directly (scale 1); the
  // product (Dx/Dz)(z - Pz) and the exact value carry the factor Dz.
  mpz_set_ui(s.lim, 1);
  mpz_mul(s.t, s.dx, s.zp);  // the product times Dz
  bool under = tiny(s.xp, s.lim, s.bound) || tiny(s.zp, s.lim, s.bound) || tiny(s.c, s.lim, s.bound) ||
               tiny(s.t, s.dz, s.bound);
  mpz_mul(s.n, s.xp, s.dz);
  mpz_sub(s.n, s.n, s.t);  // the exact value times Dz
  under = under || tiny(s.n, s.dz, s.bound);
  r.underflow = under;
  return r;
}

bool float_product_exact_in_double(float a, float b) {
  const double p = std::ldexp(double(a) * double(b), 298);  // at most 2^554: no overflow
  if (p != std::floor(p)) return false;  // not an integer times 2^-298: rounded
  Scratch& s = scratch();
  scaled(s.x, a);
  scaled(s.z, b);
  mpz_mul(s.t, s.x, s.z);
  mpz_set_d(s.n, p);
  return mpz_cmp(s.t, s.n) == 0;
}

}  // namespace wtcheck
