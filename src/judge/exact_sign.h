// Exact sign of a*b - c*d for floats a, b, c, d, in integer arithmetic: each product of
// two 24-bit significands is a 48-bit integer times a power of two, and two such values
// are compared exactly through keys that order them. No floating-point operation is
// involved, so this is independent of the double fallback whose exactness it checks.
#pragma once

#include <bit>
#include <cstdint>
#include <optional>

namespace wtcheck {

// (Inline: the campaign's sign checks call it three times per pair and kernel.)
namespace exact_sign_detail {

// A key that orders the magnitudes of exact products, mag * 2^exp with mag < 2^48, as
// integers: the position of the leading bit (offset to be positive), then the
// significand shifted to 48 bits, which is exact. Zero for a zero product. Products of two
// finite floats have leading bits in [-297, 256], so a key is below 2^58.
inline std::int64_t magnitude_key(std::uint64_t mag, int exp) {
  const int length = 64 - std::countl_zero(mag);
  const std::uint64_t key = (std::uint64_t(length + exp + 512) << 48) | (mag << (48 - length));
  return mag == 0 ? 0 : std::int64_t(key);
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
  // The signed keys order the products as the products themselves: the difference of the
  // keys has the sign of a*b - c*d (no branch on the data, whose signs are random).
  const std::int64_t p = a.sign * b.sign * magnitude_key(std::uint64_t(a.m) * b.m, a.e + b.e);
  const std::int64_t q = c.sign * d.sign * magnitude_key(std::uint64_t(c.m) * d.m, c.e + d.e);
  return int(p > q) - int(p < q);
}

inline std::optional<int> exact_sign_of_difference_of_products(float a, float b, float c, float d) {
  return exact_sign_of_difference_of_products(decompose(a), decompose(b), decompose(c), decompose(d));
}

}  // namespace wtcheck
