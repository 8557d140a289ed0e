// A combined test decided by a single branch. Given `a | b | c` of comparisons, the
// compiler may still emit one branch per term; on pairs whose terms look random (a ray
// against every triangle of a mesh), each of those branches is mispredicted often. The
// empty asm makes the value opaque, so it is computed whole and then tested once. The
// comparisons themselves are unchanged.
#pragma once

namespace wtcheck {

[[gnu::always_inline]] inline bool one_branch(bool b) {
#if defined(__GNUC__)
  asm("" : "+r"(b));
#endif
  return b;
}

}  // namespace wtcheck
