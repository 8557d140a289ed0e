// Exact sign of a*b - c*d for floats a, b, c, d, in integer arithmetic: each product of
// two 24-bit significands is a 48-bit integer times a power of two, and two such values
// are compared exactly after aligning them. No floating-point operation is involved, so
// this is independent of the double fallback whose exactness it checks.
#pragma once

#include <bit>
#include <cstdint>
#include <optional>

namespace wtcheck {

// (Inline: the campaign's sign checks call it three times per pair and kernel.)
namespace exact_sign_detail {

struct Exact {
  int sign = 0;             // -1, 0, +1
  std::uint64_t mag = 0;    // |value| = mag * 2^exp, mag < 2^48
  int exp = 0;
};

inline int bit_length(std::uint64_t x) { return 64 - std::countl_zero(x); }

// Compares x * 2^ex with y * 2^ey for nonzero x, y < 2^48.
inline int compare_magnitudes(std::uint64_t x, int ex, std::uint64_t y, int ey) {
  const int lx = bit_length(x) + ex, ly = bit_length(y) + ey;
  if (lx != ly) return lx < ly ? -1 : 1;
  // Same leading bit position: the exponents differ by less than 48, so aligning fits
  // in 96 bits.
  unsigned __int128 X = x, Y = y;
  if (ex > ey) X <<= (ex - ey);
  if (ey > ex) Y <<= (ey - ex);
  return X < Y ? -1 : X > Y ? 1 : 0;
}

}  // namespace exact_sign_detail

// A finite float as sign * m * 2^e with an integer significand m < 2^24 (sign 0 for a
// zero); decomposed once, it serves every product it occurs in.
struct FloatParts {
  int sign = 0;
  std::uint32_t m = 0;
  int e = 0;
  bool finite = false;  // false for an infinity or a NaN (the other fields then mean nothing)
};

inline FloatParts decompose(float f) {
  const std::uint32_t bits = std::bit_cast<std::uint32_t>(f);
  const std::uint32_t biased = (bits >> 23) & 0xffu;
  FloatParts p;
  p.finite = biased != 0xffu;
  // A normal float's implicit bit; a subnormal or zero has the exponent of biased 1.
  p.m = (bits & 0x7fffffu) | (std::uint32_t(biased != 0) << 23);
  p.e = int(biased + (biased == 0)) - 150;
  p.sign = p.m == 0 ? 0 : (bits >> 31) ? -1 : 1;
  return p;
}

// -1, 0 or +1 for a*b - c*d; nullopt when an input is infinite or NaN.
inline std::optional<int> exact_sign_of_difference_of_products(const FloatParts& a, const FloatParts& b,
                                                               const FloatParts& c, const FloatParts& d) {
  using namespace exact_sign_detail;
  if (!(a.finite && b.finite && c.finite && d.finite)) return std::nullopt;
  const int ps = a.sign * b.sign, qs = c.sign * d.sign;
  if (ps == 0) return -qs;
  if (qs == 0 || ps != qs) return ps;
  return ps * compare_magnitudes(std::uint64_t(a.m) * b.m, a.e + b.e, std::uint64_t(c.m) * d.m, c.e + d.e);
}

inline std::optional<int> exact_sign_of_difference_of_products(float a, float b, float c, float d) {
  return exact_sign_of_difference_of_products(decompose(a), decompose(b), decompose(c), decompose(d));
}

}  // namespace wtcheck
