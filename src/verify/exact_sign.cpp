#include "verify/exact_sign.h"

#include <bit>
#include <cstdint>

namespace wtcheck {
namespace {

struct Exact {
  int sign = 0;             // -1, 0, +1
  std::uint64_t mag = 0;    // |value| = mag * 2^exp, mag < 2^48
  int exp = 0;
};

// f = sign * m * 2^e with an integer significand m < 2^24.
bool decompose(float f, int& sign, std::uint32_t& m, int& e) {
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

bool product(float a, float b, Exact& p) {
  int sa, sb, ea, eb;
  std::uint32_t ma, mb;
  if (!decompose(a, sa, ma, ea) || !decompose(b, sb, mb, eb)) return false;
  p.sign = sa * sb;
  p.mag = std::uint64_t(ma) * mb;
  p.exp = ea + eb;
  return true;
}

int bit_length(std::uint64_t x) { return 64 - std::countl_zero(x); }

// Compares x * 2^ex with y * 2^ey for nonzero x, y < 2^48.
int compare_magnitudes(std::uint64_t x, int ex, std::uint64_t y, int ey) {
  const int lx = bit_length(x) + ex, ly = bit_length(y) + ey;
  if (lx != ly) return lx < ly ? -1 : 1;
  // Same leading bit position: the exponents differ by less than 48, so aligning fits
  // in 96 bits.
  unsigned __int128 X = x, Y = y;
  if (ex > ey) X <<= (ex - ey);
  if (ey > ex) Y <<= (ey - ex);
  return X < Y ? -1 : X > Y ? 1 : 0;
}

}  // namespace

std::optional<int> exact_sign_of_difference_of_products(float a, float b, float c, float d) {
  Exact p, q;
  if (!product(a, b, p) || !product(c, d, q)) return std::nullopt;
  if (p.sign == 0) return -q.sign;
  if (q.sign == 0) return p.sign;
  if (p.sign != q.sign) return p.sign;
  return p.sign * compare_magnitudes(p.mag, p.exp, q.mag, q.exp);
}

}  // namespace wtcheck
