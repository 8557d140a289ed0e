// The ray's and one vertex's stages of the premise replay (oracle/premise.h), inline: a
// pair alone makes one ray stage and three vertex stages, which then interleave. Internal
// to the oracle.
#pragma once

#include <bit>
#include <cfloat>
#include <cmath>
#include <cstdint>

#include "geometry/ray.h"
#include "geometry/shear_axes.h"
#include "oracle/premise.h"

namespace wtcheck::oracle {
namespace premise_detail {

// The screen tests magnitudes on the bits (|x| < FLT_MIN, x != 0, a NaN neither),
// which is what the float comparisons say, without their unordered-result branches.
inline std::uint32_t magnitude_bits(float x) { return std::bit_cast<std::uint32_t>(x) & 0x7fffffffu; }
constexpr std::uint32_t kFltMinBits = 0x00800000u;

struct Screen {
  bool tiny = false;
  float mul(float a, float b) {
    const float p = a * b;
    tiny |= (magnitude_bits(p) < kFltMinBits) & (magnitude_bits(a) != 0) & (magnitude_bits(b) != 0);
    return p;
  }
  float div(float a, float b) {
    const float q = a / b;
    tiny |= (magnitude_bits(q) < kFltMinBits) & (magnitude_bits(a) != 0);
    return q;
  }
  float cast(double w) {
    const float f = float(w);
    tiny |= (std::fabs(f) < FLT_MIN) & (w != 0.0);
    return f;
  }
};

// `Exact` decides IEEE underflow (tiny and inexact) by checking the result against
// double, where a product of two floats is exact and a quotient's remainder test
// `q * b == a` is exact too; it runs only on the stages the screen did not clear. Its
// results are the screen's, and it flags an operation only where the screen does. Each
// condition is evaluated whole (no branch on its parts): the values are tiny, their
// tests unpredictable. Overflow needs no per-operation test: an infinity (or the NaN it
// makes) reaches one of the results that `paper_premise` checks at the end.
struct Exact {
  bool underflow = false;
  float mul(float a, float b) {
    const float p = a * b;
    underflow |= finite(a) & finite(b) & (a != 0.0f) & (b != 0.0f) & tiny(p) & (double(p) != double(a) * double(b));
    return p;
  }
  float div(float a, float b) {
    const float q = a / b;
    underflow |= finite(a) & finite(b) & (a != 0.0f) & (b != 0.0f) & tiny(q) & (double(q) * double(b) != double(a));
    return q;
  }
  float cast(double w) {
    const float f = float(w);
    underflow |= std::isfinite(w) & (w != 0.0) & tiny(f) & (double(f) != w);
    return f;
  }
  static bool finite(float x) { return std::isfinite(x); }
  static bool tiny(float x) { return std::fabs(x) < FLT_MIN; }
};

// The moderate range of the triangle stage's inputs: a nonzero magnitude in
// [2^-16, 2^16] (docs/band.md, "A moderate triangle"). When every sheared coordinate of
// the three vertices and the ray's tnear and finite tfar are zero or moderate, no
// operation of the triangle stage can underflow or overflow.
constexpr float kModerateLow = 0x1p-16f, kModerateHigh = 0x1p16f;
inline bool moderate(float v) {
  const std::uint32_t a = magnitude_bits(v);  // on the bits: a NaN or an infinity is not moderate
  return (a == 0) |
         ((a >= std::bit_cast<std::uint32_t>(kModerateLow)) & (a <= std::bit_cast<std::uint32_t>(kModerateHigh)));
}

// The ray's range in that moderate range: tnear zero or moderate, tfar too or infinite.
inline bool moderate_range(const Ray& ray) {
  return moderate(ray.tnear) & (std::isinf(ray.tfar) | moderate(ray.tfar));
}

// A magnitude of at most 2^16 (zero and tiny values included; a NaN or an infinity is
// not bounded): when every input of the triangle stage is, none of its operations can
// overflow (docs/band.md, "A moderate triangle").
inline bool bounded(float v) { return magnitude_bits(v) <= std::bit_cast<std::uint32_t>(kModerateHigh); }
inline bool bounded_range(const Ray& ray) { return bounded(ray.tnear) & (std::isinf(ray.tfar) | bounded(ray.tfar)); }

// Appendix A's float computation of the pair through the operations of `Ops`: the
// stages that depend on the ray alone and on one vertex (the triangle's is in
// premise.cpp).

// The shear constants.
template <class Ops>
PremiseRay shear_stage(const Ray& ray, const ShearAxes& ax, Ops& f) {
  const Vec3f& d = ray.dir;
  PremiseRay r;
  r.Sx = f.div(d[ax.kx], d[ax.kz]);
  r.Sy = f.div(d[ax.ky], d[ax.kz]);
  r.Sz = f.div(1.0f, d[ax.kz]);
  return r;
}

// One vertex relative to the origin, sheared and scaled (differences are exact when
// subnormal).
template <class Ops>
PremiseVertex vertex_stage(const Ray& ray, const ShearAxes& ax, const PremiseRay& s, const Vec3f& p, Ops& f) {
  const Vec3f& o = ray.org;
  const float Z = p[ax.kz] - o[ax.kz];
  PremiseVertex v;
  v.x = (p[ax.kx] - o[ax.kx]) - f.mul(s.Sx, Z);
  v.y = (p[ax.ky] - o[ax.ky]) - f.mul(s.Sy, Z);
  v.z = f.mul(s.Sz, Z);
  return v;
}

}  // namespace premise_detail

inline PremiseRay premise_ray(const Ray& ray, const ShearAxes& ax) {
  using namespace premise_detail;
  Screen screen;
  PremiseRay r = shear_stage(ray, ax, screen);
  r.tiny = screen.tiny;
  if (r.tiny) {
    Exact exact;
    shear_stage(ray, ax, exact);
    r.underflow = exact.underflow;
  }
  r.moderate_range = moderate_range(ray);
  return r;
}

inline PremiseVertex premise_vertex(const Ray& ray, const ShearAxes& ax, const PremiseRay& s, const Vec3f& p) {
  using namespace premise_detail;
  Screen screen;
  PremiseVertex v = vertex_stage(ray, ax, s, p, screen);
  v.tiny = screen.tiny;
  if (v.tiny) {
    Exact exact;
    vertex_stage(ray, ax, s, p, exact);
    v.underflow = exact.underflow;
  }
  v.moderate = moderate(v.x) && moderate(v.y) && moderate(v.z);
  return v;
}

}  // namespace wtcheck::oracle
