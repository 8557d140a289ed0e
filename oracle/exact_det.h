// Exact signs of the small determinants the oracle decides with (a 3x3 determinant of
// three vectors, a 2D cross product and a 2D dot product), in double arithmetic: a
// filter whose error bound is derived first, then, where it cannot decide, the exact
// value, in 128-bit integers when the inputs span at most 41 bits (62 for the 2D ones)
// and otherwise as a floating-point expansion (sums of TwoSum and TwoProduct terms,
// docs/band.md "Exact signs"). Valid when every input is 0 or of magnitude in [2^-200, 2^200]: then no
// product or product error underflows or overflows and every step is exact. `nullopt`
// outside that range (the caller asks CGAL). No CGAL in this header.
#pragma once

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <optional>

namespace wtcheck::oracle::exact_det {

// Inputs as integers of one common scale: x = m * 2^e exactly with an integer m. When
// the inputs of a determinant span few enough bits (the usual case: coordinates of one
// scene), its value is computed exactly in 128-bit integers, much faster than an
// expansion. Each input is taken apart once, without a branch: its odd integer part and
// the exponents of its lowest set bit and of one past its highest.
struct Parts {
  std::int64_t odd = 0;  // x = odd * 2^low, odd an odd integer below 2^53 in magnitude (0 for x = 0)
  int low = 0, high = 0;  // a zero's are out of reach of every normal input's: min and max skip it
};
inline Parts parts_of(double x) {
  const std::uint64_t b = std::bit_cast<std::uint64_t>(x);
  const int e = int((b >> 52) & 0x7ff) - 1075;  // normal: x = M 2^e, 2^52 <= M < 2^53
  const std::uint64_t M = (b & ((std::uint64_t(1) << 52) - 1)) | (std::uint64_t(1) << 52);
  const int tz = std::countr_zero(M);
  const bool zero = (b << 1) == 0;
  const std::int64_t odd = std::int64_t(M >> tz);
  Parts p;
  p.odd = zero ? 0 : (b >> 63) ? -odd : odd;
  p.low = zero ? (1 << 20) : e + tz;
  p.high = zero ? -(1 << 20) : e + 53;
  return p;
}
// N inputs at the scale of the lowest set bit among them: `span()` bits at most, each
// value x / 2^lowest an integer below 2^span() in magnitude (every input normal or 0).
template <int N>
struct CommonScale {
  std::int64_t v[N];
  int lowest = 1 << 20, highest = -(1 << 20);
  explicit CommonScale(const double (&x)[N]) {
    Parts p[N];
    for (int i = 0; i < N; ++i) {
      p[i] = parts_of(x[i]);
      lowest = p[i].low < lowest ? p[i].low : lowest;
      highest = p[i].high > highest ? p[i].high : highest;
    }
    // Only where the span is small enough to be used are the shifts below 64.
    if (span() > 62) return;
    for (int i = 0; i < N; ++i) v[i] = p[i].odd == 0 ? 0 : p[i].odd * (std::int64_t(1) << (p[i].low - lowest));
  }
  int span() const { return highest - lowest; }  // <= 0 when every input is 0
};

inline int sign_of(__int128 v) { return v > 0 ? 1 : v < 0 ? -1 : 0; }

// Every input 0 or of magnitude in [2^-200, 2^200] (on the bits: a NaN or an infinity is
// outside).
inline bool in_range(double x) {
  const std::uint64_t a = std::bit_cast<std::uint64_t>(x) & ~(std::uint64_t(1) << 63);
  return (a == 0) | ((a >= std::bit_cast<std::uint64_t>(0x1p-200)) & (a <= std::bit_cast<std::uint64_t>(0x1p200)));
}

// s + e = a + b exactly, s = fl(a + b) (Knuth's TwoSum, any order of magnitudes).
inline void two_sum(double a, double b, double& s, double& e) {
  s = a + b;
  const double bv = s - a;
  const double av = s - bv;
  e = (a - av) + (b - bv);
}

// h + l = a * b exactly, h = fl(a * b) (Dekker's product: no fused multiply-add).
inline void two_product(double a, double b, double& h, double& l) {
  constexpr double kSplit = 134217729.0;  // 2^27 + 1
  h = a * b;
  const double ca = kSplit * a, cb = kSplit * b;
  const double ah = ca - (ca - a), al = a - ah;
  const double bh = cb - (cb - b), bl = b - bh;
  l = ((ah * bh - h) + ah * bl + al * bh) + al * bl;
}

// An expansion: nonzero components, nonoverlapping, in increasing magnitude; its sum is
// the exact value, and its sign is the sign of its last component.
struct Expansion {
  static constexpr int kCapacity = 64;
  double c[kCapacity];
  int n = 0;
  // Adds b exactly (growing with zero elimination). Each call adds at most one component.
  void add(double b) {
    double q = b;
    int m = 0;
    for (int i = 0; i < n; ++i) {
      double s, e;
      two_sum(q, c[i], s, e);
      if (e != 0.0) c[m++] = e;
      q = s;
    }
    if (q != 0.0) c[m++] = q;
    n = m;
  }
  void add_product(double a, double b) {
    double h, l;
    two_product(a, b, h, l);
    add(l);
    add(h);
  }
  // a * b * c exactly: b * c = h + l, then a * h and a * l each as two terms.
  void add_product(double a, double b, double c3) {
    double h, l;
    two_product(b, c3, h, l);
    add_product(a, l);
    add_product(a, h);
  }
  int sign() const { return n == 0 ? 0 : c[n - 1] > 0.0 ? 1 : -1; }
};

// The expansions, apart (and not inlined): the common paths keep a small frame.
[[gnu::noinline]] inline int cross2_expansion(double ax, double ay, double bx, double by) {
  Expansion e;
  e.add_product(ax, by);
  e.add_product(-ay, bx);
  return e.sign();
}
[[gnu::noinline]] inline int det3_expansion(const double a[3], const double b[3], const double c[3]) {
  Expansion e;
  for (int i = 0; i < 3; ++i) {
    const int j = (i + 1) % 3, k = (i + 2) % 3;
    e.add_product(a[i], b[j], c[k]);
    e.add_product(-a[i], b[k], c[j]);
  }
  return e.sign();
}

// Relative error of a short sum of products evaluated in double, generously: a sum of k
// products errs by at most gamma(k + 1) of the sum of their magnitudes (u = 2^-53); 2^-48
// covers k <= 6 with room for the rounding of the bound itself (for det3_filter_terms,
// Gappa proves 28u of the computed magnitude).
constexpr double kFilter = 0x1p-48;

inline int sign_of(double value, double bound) { return value > bound ? 1 : value < -bound ? -1 : 0; }

// The sign of ax * by - ay * bx where the two rounded products are equal.
inline int cross2_tied(double ax, double ay, double bx, double by) {
  // Integers below 2^62: each product below 2^124, their difference below 2^125.
  const CommonScale<4> m({ax, ay, bx, by});
  if (m.span() <= 62) return sign_of(__int128(m.v[0]) * m.v[3] - __int128(m.v[1]) * m.v[2]);
  return cross2_expansion(ax, ay, bx, by);
}
// sign(ax * by - ay * bx), every input in range (the caller's check, of these alone or of
// many inputs at once). Rounding is monotonic, so where the rounded products differ
// (neither underflows nor overflows in range), the exact ones differ the same way: only a
// tie takes the exact step.
inline int cross2_in_range(double ax, double ay, double bx, double by) {
  const double p = ax * by, q = ay * bx;
  if (p != q) return p > q ? 1 : -1;
  return cross2_tied(ax, ay, bx, by);
}
// The same, checking the range: `nullopt` outside it.
inline std::optional<int> cross2(double ax, double ay, double bx, double by) {
  if (!in_range(ax) || !in_range(ay) || !in_range(bx) || !in_range(by)) return std::nullopt;
  return cross2_in_range(ax, ay, bx, by);
}

// sign(ax * bx + ay * by).
inline std::optional<int> dot2(double ax, double ay, double bx, double by) { return cross2(ax, ay, -by, bx); }

// Whether every input of det[a, b, c] is in range (the steps below need it).
inline bool det3_in_range(const double a[3], const double b[3], const double c[3]) {
  bool in = true;
  for (int k = 0; k < 3; ++k) in &= in_range(a[k]) & in_range(b[k]) & in_range(c[k]);
  return in;
}
// Whether every input of det[a, b, c] is in range where b and c are differences of two
// finite floats, exact in double: each of those is 0 or a multiple of 2^-149 (the last bit
// of a subnormal float) below 2^129 in magnitude, always in range, so only a is checked.
inline bool differences_in_range(const double a[3]) { return in_range(a[0]) & in_range(a[1]) & in_range(a[2]); }
// The filter's double value of det[a, b, c] and the magnitude that bounds its error:
// |value - det| <= 2^-48 magnitude for inputs in range (src/verify/gappa/det3_filter.g
// proves it, with 28u in place of 2^-48 = 32u).
struct FilterTerms {
  double value = 0.0, magnitude = 0.0;
};
inline FilterTerms det3_filter_terms(const double a[3], const double b[3], const double c[3]) {
  FilterTerms f;
  for (int i = 0; i < 3; ++i) {
    const int j = (i + 1) % 3, k = (i + 2) % 3;
    const double p = b[j] * c[k], q = b[k] * c[j];
    f.value += a[i] * (p - q);
    f.magnitude += std::fabs(a[i]) * (std::fabs(p) + std::fabs(q));
  }
  return f;
}
// The filter's sign of det[a, b, c], inputs in range; `nullopt` where it cannot decide.
inline std::optional<int> det3_filtered(const double a[3], const double b[3], const double c[3]) {
  const FilterTerms f = det3_filter_terms(a, b, c);
  if (const int s = sign_of(f.value, kFilter * f.magnitude)) return s;
  return std::nullopt;
}
// The sign of det[a, b, c] past the filter, inputs in range: in 128-bit integers or as an
// expansion.
inline int det3_unfiltered(const double a[3], const double b[3], const double c[3]) {
  // Integers below 2^41: each triple product below 2^123, the six of them below 2^126.
  const CommonScale<9> m({a[0], a[1], a[2], b[0], b[1], b[2], c[0], c[1], c[2]});
  if (m.span() <= 41) {
    const std::int64_t *A = m.v, *B = m.v + 3, *C = m.v + 6;
    __int128 v = 0;
    for (int i = 0; i < 3; ++i) {
      const int j = (i + 1) % 3, k = (i + 2) % 3;
      v += __int128(A[i]) * (__int128(B[j]) * C[k] - __int128(B[k]) * C[j]);
    }
    return sign_of(v);
  }
  return det3_expansion(a, b, c);
}

// sign det[a, b, c] (rows a, b, c) = sign a . (b x c), inputs in range (the caller's
// check): the filter, then the exact step. An int, not an optional: an optional passed on
// from one inlined call to the next went through the stack, and its wide reload of two
// narrow stores stalled on store forwarding.
inline int det3_in_range_sign(const double a[3], const double b[3], const double c[3]) {
  if (const std::optional<int> s = det3_filtered(a, b, c)) return *s;
  return det3_unfiltered(a, b, c);
}
// The same, checking the range: `nullopt` outside it.
inline std::optional<int> det3(const double a[3], const double b[3], const double c[3]) {
  if (!det3_in_range(a, b, c)) return std::nullopt;
  return det3_in_range_sign(a, b, c);
}

// Whether a and b are parallel (a x b = 0 exactly; a zero vector is parallel to every
// vector): each component of the cross product by cross2. `nullopt` outside the range.
inline std::optional<bool> parallel(const double a[3], const double b[3]) {
  for (int i = 0; i < 3; ++i) {
    const int j = (i + 1) % 3, k = (i + 2) % 3;
    const std::optional<int> s = cross2(a[j], a[k], b[j], b[k]);
    if (!s) return std::nullopt;
    if (*s != 0) return false;
  }
  return true;
}

}  // namespace wtcheck::oracle::exact_det
