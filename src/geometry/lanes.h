// Lanes of float or double in the compiler's vector extension (16 bytes, the width every
// x86-64 has), for the kernels' lane-parallel screens. Each lane's arithmetic is the IEEE
// operation of the scalar code (no contraction: the pinned build's -ffp-contract=off
// holds for vector code too), so a value computed in a lane has the bits the scalar code
// gives it. Comparisons give a mask
// (all bits set in a lane where true), which `lane_bits` turns into four bits.
// A screen computes every lane to the end, also where the per-triangle test would have
// stopped early (a division by a zero determinant, say), so it may raise floating-point
// exception flags the per-triangle test would not; nothing in the project reads them.
#pragma once

#include <bit>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <type_traits>

#include "geometry/triangle_columns.h"
#include "geometry/vec3.h"

namespace wtcheck::lanes {

// Triangles a screen decides at once.
inline constexpr int kLanes = 4;

using F4 = float __attribute__((vector_size(16)));   // four floats
using D2 = double __attribute__((vector_size(16)));  // two doubles: a screen in double runs twice
using M4 = decltype(F4{} < F4{});                   // the mask of an F4 comparison
using M2 = decltype(D2{} < D2{});                   // the mask of a D2 comparison
using I4 = std::int32_t __attribute__((vector_size(16)));  // four 32-bit integers
// Four doubles (32 bytes), for functions built for AVX2 only (`target("avx2")`): on the
// 16-byte baseline the compiler splits them and moves lanes between the halves through
// memory, which is slower than scalar code.
using D4 = double __attribute__((vector_size(32)));
using MD4 = decltype(D4{} < D4{});  // the mask of a D4 comparison

// Consecutive floats from `p`, no alignment needed: four, or two widened to double.
template <class L>
[[gnu::always_inline]] inline L load(const float* p) {
  if constexpr (std::is_same_v<L, F4>) {
    F4 v;
    std::memcpy(&v, p, sizeof v);
    return v;
  } else {
    return D2{double(p[0]), double(p[1])};
  }
}
// Lanes in a value of lane type L.
template <class L>
inline constexpr int kWidth = int(sizeof(L) / sizeof(L{}[0]));

// The same value in every lane (no arithmetic: -0 stays -0).
template <class L, class S>
[[gnu::always_inline]] inline L splat(S x) {
  L v;
  for (int i = 0; i < kWidth<L>; ++i) v[i] = x;
  return v;
}
// |x| in every lane: the sign bit cleared, as std::fabs does.
template <class L>
[[gnu::always_inline]] inline L magnitude(const L& x) {
  if constexpr (std::is_same_v<L, F4>)
    return L((M4)x & (M4)splat<F4>(std::bit_cast<float>(0x7fffffffu)));
  else if constexpr (std::is_same_v<L, D2>)
    return L((M2)x & (M2)splat<D2>(std::bit_cast<double>(0x7fffffffffffffffull)));
  else
    return L((MD4)x & (MD4)splat<D4>(std::bit_cast<double>(0x7fffffffffffffffull)));
}
// A vector with the same value in every lane.
template <class L, class S>
[[gnu::always_inline]] inline Vec3<L> splat(const Vec3<S>& p) {
  return Vec3<L>(splat<L>(p[0]), splat<L>(p[1]), splat<L>(p[2]));
}
// Vertex v of the triangles from i on, one per lane.
template <class L>
[[gnu::always_inline]] inline Vec3<L> load_vertex(const TriangleColumns& t, int v, std::size_t i) {
  return Vec3<L>(load<L>(t.c[v][0] + i), load<L>(t.c[v][1] + i), load<L>(t.c[v][2] + i));
}

// Lane i of a mask as bit i.
[[gnu::always_inline]] inline unsigned lane_bits(M4 m) {
#if defined(__SSE__)
  return unsigned(__builtin_ia32_movmskps(F4(m)));
#else
  unsigned b = 0;
  for (int i = 0; i < 4; ++i) b |= unsigned(m[i] != 0) << i;
  return b;
#endif
}
[[gnu::always_inline]] inline unsigned lane_bits(M2 m) {
#if defined(__SSE2__)
  return unsigned(__builtin_ia32_movmskpd(D2(m)));
#else
  return unsigned(m[0] != 0) | unsigned(m[1] != 0) << 1;
#endif
}

// The bits set among the low four (a table: std::popcount is a library call on the
// baseline x86-64, which has no popcnt instruction).
static_assert(kLanes == 4);
[[gnu::always_inline]] inline unsigned count(unsigned bits) {
  constexpr unsigned char kCount[16] = {0, 1, 1, 2, 1, 2, 2, 3, 1, 2, 2, 3, 2, 3, 3, 4};
  return kCount[bits & 15u];
}

// Logical not of a comparison's result, for a bool (or bool & bool) and for a mask alike.
[[gnu::always_inline]] inline bool negate(bool b) { return !b; }
[[gnu::always_inline]] inline bool negate(int b) { return !b; }
[[gnu::always_inline]] inline M4 negate(M4 m) { return ~m; }
[[gnu::always_inline]] inline M2 negate(M2 m) { return ~m; }

}  // namespace wtcheck::lanes
