// The judgement of one kernel on one case against the oracle: the single
// definition of every verdict, shared by campaigns, replay and the shrinker.
// See docs/verdicts.md.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <string_view>

#include "judge/patch_topology.h"
#include "judge/counts.h"
#include "geometry/triangle.h"
#include "kernels/kernel.h"
#include "oracle/oracle.h"

namespace wtcheck {

enum class Verdict { false_negative, false_positive, crack, double_hit, nonfinite_result, single_hit_violation };
inline constexpr int kVerdictCount = 6;
std::string_view to_string(Verdict v);

// Everything about a case that does not depend on the kernel.
struct CaseContext {
  std::span<const Triangle> triangles;
  std::span<const oracle::PairResult> oracle;
  PatchTopology all;    // the whole patch
  PatchTopology front;  // the front-facing triangles only (for backface-culling kernels)
  // Per triangle and edge: the edge bounds the patch as the ray sees it. True for
  // edges used once, and for shared edges whose two triangles project to the same
  // side of the edge along the ray (a fold seen edge-on: a silhouette).
  std::vector<std::array<bool, 3>> open_all, open_front;
  // What every kernel's verdicts read of each pair, in a byte (PairFlag bits) and in the
  // band flags (in band for a two-sided kernel, for a backface-culling one; what the
  // metamorphic relations forgive too); the pairs that meet an edge or a vertex exactly
  // (the shared-feature checks look at no other); pairs outside the paper's premise,
  // counted once.
  std::vector<std::uint8_t> pair_flags;
  std::vector<char> in_band, in_band_cull;
  std::vector<std::uint32_t> feature_pairs;
  std::uint64_t pairs_outside_premise = 0;
  std::vector<char> front_flags;  // scratch
};
// The bits of CaseContext::pair_flags.
enum PairFlag : std::uint8_t {
  kExpectedHit = 1,      // the oracle's hit, both faces
  kExpectedHitCull = 2,  // the oracle's hit, front faces only
  kOutsidePremise = 4,   // !PairResult::premise.holds()
};
// Fills `ctx`, reusing its storage (campaigns keep one per thread).
void make_case_context(std::span<const Triangle> tris, std::span<const oracle::PairResult> oracle,
                       CaseContext& ctx);
CaseContext make_case_context(std::span<const Triangle> tris,
                              std::span<const oracle::PairResult> oracle);
// The same when `ctx.all` already holds analyze_patch(tris, {}) (the oracle's vertex ids
// come from it).
void finish_case_context(std::span<const Triangle> tris, std::span<const oracle::PairResult> oracle,
                         CaseContext& ctx);

// Which failure verdicts occurred on a case: bit v for Verdict v.
using VerdictMask = std::uint32_t;

// Adds the case's counts (cases = 1) to `into` and returns which failure verdicts
// occurred. A campaign adds every case of a kernel into one tally.
VerdictMask decide_verdicts(const CaseContext& ctx, bool culls_backfaces,
                            std::span<const std::optional<KernelHit>> hits, Counts& into);

}  // namespace wtcheck
