// The paper's premise for one ray/triangle pair: Section 3's error analysis (and with it
// the tolerance band's depth term) assumes that no floating-point operation of the
// algorithm underflows or overflows. `paper_premise` replays the float computation of
// Appendix A on the pair (the shear constants, the translated and sheared vertices, the
// six edge products, the double fallback's cast back to float, the determinant, the
// depth terms U z'_A + V z'_B + W z'_C and the products of the depth test) and reports
// whether any of its operations left the normal range. It depends on the pair alone,
// not on the kernel under test. docs/band.md.
#pragma once

#include "geometry/ray.h"
#include "geometry/shear_axes.h"
#include "geometry/triangle.h"

namespace wtcheck::oracle {

struct Premise {
  // Some product, quotient or cast had a nonzero exact result that rounded to a value
  // below FLT_MIN in magnitude with a rounding error (IEEE 754 underflow: tiny and
  // inexact; an exact subnormal result, such as every subnormal difference, is not).
  bool underflow = false;
  // Some operation on finite operands rounded to an infinity.
  bool overflow = false;
  bool holds() const { return !underflow && !overflow; }
  bool operator==(const Premise&) const = default;
};

Premise paper_premise(const Ray& ray, const Triangle& tri);

// The same replay in stages, for callers that share the ray's and each vertex's part
// between triangles (oracle/frame.h). Each stage screens its own operations for a tiny
// result; where a stage's screen fires, that stage is checked exactly (an operation whose
// result is not tiny did not underflow, and each stage's values are the same under the
// screen and the exact check). The triangle stage is skipped when its inputs are all of
// moderate magnitude, where it cannot leave the normal range, and when an earlier stage
// underflowed and its inputs are all at most 2^16 in magnitude, where it cannot overflow
// (docs/band.md); the result equals `paper_premise(ray, tri)`.
struct PremiseRay {
  float Sx = 0, Sy = 0, Sz = 0;  // the kernel's float shear constants
  bool tiny = false;
  bool underflow = false;  // some operation of the stage underflowed (checked only where tiny)
  bool moderate_range = false;  // tnear and a finite tfar are 0 or of magnitude in [2^-16, 2^16]
};
struct PremiseVertex {
  float x = 0, y = 0, z = 0;  // the kernel's float sheared vertex
  bool tiny = false;
  bool underflow = false;  // some operation of the stage underflowed (checked only where tiny)
  bool moderate = false;  // x, y and z are each 0 or of magnitude in [2^-16, 2^16]
};
// premise_ray(ray, axes) and premise_vertex(ray, axes, ray stage, p) make the first two
// stages: oracle/premise_stages.h.
Premise paper_premise(const Ray& ray, const PremiseRay& s, const PremiseVertex* const v[3]);

}  // namespace wtcheck::oracle
