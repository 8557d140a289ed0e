// What the bounded exhaustive search counts at one precision, merged across threads with
// the first counterexample of each kind (the lowest case sequence number).
#pragma once

#include <algorithm>
#include <cstdint>
#include <iterator>
#include <limits>

#include "verify/exhaustive.h"

namespace wtcheck::search_detail {

// Accumulation with first counterexamples ordered by the case's sequence number.

enum CxKind {
  kCrack,
  kFalseHit,
  kGeoMissExact,
  kGeoMissRounded,
  kGeoInnerMissRounded,
  kClaim1,
  kClaim2,
  kClaim3,
  kDecision,
  kClassification,
  kCrosscheck,
  kSingleHit,
  kCxKinds
};

inline Counterexample PrecisionResult::* const kCxMember[kCxKinds] = {
    &PrecisionResult::first_crack,
    &PrecisionResult::first_false_hit,
    &PrecisionResult::first_geometric_miss_exact,
    &PrecisionResult::first_geometric_miss_rounded,
    &PrecisionResult::first_geometric_inner_miss_rounded,
    &PrecisionResult::first_claim1,
    &PrecisionResult::first_claim2,
    &PrecisionResult::first_claim3,
    &PrecisionResult::first_decision_mismatch,
    &PrecisionResult::first_classification_mismatch,
    &PrecisionResult::first_crosscheck_mismatch,
    &PrecisionResult::first_single_hit_violation,
};

struct SearchTally {
  PrecisionResult r;
  std::uint64_t seq[kCxKinds];
  SearchTally() { std::fill(std::begin(seq), std::end(seq), std::numeric_limits<std::uint64_t>::max()); }
};


// Every count of PrecisionResult, for merging.
inline std::uint64_t PrecisionResult::* const kCounters[] = {
    &PrecisionResult::configurations,
    &PrecisionResult::shared_edge_configurations,
    &PrecisionResult::fan_configurations,
    &PrecisionResult::rays,
    &PrecisionResult::triangle_tests,
    &PrecisionResult::unrepresentable_skipped,
    &PrecisionResult::exact_transform_rays,
    &PrecisionResult::fallbacks,
    &PrecisionResult::expected_hits,
    &PrecisionResult::cracks,
    &PrecisionResult::false_hits_transformed,
    &PrecisionResult::geometric_misses_exact_transform,
    &PrecisionResult::geometric_misses_rounded_transform,
    &PrecisionResult::geometric_inner_misses_rounded_transform,
    &PrecisionResult::claim1_checked,
    &PrecisionResult::claim1_violations,
    &PrecisionResult::claim2_checked,
    &PrecisionResult::claim2_violations,
    &PrecisionResult::claim2_both_zero,
    &PrecisionResult::claim2_final_sign_violations,
    &PrecisionResult::claim3_checked,
    &PrecisionResult::claim3_violations,
    &PrecisionResult::decision_mismatches,
    &PrecisionResult::classification_mismatches,
    &PrecisionResult::crosscheck_rays,
    &PrecisionResult::crosscheck_mismatches,
    &PrecisionResult::subtractions_checked,
    &PrecisionResult::subtractions_misrounded,
    &PrecisionResult::misrounded_in_shear,
    &PrecisionResult::misrounded_in_edges,
    &PrecisionResult::misrounded_in_fallback,
    &PrecisionResult::single_hit_checked,
    &PrecisionResult::single_hit_violations,
    &PrecisionResult::single_hit_differences_rounded_transform,
};

inline void merge(SearchTally& into, const SearchTally& from) {
  for (auto m : kCounters) into.r.*m += from.r.*m;
  for (int l = 0; l < kPatchLocations; ++l) {
    into.r.location[l].rays += from.r.location[l].rays;
    into.r.location[l].misses_exact_transform += from.r.location[l].misses_exact_transform;
    into.r.location[l].misses_rounded_transform += from.r.location[l].misses_rounded_transform;
    into.r.location[l].exact_transform_rays += from.r.location[l].exact_transform_rays;
  }
  into.r.thread_seconds += from.r.thread_seconds;
  into.r.single_hit_claimed = into.r.single_hit_claimed || from.r.single_hit_claimed;
  for (int k = 0; k < kCxKinds; ++k)
    if (from.seq[k] < into.seq[k]) {
      into.seq[k] = from.seq[k];
      into.r.*kCxMember[k] = from.r.*kCxMember[k];
    }
}

}  // namespace wtcheck::search_detail
