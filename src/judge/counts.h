// What the judge counts for one kernel on some cases (one case, a generator's, a whole
// campaign's): verdicts, metamorphic relations and sign checks. docs/verdicts.md.
#pragma once

#include <array>
#include <cstdint>

#include "judge/sign_checks.h"

namespace wtcheck {

// Verdict counts of one kernel on one generator (see docs/verdicts.md).
struct Counts {
  std::uint64_t cases = 0;
  std::uint64_t pairs = 0;
  std::uint64_t false_negatives = 0;
  std::uint64_t false_positives = 0;
  std::uint64_t cracks = 0;
  // Cases where the ray exactly meets an inner edge or a shared vertex and the kernel
  // reports more than one of its triangles (one crossing counted twice), in total and by
  // where (a case can count at several places); beside them the cases with two hits at a
  // silhouette edge (a touch, where 0 or 2 is right: not in the total); and the cases
  // where an inner edge or vertex the ray meets is not reported exactly once.
  std::uint64_t double_hits = 0;
  std::uint64_t double_hits_inner_edge = 0;
  std::uint64_t double_hits_silhouette_edge = 0;
  std::uint64_t double_hits_inner_vertex = 0;
  std::uint64_t double_hits_boundary_vertex = 0;
  std::uint64_t single_hit_violations = 0;
  std::uint64_t boundary_misses = 0;
  std::uint64_t boundary_hits = 0;
  // Pairs outside the paper's premise (their float computation underflows or overflows,
  // oracle/premise.h), and of the failures above those that lie there: a false negative
  // or positive on such a pair, a crack on a case with such a pair among the ones the ray
  // may hit (docs/verdicts.md).
  std::uint64_t pairs_outside_premise = 0;
  std::uint64_t false_negatives_outside_premise = 0;
  std::uint64_t false_positives_outside_premise = 0;
  std::uint64_t cracks_outside_premise = 0;
  std::uint64_t fallbacks = 0;
  std::uint64_t nonfinite_results = 0;
  std::uint64_t t_error_ulps_max = 0;
  // Cases on which a metamorphic relation failed, in total and per relation
  // (cyclic, winding, scale, relabel).
  std::uint64_t metamorphic_violations = 0;
  std::array<std::uint64_t, 4> metamorphic_by_relation{};
  // Of those, cases where a differing triangle's pair is outside the tolerance band.
  std::uint64_t metamorphic_outside_band = 0;
  // Instrumented watertight-family kernels only (src/judge/sign_checks.h): pairs whose
  // edge functions were checked, and what the checks found (claims 1-3 by kind, and the
  // edge signs lost by the fallback's cast to float, which the claims do not cover).
  std::uint64_t sign_checked_pairs = 0;
  SignViolations sign;
  std::uint64_t sign_violations() const { return sign.total(); }

  Counts& operator+=(const Counts& o) {
    cases += o.cases;
    pairs += o.pairs;
    false_negatives += o.false_negatives;
    false_positives += o.false_positives;
    cracks += o.cracks;
    double_hits += o.double_hits;
    double_hits_inner_edge += o.double_hits_inner_edge;
    double_hits_silhouette_edge += o.double_hits_silhouette_edge;
    double_hits_inner_vertex += o.double_hits_inner_vertex;
    double_hits_boundary_vertex += o.double_hits_boundary_vertex;
    single_hit_violations += o.single_hit_violations;
    boundary_misses += o.boundary_misses;
    boundary_hits += o.boundary_hits;
    pairs_outside_premise += o.pairs_outside_premise;
    false_negatives_outside_premise += o.false_negatives_outside_premise;
    false_positives_outside_premise += o.false_positives_outside_premise;
    cracks_outside_premise += o.cracks_outside_premise;
    fallbacks += o.fallbacks;
    nonfinite_results += o.nonfinite_results;
    if (o.t_error_ulps_max > t_error_ulps_max) t_error_ulps_max = o.t_error_ulps_max;
    metamorphic_violations += o.metamorphic_violations;
    metamorphic_outside_band += o.metamorphic_outside_band;
    for (std::size_t i = 0; i < metamorphic_by_relation.size(); ++i) metamorphic_by_relation[i] += o.metamorphic_by_relation[i];
    sign_checked_pairs += o.sign_checked_pairs;
    sign += o.sign;
    return *this;
  }
  bool operator==(const Counts&) const = default;
};

}  // namespace wtcheck
