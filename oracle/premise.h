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

}  // namespace wtcheck::oracle
