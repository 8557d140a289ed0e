#include "oracle/premise.h"
#include "oracle/premise_stages.h"

#include <bit>
#include <cfloat>
#include <cstdint>
#include <cmath>

#include "geometry/shear_axes.h"

namespace wtcheck::oracle {
namespace {

using namespace premise_detail;

// The float operations of the replay come in two versions (premise_stages.h): `Screen`
// only notes whether a product, quotient or cast of nonzero operands came out below
// FLT_MIN (exact subnormal results included), enough to clear almost every pair; `Exact`
// decides IEEE underflow, on the stages the screen did not clear.

// Appendix A's float computation of the pair through the operations of `Ops`, in the
// three stages that depend on the ray alone, on one vertex and on the whole triangle.

// The edge functions, the fallback, the determinant and the depth test; returns whether
// every value that an overflow would reach is finite.
template <class Ops>
bool triangle_stage(const Ray& ray, const PremiseVertex* const pv[3], Ops& f) {
  const float x[3] = {pv[0]->x, pv[1]->x, pv[2]->x};
  const float y[3] = {pv[0]->y, pv[1]->y, pv[2]->y};
  const float z[3] = {pv[0]->z, pv[1]->z, pv[2]->z};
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

// The whole replay through `Ops`, stage after stage; returns what triangle_stage does.
template <class Ops>
bool full_replay(const Ray& ray, const Triangle& tri, Ops& f) {
  const ShearAxes ax = shear_axes(ray.dir);
  const PremiseRay s = shear_stage(ray, ax, f);
  PremiseVertex v[3];
  for (int i = 0; i < 3; ++i) v[i] = vertex_stage(ray, ax, s, tri[i], f);
  const PremiseVertex* const pv[3] = {&v[0], &v[1], &v[2]};
  return triangle_stage(ray, pv, f);
}

// Whether some operation of the whole replay underflowed, exactly: the reference's check,
// every stage at once.
bool exact_underflow(const Ray& ray, const Triangle& tri) {
  Exact f;
  full_replay(ray, tri, f);
  return f.underflow;
}

}  // namespace

Premise paper_premise(const Ray& ray, const PremiseRay& s, const PremiseVertex* const v[3]) {
  Premise p;
  // The ray's and the vertices' stages were checked exactly where their screens fired.
  const bool stages = s.underflow | v[0]->underflow | v[1]->underflow | v[2]->underflow;
  if (s.moderate_range && v[0]->moderate && v[1]->moderate && v[2]->moderate) {
    // The triangle stage cannot leave the normal range; only the earlier stages can.
    p.underflow = stages;
    return p;
  }
  const auto bounded_vertex = [](const PremiseVertex& w) { return bounded(w.x) & bounded(w.y) & bounded(w.z); };
  if (stages & bounded_range(ray) & bounded_vertex(*v[0]) & bounded_vertex(*v[1]) & bounded_vertex(*v[2])) {
    // Outside the premise already, and the triangle stage cannot overflow.
    p.underflow = true;
    return p;
  }
  Screen screen;
  p.overflow = !triangle_stage(ray, v, screen);
  // Where an earlier stage underflowed, the pair is outside the premise whatever the
  // triangle stage does: only its overflow is still to be known.
  bool triangle = false;
  if (screen.tiny & !stages) {
    Exact exact;
    triangle_stage(ray, v, exact);
    triangle = exact.underflow;
  }
  p.underflow = stages | triangle;
  return p;
}

Premise paper_premise(const Ray& ray, const Triangle& tri) {
  // Every stage through the screen, with no shortcut: the reference the staged version
  // with its moderate-range shortcut is tested against.
  Screen screen;
  Premise p;
  p.overflow = !full_replay(ray, tri, screen);
  if (screen.tiny) p.underflow = exact_underflow(ray, tri);
  return p;
}

}  // namespace wtcheck::oracle
