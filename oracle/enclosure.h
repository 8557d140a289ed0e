// Midpoint-radius enclosures in double under the default rounding mode, and the unit
// roundoffs the tolerance band's radii are built from (docs/band.md).
#pragma once

#include <cmath>
#include <type_traits>

#include "geometry/lanes.h"

namespace wtcheck::oracle {

constexpr double kEps = 0x1p-24;   // unit roundoff of float
constexpr double kEta = 0x1p-149;  // smallest subnormal float: bounds two half-ulp floors
constexpr double kU = 0x1p-53;     // unit roundoff of double
// Absorbs the rounding of every radius computation below (each is a short sum of
// products of non-negative doubles, relative error a few u << 2^-48).
constexpr double kGrow = 1.0 + 0x1p-48;

// Midpoint-radius enclosure: the exact value lies in [m - r, m + r]. Of one double, or of
// lanes of them (oracle/band_lanes.h), one enclosure per lane.
template <class T>
struct EncOf {
  T m{}, r{};
};
using Enc = EncOf<double>;

// |x| of a double or of each lane of a vector of them (the sign bit cleared).
template <class T>
[[gnu::always_inline]] inline T abs_of(const T& x) {
  if constexpr (std::is_floating_point_v<T>)
    return std::fabs(x);
  else
    return lanes::magnitude(x);
}

// +1 / -1 when the whole enclosure is positive / negative; fl(m - r) > 0 implies m > r
// because rounding is monotone and fl(0) = 0. (r >= 0, so the two tests never both hold;
// a NaN passes neither.)
inline int sign(const Enc& e) { return int(e.m - e.r > 0.0) - int(e.m + e.r < 0.0); }
inline double lower(const Enc& e) { return e.m - (e.r + 2 * kU * (std::fabs(e.m) + e.r)) * kGrow; }
inline double upper(const Enc& e) { return e.m + (e.r + 2 * kU * (std::fabs(e.m) + e.r)) * kGrow; }

}  // namespace wtcheck::oracle
