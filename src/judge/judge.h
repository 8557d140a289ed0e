// The judge: the one place where a kernel's answers on a case become verdicts. Given a
// case, it classifies every triangle once with the exact oracle and builds the patch
// context (CaseFacts); given a kernel's hits on it, it decides every verdict
// (verdicts.h), re-runs the metamorphic relations (metamorphic.h) and, for an
// instrumented kernel, checks the edge signs (sign_checks.h). Campaigns, replay, the
// shrinker, the benchmarks, the verifier and the tests all judge through here.
#pragma once

#include <optional>
#include <span>
#include <vector>

#include "geometry/case.h"
#include "geometry/triangle_columns.h"
#include "judge/counts.h"
#include "judge/failure_kinds.h"
#include "judge/metamorphic.h"
#include "judge/sign_checks.h"
#include "judge/verdicts.h"
#include "kernels/registry.h"
#include "oracle/oracle.h"

namespace wtcheck {

// Everything about a case that does not depend on the kernel: the oracle's result for
// each triangle and the patch context built on them. It refers to the case's triangles,
// so it lives no longer than the case, and is neither copied nor moved (the context
// points into it); a campaign keeps one per case slot and reuses its storage.
class CaseFacts {
 public:
  CaseFacts() = default;
  CaseFacts(const CaseFacts&) = delete;
  CaseFacts& operator=(const CaseFacts&) = delete;

  // Classifies every triangle of `c` once and builds the context.
  void establish(const Case& c, oracle::Stats& stats) {
    identify_vertices(c);
    classify(c, stats);
    build_context(c);
  }
  // The three steps apart, in this order (the campaign times the oracle alone): the
  // patch's vertex and edge ids, which the oracle shares its vertex frames by; the
  // oracle; the rest of the context.
  void identify_vertices(const Case& c);
  void classify(const Case& c, oracle::Stats& stats);
  void build_context(const Case& c);

  std::span<const oracle::PairResult> oracle() const { return {oracle_.data(), oracle_size_}; }
  const CaseContext& context() const { return context_; }
  // The case's triangles by columns, for the kernels' lane screens (made with the context).
  const TriangleColumns& columns() const { return columns_.columns(); }

 private:
  std::span<oracle::PairResult> results() { return {oracle_.data(), oracle_size_}; }
  std::vector<oracle::PairResult> oracle_;  // the first oracle_size_ are the case's
  std::size_t oracle_size_ = 0;
  CaseContext context_;
  TriangleColumnStore columns_;
};

// One kernel on one case.
struct Judgement {
  // The case's contribution to the kernel's counts (cases = 1): verdicts, metamorphic
  // relations and, for instrumented kernels, sign checks. `fallbacks` only from run().
  Counts counts;
  FailureMask failures = 0;  // the failure kinds (failure_kinds.h) that occurred
  MetamorphicResult metamorphic;  // which relations failed, and which outside the band
  bool fails(int kind) const { return (failures >> kind) & 1u; }
};

// Judges kernels on cases: start() once per case, then judge() for each kernel's answers on
// it. It keeps what the kernels share (the transformed copies of the metamorphic
// relations, the sign checks of an instrumented 2D stage several kernels use) and the
// scratch space: one per thread.
class Judge {
 public:
  // The case the next judge() calls are about; `c` and `facts` must outlive them.
  void start(const Case& c, const CaseFacts& facts);
  // Judges `hits`, the kernel's answers on the started case (one per triangle).
  Judgement judge(const KernelInfo& kernel, std::span<const std::optional<KernelHit>> hits);
  // The same, the case's counts added to `into` (a campaign's tally of the kernel); the
  // relations' result goes to `relations` if given.
  FailureMask judge(const KernelInfo& kernel, std::span<const std::optional<KernelHit>> hits, Counts& into,
                    MetamorphicResult* relations = nullptr);
  // start(c, facts), then judge(kernel, hits).
  Judgement judge(const KernelInfo& kernel, const Case& c, const CaseFacts& facts,
                  std::span<const std::optional<KernelHit>> hits);
  // Runs the kernel on `c` and judges its answers; `hits_out` (if given) receives them.
  Judgement run(const KernelInfo& kernel, const Case& c, const CaseFacts& facts,
                std::vector<std::optional<KernelHit>>* hits_out = nullptr);

 private:
  const SignViolations& sign_checks(EdgeProbe probe);

  const Case* case_ = nullptr;
  const CaseFacts* facts_ = nullptr;
  MetamorphicChecker metamorphic_;
  // The sign checks of this case, per instrumented 2D stage (kernels may share one).
  std::vector<std::pair<EdgeProbe, SignViolations>> signs_;
  // The samples and exact edge signs of the probe being checked, and of the case's
  // previous probe.
  std::vector<EdgeSample> samples_, previous_samples_;
  std::vector<ExactEdgeSigns> exact_, previous_exact_;
  std::vector<std::optional<KernelHit>> hits_;
};

// From the case alone: oracle, kernel, judgement (replay, the shrinker, the corpus).
Judgement judge_case(const KernelInfo& kernel, const Case& c);

}  // namespace wtcheck
