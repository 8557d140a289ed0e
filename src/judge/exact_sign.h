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

// f = sign * m * 2^e with an integer significand m < 2^24.
inline bool decompose(float f, int& sign, std::uint32_t& m, int& e) {
  const std::uint32_t bits = std::bit_cast<std::uint32_t>(f);
  const int biased = int((bits >> 23) & 0xffu);
  if (biased == 0xff) return false;
  sign = (bits >> 31) ? -1 : 1;
  m = bits & 0x7fffffu;
  if (biased == 0) {
    e = -149;  // subnormal or zero
  } else {
    m |= 0x800000u;
    e = biased - 150;
  }
  if (m == 0) sign = 0;
  return true;
}

inline bool product(float a, float b, Exact& p) {
  int sa, sb, ea, eb;
  std::uint32_t ma, mb;
  if (!decompose(a, sa, ma, ea) || !decompose(b, sb, mb, eb)) return false;
  p.sign = sa * sb;
  p.mag = std::uint64_t(ma) * mb;
  p.exp = ea + eb;
  return true;
}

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

// -1, 0 or +1; nullopt when an input is infinite or NaN.
inline std::optional<int> exact_sign_of_difference_of_products(float a, float b, float c, float d) {
  using namespace exact_sign_detail;
  Exact p, q;
  if (!product(a, b, p) || !product(c, d, q)) return std::nullopt;
  if (p.sign == 0) return -q.sign;
  if (q.sign == 0) return p.sign;
  if (p.sign != q.sign) return p.sign;
  return p.sign * compare_magnitudes(p.mag, p.exp, q.mag, q.exp);
}

}  // namespace wtcheck
