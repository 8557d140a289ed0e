// Bounded exhaustive verification of the watertight test (Woop, Benthin, Wald,
// JCGT 2013, Sections 3-3.2) at reduced precision: the kernel of
// kernels/watertight.h instantiated with P-bit binary floats (P = 6, 8, 11; the
// fallback has 2P + 1 bits), run on every ray of a small grid against patches of
// two triangles sharing an edge and closed fans of 4-6 triangles, and judged
// exactly (integer / rational arithmetic, no rounding anywhere in the judge):
//
//  * cracks: the origin of the transformed 2D problem lies in the closed triangle
//    spanned by the P-bit transformed vertices of some triangle of the patch, yet no
//    triangle reports a hit. The paper treats the rounded transformed vertices as
//    exact inputs of the 2D stage (Section 3.1), so this is its watertightness claim.
//  * geometric misses: the exact ray line passes through the original patch (a
//    triangle's interior, a shared edge, the fan's centre, the outer boundary) and
//    no triangle reports a hit. When every transformed vertex is exact (the shear is
//    representable and no product rounds) this is the same question as above and a
//    miss is a crack; when the transform rounds, the kernel answers for slightly
//    moved vertices, and misses near the outer boundary are expected, not cracks.
//  * claim 1 (sign conservativeness): every nonzero P-bit edge value U, V, W has the
//    sign of the exact edge value of the same P-bit transformed vertices.
//  * claim 2 (anti-commutativity): a shared edge's P-bit value in one triangle is
//    exactly the negation of its value in the other (+0 and -0 compare equal; the
//    cases where both are zero are counted separately).
//  * claim 3 (fallback exactness): whenever the fallback runs, its edge values have
//    exactly the sign of the exact edge values (zero exactly when those are zero).
//  * single hit: a ray whose exact line meets a shared edge between triangles facing the
//    same way, or the centre of a fan whose triangles all face the same way, is reported
//    once per crossing (kernels/watertight_single.h claims it; the paper's kernel is its
//    negative control). A claim where the transform is exact; where it rounds, the kernel
//    answers for moved vertices and differences are reported apart, as for misses. For
//    watertight_single every hit is also checked against the displaced-ray rule evaluated
//    exactly on the P-bit transformed vertices.
//
// Negative controls (ExhaustiveVariant other than watertight*) run the same
// enumeration with deliberately broken tests, to show that the judge can fail.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "geometry/case.h"

namespace wtcheck {

enum class ExhaustiveVariant {
  watertight,              // the kernel with its wide fallback: the paper's algorithm
  watertight_single,       // kernels/watertight_single.h: the tie-break for exact zeros
  watertight_no_fallback,  // the kernel without the fallback
  strict_edges,            // control: the kernel's arithmetic, but a zero edge value counts as outside
  fma_edges,               // control: edge values as fma(x, y', -fl(y x')), one product unrounded
  narrow_fallback,         // control: the fallback in P + 1 bits, too few for exact products
  moller_trumbore,         // control: kernels/moller_trumbore.h evaluated in P-bit arithmetic
};
std::string_view to_string(ExhaustiveVariant v);
std::optional<ExhaustiveVariant> exhaustive_variant_from_string(std::string_view s);

enum class ExhaustiveGrid {
  reduced,  // a few seconds: used by the tests
  full,     // about a minute
};

struct ExhaustiveOptions {
  ExhaustiveGrid grid = ExhaustiveGrid::full;
  std::vector<int> precisions{6, 8, 11};  // supported: 6, 8, 11
  ExhaustiveVariant variant = ExhaustiveVariant::watertight;
  unsigned threads = 0;                 // 0: std::thread::hardware_concurrency()
  std::uint64_t crosscheck_every = 61;  // re-judge with GMP rationals the rays whose case number
                                        // (patch index * 1024 + ray index) is a multiple of n (0: never)
  bool shared_edges = true;             // enumerate the two-triangle patches
  bool fans = true;                     // enumerate the closed fans
};

// Where the exact ray line meets the original patch (first match in this order).
enum class PatchLocation {
  interior,        // interior of some triangle
  shared_edge,     // relative interior of a shared edge whose two triangles face the same way
  folded_edge,     // ... of a shared edge on the silhouette (the triangles face opposite ways)
  center_vertex,   // the fan's centre, every triangle facing the same way
  folded_vertex,   // the fan's centre on the silhouette
  outer_boundary,  // only the patch's outer edges or outer vertices (incl. the shared edge's ends)
  none,            // the line misses the closed patch (or is parallel to every triangle)
};
inline constexpr int kPatchLocations = 7;
std::string_view to_string(PatchLocation l);

struct Counterexample {
  bool found = false;
  Case example;        // the patch and the ray; every coordinate is exact in P bits
  std::string detail;  // the numbers: P-bit transformed vertices, edge values, exact signs
};

struct LocationCounts {
  std::uint64_t rays = 0;                      // rays whose exact line meets the patch here
  std::uint64_t misses_exact_transform = 0;    // ... no hit, all transformed vertices exact: cracks
  std::uint64_t misses_rounded_transform = 0;  // ... no hit, the transform rounded (see above)
  std::uint64_t exact_transform_rays = 0;      // rays here whose transform was exact
};

struct PrecisionResult {
  int precision = 0;           // P, significand bits
  int fallback_precision = 0;  // significand bits of the fallback (0: none)
  double thread_seconds = 0;   // time spent at this precision, summed over threads

  std::uint64_t configurations = 0;  // patches (shared-edge pairs + fans)
  std::uint64_t shared_edge_configurations = 0, fan_configurations = 0;
  std::uint64_t rays = 0;            // (patch, ray) cases run
  std::uint64_t triangle_tests = 0;  // kernel calls
  std::uint64_t unrepresentable_skipped = 0;  // rays or vertices not exact in P bits (grid bug if > 0)
  std::uint64_t exact_transform_rays = 0;     // every transformed vertex of the patch exact
  std::uint64_t fallbacks = 0;                // triangle tests that ran the fallback

  // Cracks in the transformed P-bit geometry (the paper's claim).
  std::uint64_t expected_hits = 0;  // origin in some closed transformed triangle
  std::uint64_t cracks = 0;
  // Hits although the origin is outside every closed transformed triangle; 0 when the
  // edge signs are exact (with the fallback), possible without it (Section 3.2).
  std::uint64_t false_hits_transformed = 0;

  // The geometric rule, by where the exact line meets the original patch.
  LocationCounts location[kPatchLocations];
  std::uint64_t geometric_misses_exact_transform = 0;  // sum over locations: cracks
  std::uint64_t geometric_misses_rounded_transform = 0;
  // ... of those, on a shared edge, at the fan centre or in a triangle's interior
  std::uint64_t geometric_inner_misses_rounded_transform = 0;

  std::uint64_t claim1_checked = 0, claim1_violations = 0;  // nonzero P-bit edge values
  std::uint64_t claim2_checked = 0, claim2_violations = 0;  // shared-edge value pairs
  std::uint64_t claim2_both_zero = 0;               // pairs where both P-bit values are zero
  std::uint64_t claim2_final_sign_violations = 0;   // after the fallback: signs not opposite
  std::uint64_t claim3_checked = 0, claim3_violations = 0;  // fallback edge values

  // Self-checks of the harness: must be 0.
  std::uint64_t decision_mismatches = 0;        // the kernel's hit is not what its own edge values imply
  std::uint64_t classification_mismatches = 0;  // exact transform, yet 2D and 3D signs differ
  std::uint64_t crosscheck_rays = 0, crosscheck_mismatches = 0;  // GMP re-judgement

  // The arithmetic itself (not a verdict): subtractions of the kernel's 2D stage
  // (translation, shear, edge functions, fallback) redone from the kernel's operands,
  // and those Boost rounds differently from IEEE round-to-nearest-even. Boost 1.74
  // (boostorg/multiprecision#251) computes an effective subtraction whose operands'
  // exponents differ by exactly P + 1 as the tie a - ulp/2 and rounds that to even: one
  // ulp too small in magnitude when a's significand is odd (and b is not a power of 2).
  // Still monotone, sign-exact and antisymmetric (test_exhaustive checks this), which is
  // all the paper's argument needs of the subtraction; products are correctly rounded.
  std::uint64_t subtractions_checked = 0, subtractions_misrounded = 0;
  std::uint64_t misrounded_in_shear = 0, misrounded_in_edges = 0, misrounded_in_fallback = 0;

  Counterexample first_crack, first_false_hit, first_geometric_miss_exact, first_geometric_miss_rounded,
      first_geometric_inner_miss_rounded, first_claim1, first_claim2, first_claim3, first_decision_mismatch, first_classification_mismatch,
      first_crosscheck_mismatch;

  // Rays whose exact line meets a shared edge of two triangles facing the same way or
  // the centre of a fan facing one way (and no fold or outer boundary); those with an
  // exact transform not reported once per crossing (violations: part of ok() only for a
  // variant that claims a single hit), and those with a rounded transform (reported).
  bool single_hit_claimed = false;
  std::uint64_t single_hit_checked = 0, single_hit_violations = 0, single_hit_differences_rounded_transform = 0;
  Counterexample first_single_hit_violation;

  // No crack, no claim violated, no harness self-check failed, nothing skipped, and
  // (with a fallback, whose edge signs are exact) no hit outside the transformed triangles.
  bool ok() const;
};

struct ExhaustiveResult {
  ExhaustiveVariant variant = ExhaustiveVariant::watertight;
  ExhaustiveGrid grid = ExhaustiveGrid::full;
  std::string grid_description;
  unsigned threads = 1;
  double wall_seconds = 0;
  std::vector<PrecisionResult> precisions;
  bool ok() const;
};

// Runs the enumeration at each requested precision (throws std::invalid_argument
// for an unsupported precision).
ExhaustiveResult run_exhaustive(const ExhaustiveOptions& options);

// The grid: directions, lattices, targets and counts (independent of the precision).
std::string describe_exhaustive_grid(ExhaustiveGrid grid);

// A plain-text report of all counts and first counterexamples.
std::string format_exhaustive_report(const ExhaustiveResult& result);

}  // namespace wtcheck
