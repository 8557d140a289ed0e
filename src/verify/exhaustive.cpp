#include "verify/exhaustive.h"

// Before anything that instantiates the kernel with LowFloat<P>: the WiderThan<>
// specialisation and the shear-axes hook live there.
#include "verify/low_precision.h"

#include <algorithm>
#include <array>
#include <atomic>
#include <bit>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <thread>
#include <type_traits>

#include <boost/multiprecision/gmp.hpp>

#include "kernels/moller_trumbore.h"
#include "kernels/watertight.h"
#include "kernels/watertight_single.h"
#include "verify/exhaustive_controls.h"
#include "verify/exhaustive_lattice.h"
#include "verify/exhaustive_tally.h"

namespace wtcheck {

std::string_view to_string(ExhaustiveVariant v) {
  switch (v) {
    case ExhaustiveVariant::watertight: return "watertight";
    case ExhaustiveVariant::watertight_single: return "watertight_single";
    case ExhaustiveVariant::watertight_no_fallback: return "watertight_no_fallback";
    case ExhaustiveVariant::strict_edges: return "strict_edges";
    case ExhaustiveVariant::fma_edges: return "fma_edges";
    case ExhaustiveVariant::narrow_fallback: return "narrow_fallback";
    case ExhaustiveVariant::moller_trumbore: return "moller_trumbore";
  }
  return "watertight";
}

std::optional<ExhaustiveVariant> exhaustive_variant_from_string(std::string_view s) {
  for (ExhaustiveVariant v :
       {ExhaustiveVariant::watertight, ExhaustiveVariant::watertight_single, ExhaustiveVariant::watertight_no_fallback,
        ExhaustiveVariant::strict_edges,
        ExhaustiveVariant::fma_edges, ExhaustiveVariant::narrow_fallback, ExhaustiveVariant::moller_trumbore})
    if (to_string(v) == s) return v;
  return std::nullopt;
}

std::string_view to_string(PatchLocation l) {
  switch (l) {
    case PatchLocation::interior: return "interior";
    case PatchLocation::shared_edge: return "shared_edge";
    case PatchLocation::folded_edge: return "folded_edge";
    case PatchLocation::center_vertex: return "center_vertex";
    case PatchLocation::folded_vertex: return "folded_vertex";
    case PatchLocation::outer_boundary: return "outer_boundary";
    case PatchLocation::none: return "none";
  }
  return "none";
}

bool PrecisionResult::ok() const {
  return cracks == 0 && geometric_misses_exact_transform == 0 && claim1_violations == 0 &&
         (fallback_precision == 0 || false_hits_transformed == 0) &&
         claim2_violations == 0 && claim2_final_sign_violations == 0 && claim3_violations == 0 &&
         decision_mismatches == 0 && classification_mismatches == 0 && crosscheck_mismatches == 0 &&
         unrepresentable_skipped == 0 && (!single_hit_claimed || single_hit_violations == 0);
}

bool ExhaustiveResult::ok() const {
  return std::all_of(precisions.begin(), precisions.end(), [](const PrecisionResult& p) { return p.ok(); });
}

namespace {

using namespace lattice;
using namespace search_detail;

// ---------------------------------------------------------------------------
// One (patch, ray) case at one precision.

struct RayCase {
  std::uint64_t seq = 0;  // patch index * 1024 + ray index: orders the counterexamples
  Ray ray;
  IVec origin, dir;
  LineContact line;  // the exact line against the patch
  bool crosscheck = false;
};

std::string fmt_num(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

template <unsigned P, ExhaustiveVariant V>
struct Runner {
  using R = LowFloat<P>;
  using W = std::conditional_t<V == ExhaustiveVariant::narrow_fallback, LowFloat<P + 1>, LowFallback<P>>;
  static constexpr bool kFallback = V != ExhaustiveVariant::watertight_no_fallback;
  // Hits from kernels/watertight.h (the others decide themselves).
  static constexpr bool kKernel = V == ExhaustiveVariant::watertight || V == ExhaustiveVariant::watertight_no_fallback;
  static constexpr bool kSingle = V == ExhaustiveVariant::watertight_single;
  // Edge values from the kernel's watertight_edges (the others compute their own).
  static constexpr bool kKernelEdges = V != ExhaustiveVariant::fma_edges && V != ExhaustiveVariant::narrow_fallback;
  static constexpr EdgeArith kArith = V == ExhaustiveVariant::fma_edges ? EdgeArith::fused : EdgeArith::rounded;
  static constexpr bool kStrict = V == ExhaustiveVariant::strict_edges;
  // The kernel's fallback type is the one low_precision.h specialises WiderThan<> to.
  static_assert(std::is_same_v<typename WatertightEdges<R>::Wide, LowFallback<P>>);
  // The transformed-space judge and claims 1-3 are about the watertight edge functions;
  // for Moller-Trumbore only the geometric rule applies.
  static constexpr bool kJudgeEdges = V != ExhaustiveVariant::moller_trumbore;

  static bool representable(float f) { return static_cast<float>(R(f)) == f; }

  static bool vertices_representable(const Patch& p) {
    for (int i = 0; i < p.nverts; ++i)
      for (int k = 0; k < 3; ++k)
        if (!representable(float(p.verts[i][k]) / kQ)) return false;
    return true;
  }

  // Every subtraction of the kernel's 2D stage, redone in double from the kernel's own
  // operands and rounded as IEEE would (products of <= 23-bit values are exact in
  // double, and Boost's products are correctly rounded: test_exhaustive checks both),
  // then compared with Boost's result (which 1.74 sometimes misrounds: exhaustive.h).
  // `rel` are the exact vertex - origin differences, `xd`, `yd` the kernel's sheared
  // coordinates, `shear` its shear constants, all as doubles.
  static void count_misrounded(const EdgeTrace<R>& t, const WatertightEdges<R>& e, const double rel[3][3],
                               const double xd[3], const double yd[3], const double shear[2], int kx, int ky, int kz,
                               PrecisionResult& res) {
    auto rnd = [](double v) { return round_to_digits(v, int(P)); };
    std::uint64_t bad_shear = 0, bad_edge = 0, bad_wide = 0, checked = 0;
    for (int i = 0; i < 3; ++i) {
      // The translation: exact on the grid (vertex - origin has <= P bits), hence never
      // misrounded (Boost's faulty branch only runs when the exact result has more bits).
      for (int k = 0; k < 3; ++k)
        if (rnd(rel[i][k]) != rel[i][k]) throw std::runtime_error("exhaustive: inexact translation on the grid");
      bad_shear += xd[i] != rnd(rel[i][kx] - rnd(shear[0] * rel[i][kz]));
      bad_shear += yd[i] != rnd(rel[i][ky] - rnd(shear[1] * rel[i][kz]));
      checked += 2;
    }
    for (int k = 0; k < 3; ++k) {
      const int a = slot_p(k), b = slot_q(k);
      bad_edge += static_cast<double>(t.pre[k]) != rnd(rnd(xd[a] * yd[b]) - rnd(yd[a] * xd[b]));
      ++checked;
    }
    if constexpr (kFallback) {
      if (e.fell_back) {
        const double w[3] = {static_cast<double>(e.Uw), static_cast<double>(e.Vw), static_cast<double>(e.Ww)};
        for (int k = 0; k < 3; ++k) {
          const int a = slot_p(k), b = slot_q(k);
          bad_wide += w[k] != round_to_digits(xd[a] * yd[b] - yd[a] * xd[b], int(kLowFallbackDigits<P>));
          ++checked;
        }
      }
    }
    res.subtractions_checked += checked;
    res.subtractions_misrounded += bad_shear + bad_edge + bad_wide;
    res.misrounded_in_shear += bad_shear;
    res.misrounded_in_edges += bad_edge;
    res.misrounded_in_fallback += bad_wide;
  }

  struct EdgeWork {
    EdgeTrace<R> tr[kMaxTris];
    bool hit[kMaxTris] = {};
    int sigma[kMaxTris][3] = {};
    bool displaced_in[kMaxTris] = {};  // watertight_single: the displaced origin is inside
    bool exact_transform = true;
  };

  static std::string detail(const Patch& p, const RayCase& rc, const WatertightRay<R>& wr, const EdgeWork& w,
                            const char* what) {
    std::ostringstream os;
    os << what << " at P = " << P << " (fallback " << (kFallback ? int(std::numeric_limits<W>::digits) : 0)
       << " bits, variant " << to_string(V) << ")\n";
    os << "  ray org (" << rc.ray.org[0] << ", " << rc.ray.org[1] << ", " << rc.ray.org[2] << ") dir ("
       << rc.ray.dir[0] << ", " << rc.ray.dir[1] << ", " << rc.ray.dir[2] << ")  kx ky kz = " << wr.kx << " "
       << wr.ky << " " << wr.kz << "  Sx Sy Sz = " << fmt_num(double(wr.Sx)) << " " << fmt_num(double(wr.Sy))
       << " " << fmt_num(double(wr.Sz)) << "\n";
    if constexpr (V == ExhaustiveVariant::moller_trumbore)
      os << "  (the transformed values below are the watertight kernel's, for reference only)\n";
    os << "  exact line meets the patch at: " << to_string(rc.line.loc)
       << "; transform exact: " << (w.exact_transform ? "yes" : "no") << "\n";
    for (int f = 0; f < p.ntris; ++f) {
      const EdgeTrace<R>& t = w.tr[f];
      os << "  triangle " << f << ":";
      for (int i = 0; i < 3; ++i) {
        const Vec3f v = to_float(p.verts[p.faces[f][i]]);
        os << " (" << v[0] << ", " << v[1] << ", " << v[2] << ")";
      }
      os << "\n    transformed:";
      for (int i = 0; i < 3; ++i) os << " (" << fmt_num(double(t.x[i])) << ", " << fmt_num(double(t.y[i])) << ")";
      os << "\n    P-bit U V W: " << fmt_num(double(t.pre[0])) << " " << fmt_num(double(t.pre[1])) << " "
         << fmt_num(double(t.pre[2]));
      if (t.fallback)
        os << "  fallback -> " << fmt_num(double(t.fin[0])) << " " << fmt_num(double(t.fin[1])) << " "
           << fmt_num(double(t.fin[2])) << " (wide signs " << t.wide_sign[0] << " " << t.wide_sign[1] << " "
           << t.wide_sign[2] << ")";
      os << "\n    exact signs of U V W (transformed vertices): " << w.sigma[f][0] << " " << w.sigma[f][1] << " "
         << w.sigma[f][2] << "; of the original geometry: " << rc.line.side[f][0] << " " << rc.line.side[f][1]
         << " " << rc.line.side[f][2] << "; hit: " << (w.hit[f] ? "yes" : "no") << "\n";
    }
    return os.str();
  }

  static void note(SearchTally& acc, CxKind kind, const Patch& p, const Triangle* tris, const RayCase& rc,
                   const WatertightRay<R>& wr, const EdgeWork& w, const char* what) {
    if (rc.seq >= acc.seq[kind]) return;
    acc.seq[kind] = rc.seq;
    Counterexample& cx = acc.r.*kCxMember[kind];
    cx.found = true;
    cx.example.ray = rc.ray;
    cx.example.triangles.assign(tris, tris + p.ntris);
    cx.example.topology = p.topology;
    cx.example.generator = "exhaustive/" + std::string(to_string(V)) + "/P" + std::to_string(P);
    cx.example.seed = 0;
    cx.example.index = rc.seq;
    cx.detail = detail(p, rc, wr, w, what);
  }

  // Re-judges one case with GMP rationals from the floats (no lattice integers, no
  // fixed point): the original-geometry signs, the transformed-space signs and the
  // exactness of the transform. Returns false on any disagreement.
  static bool crosscheck(const Patch& p, const Triangle* tris, const RayCase& rc, const WatertightRay<R>& wr,
                         const EdgeWork& w) {
    Rational o[3], d[3];
    for (int k = 0; k < 3; ++k) {
      o[k] = Rational(double(rc.ray.org[k]));
      d[k] = Rational(double(rc.ray.dir[k]));
    }
    bool exact = true;
    for (int f = 0; f < p.ntris; ++f) {
      Rational rel[3][3], xr[3], yr[3];
      for (int i = 0; i < 3; ++i) {
        for (int k = 0; k < 3; ++k) rel[i][k] = Rational(double(tris[f][i][k])) - o[k];
        xr[i] = to_rational(w.tr[f].x[i]);
        yr[i] = to_rational(w.tr[f].y[i]);
        const Rational ex = rel[i][wr.kx] - d[wr.kx] / d[wr.kz] * rel[i][wr.kz];
        const Rational ey = rel[i][wr.ky] - d[wr.ky] / d[wr.kz] * rel[i][wr.kz];
        exact = exact && ex == xr[i] && ey == yr[i];
      }
      for (int k = 0; k < 3; ++k) {
        const int a = slot_p(k), b = slot_q(k);
        const Rational* u = rel[a];
        const Rational* v = rel[b];
        const Rational det = u[0] * (v[1] * d[2] - v[2] * d[1]) - u[1] * (v[0] * d[2] - v[2] * d[0]) +
                             u[2] * (v[0] * d[1] - v[1] * d[0]);
        if (sgn(det) != rc.line.side[f][k]) return false;
        const Rational e = xr[a] * yr[b] - yr[a] * xr[b];
        if (sgn(e) != w.sigma[f][k]) return false;
      }
    }
    return exact == w.exact_transform;
  }

  static void run(const Patch& p, const Triangle* tris, const RayCase& rc, SearchTally& acc) {
    PrecisionResult& res = acc.r;
    for (int k = 0; k < 3; ++k)
      if (!representable(rc.ray.org[k]) || !representable(rc.ray.dir[k])) {
        ++res.unrepresentable_skipped;
        return;
      }
    ++res.rays;
    const WatertightRay<R> wr = watertight_prepare<R>(rc.ray);
    MollerTrumboreRay<R> mtr;
    if constexpr (V == ExhaustiveVariant::moller_trumbore) mtr = MollerTrumbore<R>::prepare(rc.ray);
    EdgeWork w;
    bool any_hit = false;
    const int kx = wr.kx, ky = wr.ky, kz = wr.kz;
    const I128 one_fix = I128(1) << kFixBits;
    [[maybe_unused]] const double shear[2] = {static_cast<double>(wr.Sx), static_cast<double>(wr.Sy)};
    for (int f = 0; f < p.ntris; ++f) {
      EdgeTrace<R>& t = w.tr[f];
      KernelStats st;
      [[maybe_unused]] WatertightEdges<R> e;
      if constexpr (kKernelEdges) {
        e = watertight_edges<R, kFallback>(wr, tris[f], st);
        t = from_kernel(e);
      } else {
        t = control_edges<R, W, kArith>(wr, tris[f]);
      }
      const bool implied = decide<R, kStrict>(wr, t);
      if constexpr (kKernel) {
        KernelStats st2;
        w.hit[f] = watertight_intersect<R, false, kFallback ? FallbackMode::cast : FallbackMode::none>(wr, tris[f], st2)
                       .has_value();
        if (w.hit[f] != implied || st2.fallbacks != st.fallbacks || (st.fallbacks != 0) != t.fallback) {
          ++res.decision_mismatches;
          note(acc, kDecision, p, tris, rc, wr, w, "the kernel's hit disagrees with its own edge values");
        }
      } else if constexpr (kSingle) {
        KernelStats st2;
        w.hit[f] = watertight_single_intersect<R, false>(wr, tris[f], st2).has_value();
      } else if constexpr (V == ExhaustiveVariant::moller_trumbore) {
        w.hit[f] = moller_trumbore_intersect<R>(mtr, tris[f], st).has_value();
      } else {
        w.hit[f] = implied;
      }
      ++res.triangle_tests;
      res.fallbacks += t.fallback;
      any_hit = any_hit || w.hit[f];
      I64 X[3], Y[3];
      double xd[3], yd[3], rel_double[3][3];
      for (int i = 0; i < 3; ++i) {
        xd[i] = static_cast<double>(t.x[i]);  // exact: P <= 23 bits, float exponent range
        yd[i] = static_cast<double>(t.y[i]);
        X[i] = to_fixed(xd[i]);
        Y[i] = to_fixed(yd[i]);
        // Exact transform: x = rel[kx] - (d[kx] / d[kz]) rel[kz], scaled by kQ d[kz] 2^kFixBits.
        const IVec rel = p.verts[p.faces[f][i]] - rc.origin;
        for (int k = 0; k < 3; ++k) rel_double[i][k] = double(rel[k]) / kQ;
        const I128 ex = (I128(rel[kx]) * rc.dir[kz] - I128(rc.dir[kx]) * rel[kz]) * one_fix;
        const I128 ey = (I128(rel[ky]) * rc.dir[kz] - I128(rc.dir[ky]) * rel[kz]) * one_fix;
        if (I128(X[i]) * kQ * rc.dir[kz] != ex || I128(Y[i]) * kQ * rc.dir[kz] != ey) w.exact_transform = false;
      }
      for (int k = 0; k < 3; ++k) {
        const int a = slot_p(k), b = slot_q(k);
        w.sigma[f][k] = sgn(I128(X[a]) * Y[b] - I128(Y[a]) * X[b]);
      }
      if constexpr (kSingle) {
        // The displaced-ray rule, exactly: a zero sign becomes the sign of
        // cross(d, (eps, eps^2)) for the edge's direction d from slot_p to slot_q (the
        // edge function is cross(P, Q) = cross(P, d)); then the three signs must agree,
        // and the paper's depth test decides the rest.
        int s[3];
        for (int k = 0; k < 3; ++k) {
          const I64 dx = X[slot_q(k)] - X[slot_p(k)], dy = Y[slot_q(k)] - Y[slot_p(k)];
          s[k] = w.sigma[f][k] != 0 ? w.sigma[f][k] : dy < 0 ? 1 : dy > 0 ? -1 : sgn(dx);
        }
        // The depth test as the kernel runs it (in the fallback's type after a fallback).
        const bool depth_ok =
            e.fell_back ? watertight_finish(e.Uw, e.Vw, e.Ww, t.z[0], t.z[1], t.z[2], wr.Sz_wide,
                                            W(wr.tnear), W(wr.tfar)).has_value()
                        : watertight_finish(e.U, e.V, e.W, t.z[0], t.z[1], t.z[2], wr.Sz, wr.tnear, wr.tfar).has_value();
        w.displaced_in[f] = s[0] != 0 && s[0] == s[1] && s[0] == s[2];
        const bool implied_single = w.displaced_in[f] && depth_ok;
        if (w.hit[f] != implied_single) {
          ++res.decision_mismatches;
          note(acc, kDecision, p, tris, rc, wr, w, "the kernel's hit disagrees with the displaced-ray rule");
        }
      }
      if constexpr (kKernelEdges) count_misrounded(t, e, rel_double, xd, yd, shear, kx, ky, kz, res);
    }
    if (w.exact_transform) ++res.exact_transform_rays;

    // With an exact transform the 2D signs are the 3D signs: two independent exact paths.
    if (w.exact_transform) {
      bool same = true;
      for (int f = 0; f < p.ntris; ++f)
        for (int k = 0; k < 3; ++k) same = same && w.sigma[f][k] == rc.line.side[f][k];
      if (!same) {
        ++res.classification_mismatches;
        note(acc, kClassification, p, tris, rc, wr, w, "exact transform, yet 2D and 3D signs differ");
      }
    }

    if constexpr (kJudgeEdges) {
      // The origin in a closed transformed triangle; for watertight_single the displaced
      // origin inside one (on the patch's outer boundary it may be outside them all).
      bool expected = false;
      for (int f = 0; f < p.ntris; ++f) expected = expected || (kSingle ? w.displaced_in[f] : containment(w.sigma[f]) >= 0);
      if (expected) {
        ++res.expected_hits;
        if (!any_hit) {
          ++res.cracks;
          note(acc, kCrack, p, tris, rc, wr, w, "crack: origin in a closed transformed triangle, no hit");
        }
      } else if (any_hit) {
        ++res.false_hits_transformed;
        note(acc, kFalseHit, p, tris, rc, wr, w, "hit although the origin is outside every transformed triangle");
      }
      for (int f = 0; f < p.ntris; ++f) {
        const EdgeTrace<R>& t = w.tr[f];
        for (int k = 0; k < 3; ++k)
          if (t.pre[k] != R(0)) {
            ++res.claim1_checked;
            if (sgn(t.pre[k]) != w.sigma[f][k]) {
              ++res.claim1_violations;
              note(acc, kClaim1, p, tris, rc, wr, w, "claim 1: nonzero P-bit edge value with the wrong sign");
            }
          }
        if (t.fallback)
          for (int k = 0; k < 3; ++k) {
            ++res.claim3_checked;
            if (sgn(t.fin[k]) != w.sigma[f][k] || t.wide_sign[k] != w.sigma[f][k]) {
              ++res.claim3_violations;
              note(acc, kClaim3, p, tris, rc, wr, w, "claim 3: fallback edge value without the exact sign");
            }
          }
      }
      for (int e = 0; e < p.nshared; ++e) {
        const auto [i, si, j, sj] = p.shared[e];
        const R& vi = w.tr[i].pre[si];
        const R& vj = w.tr[j].pre[sj];
        ++res.claim2_checked;
        if (!(vi == -vj)) {
          ++res.claim2_violations;
          note(acc, kClaim2, p, tris, rc, wr, w, "claim 2: shared edge values not negations of each other");
        }
        if (vi == R(0) && vj == R(0)) ++res.claim2_both_zero;
        if (sgn(w.tr[i].fin[si]) != -sgn(w.tr[j].fin[sj])) {
          ++res.claim2_final_sign_violations;
          note(acc, kClaim2, p, tris, rc, wr, w, "claim 2: shared edge signs after the fallback not opposite");
        }
      }
    }

    // watertight_single may miss where the exact line only touches the outer boundary or
    // a fold (where 0 hits is a right answer): the geometric rule holds it to the rest.
    const bool geometric_claim = rc.line.loc != PatchLocation::none &&
                                 (!kSingle || rc.line.loc == PatchLocation::interior ||
                                  rc.line.loc == PatchLocation::shared_edge || rc.line.loc == PatchLocation::center_vertex);
    if (geometric_claim) {
      LocationCounts& l = res.location[int(rc.line.loc)];
      ++l.rays;
      if (w.exact_transform) ++l.exact_transform_rays;
      if (!any_hit) {
        if (w.exact_transform) {
          ++l.misses_exact_transform;
          ++res.geometric_misses_exact_transform;
          note(acc, kGeoMissExact, p, tris, rc, wr, w, "the exact line meets the patch, exact transform, no hit");
        } else {
          ++l.misses_rounded_transform;
          ++res.geometric_misses_rounded_transform;
          if (rc.line.loc == PatchLocation::interior || rc.line.loc == PatchLocation::shared_edge ||
              rc.line.loc == PatchLocation::center_vertex) {
            ++res.geometric_inner_misses_rounded_transform;
            note(acc, kGeoInnerMissRounded, p, tris, rc, wr, w,
                 "the exact line meets a shared edge, the centre or an interior, rounded transform, no hit");
          }
          note(acc, kGeoMissRounded, p, tris, rc, wr, w, "the exact line meets the patch, rounded transform, no hit");
        }
      }
    }

    res.single_hit_claimed = kSingle;
    if (int expected = 0; inner_crossings(p, rc.line, expected)) {
      int hits = 0;
      for (int f = 0; f < p.ntris; ++f) hits += w.hit[f];
      ++res.single_hit_checked;
      if (hits != expected && !w.exact_transform) ++res.single_hit_differences_rounded_transform;
      if (hits != expected && w.exact_transform) {
        ++res.single_hit_violations;
        note(acc, kSingleHit, p, tris, rc, wr, w,
             "single hit: exact transform, a shared edge or the centre not reported once per crossing");
      }
    }

    if (rc.crosscheck) {
      ++res.crosscheck_rays;
      if (!crosscheck(p, tris, rc, wr, w)) {
        ++res.crosscheck_mismatches;
        note(acc, kCrosscheck, p, tris, rc, wr, w, "GMP re-judgement disagrees");
      }
    }
  }
};

using CaseRunner = void (*)(const Patch&, const Triangle*, const RayCase&, SearchTally&);
using RepresentableCheck = bool (*)(const Patch&);

template <ExhaustiveVariant V>
std::pair<CaseRunner, RepresentableCheck> select_precision(int P) {
  switch (P) {
    case 6: return {&Runner<6, V>::run, &Runner<6, V>::vertices_representable};
    case 8: return {&Runner<8, V>::run, &Runner<8, V>::vertices_representable};
    case 11: return {&Runner<11, V>::run, &Runner<11, V>::vertices_representable};
  }
  throw std::invalid_argument("exhaustive: supported precisions are 6, 8 and 11 bits, not " + std::to_string(P));
}

std::pair<CaseRunner, RepresentableCheck> select(ExhaustiveVariant v, int P) {
  switch (v) {
    case ExhaustiveVariant::watertight: return select_precision<ExhaustiveVariant::watertight>(P);
    case ExhaustiveVariant::watertight_single: return select_precision<ExhaustiveVariant::watertight_single>(P);
    case ExhaustiveVariant::watertight_no_fallback:
      return select_precision<ExhaustiveVariant::watertight_no_fallback>(P);
    case ExhaustiveVariant::strict_edges: return select_precision<ExhaustiveVariant::strict_edges>(P);
    case ExhaustiveVariant::fma_edges: return select_precision<ExhaustiveVariant::fma_edges>(P);
    case ExhaustiveVariant::narrow_fallback: return select_precision<ExhaustiveVariant::narrow_fallback>(P);
    case ExhaustiveVariant::moller_trumbore: return select_precision<ExhaustiveVariant::moller_trumbore>(P);
  }
  throw std::invalid_argument("exhaustive: unknown variant");
}

int fallback_digits(ExhaustiveVariant v, int P) {
  if (v == ExhaustiveVariant::watertight_no_fallback || v == ExhaustiveVariant::moller_trumbore) return 0;
  if (v == ExhaustiveVariant::narrow_fallback) return P + 1;
  return 2 * P + 1;
}

}  // namespace

std::string describe_exhaustive_grid(ExhaustiveGrid grid) {
  const GridSpec s = make_grid(grid);
  const auto keys = enumerate_patches(s, true, true);
  return describe_grid(grid, s, count_grid(s, keys));
}

ExhaustiveResult run_exhaustive(const ExhaustiveOptions& opt) {
  const auto t0 = std::chrono::steady_clock::now();
  const GridSpec spec = make_grid(opt.grid);
  const std::vector<PatchKey> keys = enumerate_patches(spec, opt.shared_edges, opt.fans);
  const std::size_t np = opt.precisions.size();
  std::vector<std::pair<CaseRunner, RepresentableCheck>> fns;
  for (int P : opt.precisions) fns.push_back(select(opt.variant, P));

  unsigned threads = opt.threads ? opt.threads : std::max(1u, std::thread::hardware_concurrency());
  std::vector<std::vector<SearchTally>> accs(threads, std::vector<SearchTally>(np));
  std::atomic<std::size_t> next{0};
  constexpr std::size_t kChunk = 16;

  auto worker = [&](unsigned tid) {
    std::vector<SearchTally>& acc = accs[tid];
    std::vector<char> verts_ok(np);
    for (;;) {
      const std::size_t begin = next.fetch_add(kChunk);
      if (begin >= keys.size()) break;
      const std::size_t end = std::min(keys.size(), begin + kChunk);
      for (std::size_t idx = begin; idx < end; ++idx) {
        const Patch p = build_patch(spec, keys[idx]);
        Triangle tris[kMaxTris];
        for (int f = 0; f < p.ntris; ++f) tris[f] = patch_triangle(p, f);
        for (std::size_t pi = 0; pi < np; ++pi) {
          PrecisionResult& r = acc[pi].r;
          ++r.configurations;
          ++(p.topology == Topology::fan ? r.fan_configurations : r.shared_edge_configurations);
          verts_ok[pi] = fns[pi].second(p);
          if (!verts_ok[pi]) ++r.unrepresentable_skipped;
        }
        std::uint64_t ray_index = 0;
        for (int ti = 0; ti < p.ntargets; ++ti)
          for (const IVec& d : spec.dirs) {
            RayCase rc;
            rc.seq = std::uint64_t(idx) * 1024 + ray_index++;
            rc.dir = d;
            rc.origin = ray_origin(p, p.targets[ti], d);
            rc.ray = Ray{to_float(rc.origin), Vec3f(float(d[0]), float(d[1]), float(d[2])), 0.0f,
                         std::numeric_limits<float>::infinity()};
            rc.line = classify_line(p, rc.origin, d);
            rc.crosscheck = opt.crosscheck_every != 0 && rc.seq % opt.crosscheck_every == 0;
            for (std::size_t pi = 0; pi < np; ++pi) {
              if (!verts_ok[pi]) continue;
              const auto s0 = std::chrono::steady_clock::now();
              fns[pi].first(p, tris, rc, acc[pi]);
              acc[pi].r.thread_seconds +=
                  std::chrono::duration<double>(std::chrono::steady_clock::now() - s0).count();
            }
          }
      }
    }
  };
  std::vector<std::thread> pool;
  for (unsigned t = 1; t < threads; ++t) pool.emplace_back(worker, t);
  worker(0);
  for (auto& th : pool) th.join();

  ExhaustiveResult out;
  out.variant = opt.variant;
  out.grid = opt.grid;
  out.grid_description = describe_grid(opt.grid, spec, count_grid(spec, keys));
  out.threads = threads;
  for (std::size_t pi = 0; pi < np; ++pi) {
    SearchTally total;
    for (unsigned t = 0; t < threads; ++t) merge(total, accs[t][pi]);
    total.r.precision = opt.precisions[pi];
    total.r.fallback_precision = fallback_digits(opt.variant, opt.precisions[pi]);
    out.precisions.push_back(std::move(total.r));
  }
  out.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

}  // namespace wtcheck
