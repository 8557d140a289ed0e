// Bit-level helpers for floats: ordered integer distance (ulps).
#pragma once

#include <bit>
#include <cstdint>
#include <cstdlib>

namespace wtcheck {

// Maps a float to an integer that is monotone in the float's value, so that
// the difference of two images is the number of floats between them.
inline std::int64_t float_order(float f) {
  const std::int32_t i = std::bit_cast<std::int32_t>(f);
  return i >= 0 ? std::int64_t(i) : -std::int64_t(i & 0x7fffffff);
}

// Number of representable floats between a and b (0 when equal, +0 == -0).
inline std::uint64_t ulps_between(float a, float b) {
  return std::uint64_t(std::llabs(float_order(a) - float_order(b)));
}

}  // namespace wtcheck
