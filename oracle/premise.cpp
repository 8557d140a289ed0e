#include "oracle/premise.h"

#include <cfloat>
#include <cmath>

#include "geometry/shear_axes.h"

namespace wtcheck::oracle {
namespace {

// The float operations of the replay, in two versions. `Screen` only notes whether a
// product, quotient or cast of nonzero operands came out below FLT_MIN (exact subnormal
// results included): a handful of instructions per operation, enough to clear almost
// every pair. `Exact` decides IEEE underflow (tiny and inexact) by checking the result
// against double, where a product of two floats is exact and a quotient's remainder test
// `q * b == a` is exact too; it runs only on pairs the screen did not clear. Overflow
// needs no per-operation test: an infinity (or the NaN it makes) reaches one of the
// results that `paper_premise` checks at the end.
struct Screen {
  bool tiny = false;
  float mul(float a, float b) {
    const float p = a * b;
    tiny |= (std::fabs(p) < FLT_MIN) & (a != 0.0f) & (b != 0.0f);
    return p;
  }
  float div(float a, float b) {
    const float q = a / b;
    tiny |= (std::fabs(q) < FLT_MIN) & (a != 0.0f);
    return q;
  }
  float cast(double w) {
    const float f = float(w);
    tiny |= (std::fabs(f) < FLT_MIN) & (w != 0.0);
    return f;
  }
};

struct Exact {
  bool underflow = false;
  float mul(float a, float b) {
    const float p = a * b;
    underflow |= finite(a) && finite(b) && a != 0.0f && b != 0.0f && tiny(p) && double(p) != double(a) * double(b);
    return p;
  }
  float div(float a, float b) {
    const float q = a / b;
    underflow |= finite(a) && finite(b) && a != 0.0f && b != 0.0f && tiny(q) && double(q) * double(b) != double(a);
    return q;
  }
  float cast(double w) {
    const float f = float(w);
    underflow |= std::isfinite(w) && w != 0.0 && tiny(f) && double(f) != w;
    return f;
  }
  static bool finite(float x) { return std::isfinite(x); }
  static bool tiny(float x) { return std::fabs(x) < FLT_MIN; }
};

// Appendix A's float computation of the pair through the operations of `Ops`; returns
// whether every value that an overflow would reach is finite.
template <class Ops>
bool replay(const Ray& ray, const Triangle& tri, Ops& f) {
  const ShearAxes ax = shear_axes(ray.dir);
  const Vec3f& o = ray.org;
  const Vec3f& d = ray.dir;
  // Shear constants.
  const float Sx = f.div(d[ax.kx], d[ax.kz]);
  const float Sy = f.div(d[ax.ky], d[ax.kz]);
  const float Sz = f.div(1.0f, d[ax.kz]);
  // Vertices relative to the origin, sheared and scaled (differences are exact when subnormal).
  float x[3], y[3], z[3];
  for (int v = 0; v < 3; ++v) {
    const float Z = tri[v][ax.kz] - o[ax.kz];
    x[v] = (tri[v][ax.kx] - o[ax.kx]) - f.mul(Sx, Z);
    y[v] = (tri[v][ax.ky] - o[ax.ky]) - f.mul(Sy, Z);
    z[v] = f.mul(Sz, Z);
  }
  // Edge functions U, V, W (opposite vertices 0, 1, 2), each the difference of two products.
  float e[3];
  for (int k = 0; k < 3; ++k) {
    const int a = (k + 2) % 3, b = (k + 1) % 3;  // U = Cx By - Cy Bx for k = 0
    e[k] = f.mul(x[a], y[b]) - f.mul(y[a], x[b]);
  }
  // The double fallback when an edge function is exactly zero, cast back to float.
  if (e[0] == 0.0f || e[1] == 0.0f || e[2] == 0.0f) {
    for (int k = 0; k < 3; ++k) {
      const int a = (k + 2) % 3, b = (k + 1) % 3;
      e[k] = f.cast(double(x[a]) * double(y[b]) - double(y[a]) * double(x[b]));
    }
  }
  // Determinant, scaled hit distance and the depth test's products.
  const float det = (e[0] + e[1]) + e[2];
  const float T = (f.mul(e[0], z[0]) + f.mul(e[1], z[1])) + f.mul(e[2], z[2]);
  const float near = f.mul(ray.tnear, std::fabs(det));
  const float far = std::isfinite(ray.tfar) ? f.mul(ray.tfar, std::fabs(det)) : 0.0f;
  float all = det + T + near + far;
  for (int v = 0; v < 3; ++v) all += x[v] + y[v] + z[v];
  // A sum of finite values can overflow while its terms do not; test them one by one then.
  if (std::isfinite(all)) return true;
  bool finite = std::isfinite(det) && std::isfinite(T) && std::isfinite(near) && std::isfinite(far);
  for (int v = 0; v < 3; ++v) finite = finite && std::isfinite(x[v]) && std::isfinite(y[v]) && std::isfinite(z[v]);
  return finite;
}

}  // namespace

Premise paper_premise(const Ray& ray, const Triangle& tri) {
  Screen screen;
  Premise p;
  p.overflow = !replay(ray, tri, screen);
  if (screen.tiny) {
    Exact exact;
    replay(ray, tri, exact);
    p.underflow = exact.underflow;
  }
  return p;
}

}  // namespace wtcheck::oracle
