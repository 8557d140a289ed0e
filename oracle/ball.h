// Midpoint-radius ("ball") interval arithmetic in double under the default
// round-to-nearest mode: each result encloses the exact result of the operation on
// any points of the operand balls. The radius of every result absorbs the rounding
// of its midpoint (at most u |mid| (1 + u), u = 2^-53) and the rounding of the
// radius computation itself (a few u, absorbed by the factor 1 + 2^-48), plus a
// floor far below the smallest subnormal double's spacing to cover underflow.
// Valid while no operation overflows; the oracle's values stay below 2^600.
#pragma once

#include <cmath>

namespace wtcheck::oracle {

struct Ball {
  double m = 0.0;  // midpoint
  double r = 0.0;  // radius, >= 0
};

inline constexpr double kBallU = 0x1p-53;
inline constexpr double kBallGrow = 1.0 + 0x1p-48;
inline constexpr double kBallFloor = 0x1p-1060;

inline Ball ball_round(double m, double r) { return {m, (r + kBallU * std::fabs(m)) * kBallGrow + kBallFloor}; }

inline Ball operator+(Ball a, Ball b) { return ball_round(a.m + b.m, a.r + b.r); }
inline Ball operator-(Ball a, Ball b) { return ball_round(a.m - b.m, a.r + b.r); }
inline Ball operator*(Ball a, Ball b) {
  return ball_round(a.m * b.m, std::fabs(a.m) * b.r + std::fabs(b.m) * a.r + a.r * b.r);
}
// Division by an exact nonzero double.
inline Ball divide(Ball a, double d) { return ball_round(a.m / d, a.r / std::fabs(d)); }
// Widens a ball by `extra` >= 0.
inline Ball widen(Ball a, double extra) { return {a.m, (a.r + extra) * kBallGrow}; }
// An upper bound of |x| over the ball.
inline double mag(Ball a) { return (std::fabs(a.m) + a.r) * kBallGrow; }
// +1 / -1 when every point of the ball is positive / negative, 0 when it may contain 0.
// fl(m - r) > 0 implies m > r since rounding is monotone and fl(0) = 0.
inline int sign(Ball a) { return a.m - a.r > 0.0 ? 1 : a.m + a.r < 0.0 ? -1 : 0; }
// Outward-rounded end points.
inline double lower(Ball a) { return a.m - (a.r + 2 * kBallU * (std::fabs(a.m) + a.r)) * kBallGrow - kBallFloor; }
inline double upper(Ball a) { return a.m + (a.r + 2 * kBallU * (std::fabs(a.m) + a.r)) * kBallGrow + kBallFloor; }

}  // namespace wtcheck::oracle
