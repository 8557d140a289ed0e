// The judgement of one kernel on one case against the oracle: the single
// definition of every verdict, shared by campaigns, replay and the shrinker.
// See docs/verdicts.md.
#pragma once

#include <array>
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
  std::vector<char> front_flags;  // scratch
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

struct CaseOutcome {
  Counts counts;                          // this case's contribution (cases = 1)
  std::array<bool, kVerdictCount> failed{};  // which failure verdicts occurred
};

CaseOutcome decide_verdicts(const CaseContext& ctx, bool culls_backfaces,
                       std::span<const std::optional<KernelHit>> hits);

}  // namespace wtcheck
