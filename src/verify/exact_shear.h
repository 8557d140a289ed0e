// Section 3.3's shear bound on one coordinate, decided exactly in integer arithmetic:
// every finite float is an integer times 2^-149, so with X = x 2^149 (and so on) the
// exact sheared coordinate (x - Px) - (Dx/Dz)(z - Pz) and the kernel's x' compare as
//   |x' - exact| <= 5 2^-24 (|x - Px| + |z - Pz|)
//   <=>  2^24 |C DZ - XP DZ + DX ZP| <= 5 (|XP| + |ZP|) |DZ|     (XP = X - PX, ...)
// in GMP integers (no rational canonicalisation, no allocation after the first call on a
// thread). The product check is the same idea: a double product of two floats is exact
// when it is an integer times 2^-298 equal to the integer product.
#pragma once

namespace wtcheck {

struct ShearCheck {
  bool violated = false;   // the error exceeds the bound (or the bound is 0 and the error is not)
  bool underflow = false;  // x - Px, z - Pz, the product, x' or the exact value is subnormal (nonzero, below 2^-126)
  double ratio = 0.0;      // error over bound, rounded (0 when both are 0, inf when only the bound is)
};

// `computed` is the kernel's x'; x, px, z, pz, dx, dz finite floats with dz != 0.
ShearCheck check_shear_coordinate(float computed, float x, float px, float z, float pz, float dx, float dz);

// Whether double(a) * double(b) is the exact product of the finite floats a and b.
bool float_product_exact_in_double(float a, float b);

}  // namespace wtcheck
