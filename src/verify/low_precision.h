// Reduced-precision binary floating point for the bounded exhaustive check:
// Boost.Multiprecision cpp_bin_float with P significand bits (round to nearest,
// ties to even; no subnormals), and the hooks the watertight kernel needs to be
// instantiated with it. Include this header before anything that instantiates
// watertight_prepare / watertight_intersect with these types, so that the
// WiderThan<> specialisation below is the one the kernel sees.
#pragma once

#include <cstdint>

#include <boost/multiprecision/cpp_bin_float.hpp>

#include "geometry/shear_axes.h"
#include "geometry/vec3.h"
#include "kernels/watertight.h"

namespace wtcheck {

// P significand bits (the leading bit included, like float's 24), float's exponent
// range [-126, 127] in a 16-bit exponent, expression templates off so that every
// operation rounds on its own, exactly as in IEEE arithmetic.
template <unsigned P>
using LowFloat = boost::multiprecision::number<
    boost::multiprecision::backends::cpp_bin_float<P, boost::multiprecision::backends::digit_base_2, void,
                                                   std::int16_t, -126, 127>,
    boost::multiprecision::et_off>;

// Significand bits of the fallback type: 2P + 1, enough for the product of two
// P-bit values to be exact (2P bits) with one bit to spare, the ratio the paper
// relies on for float (24 bits) and double (53 >= 2 * 24 + 1).
template <unsigned P>
inline constexpr unsigned kLowFallbackDigits = 2 * P + 1;

template <unsigned P>
using LowFallback = LowFloat<kLowFallbackDigits<P>>;

// The kernel's fallback type for LowFloat<P> (the primary template would pick long double).
template <unsigned P>
struct WiderThan<LowFloat<P>> {
  using type = LowFallback<P>;
};

// shear_axes<Real> calls std::fabs, which has no overload for Boost numbers. Every
// LowFloat<P> value (P <= 24, exponent in [-126, 127]) is a float, so the axes are
// those of the same direction in float: exact, and the same code path decides.
#define WTCHECK_LOW_PRECISION_SHEAR_AXES(P)                                   \
  template <>                                                                 \
  inline ShearAxes shear_axes<LowFloat<P>>(const Vec3<LowFloat<P>>& dir) {    \
    return shear_axes(Vec3f(dir));                                            \
  }
WTCHECK_LOW_PRECISION_SHEAR_AXES(6)
WTCHECK_LOW_PRECISION_SHEAR_AXES(8)
WTCHECK_LOW_PRECISION_SHEAR_AXES(11)
#undef WTCHECK_LOW_PRECISION_SHEAR_AXES

static_assert(std::numeric_limits<LowFloat<6>>::digits == 6);
static_assert(std::numeric_limits<LowFloat<11>>::digits == 11);
static_assert(std::is_same_v<WiderThan<LowFloat<6>>::type, LowFloat<13>>);
static_assert(std::is_same_v<WiderThan<LowFloat<8>>::type, LowFloat<17>>);
static_assert(std::is_same_v<WiderThan<LowFloat<11>>::type, LowFloat<23>>);

}  // namespace wtcheck
