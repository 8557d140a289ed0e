// The differential fuzz target: bytes -> a ray and a small patch (case_codec.h), skipped
// when outside the kernels' contract (fuzz_contract.h), else judged for every gated kernel
// (fuzz_kernels.h) against the exact oracle by the judge (judge/judge.h) that campaigns,
// `replay` and the shrinker use, and checked by the sign checks of `wtcheck verify`
// (claims 1-3). A crack or a false negative outside the band and inside the paper's premise
// (no underflow, no overflow: oracle/premise.h), or a sign violation of a gated kernel (but
// for the known effect of the fallback's cast to float), is a finding: the case is printed
// as a wtcheck-case/1 file and the process traps.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "judge/gate_rule.h"
#include "judge/judge.h"
#include "case_codec.h"
#include "fuzz_contract.h"
#include "fuzz_finding.h"
#include "fuzz_kernels.h"
#include "oracle/oracle.h"
#include "judge/sign_checks.h"

namespace {

using namespace wtcheck;

constexpr const char* kTarget = "differential";

std::string sign_violation_names(const SignViolations& s) {
  std::string out;
  auto add = [&](const char* name, std::uint64_t n) {
    if (n == 0) return;
    if (!out.empty()) out.append(", ");
    out.append(name).append(" ").append(std::to_string(n));
  };
  add("conservative", s.conservative);
  add("anticommutative", s.anticommutative);
  add("shared_sign_mismatch", s.shared_sign_mismatch);
  add("fallback_wide", s.fallback_wide);
  return out;
}

// The sign checks' violations, except the shared-edge sign mismatches that the paper's
// cast of the double fallback back to float causes (Appendix A; counted apart as
// fallback_cast, and harmless: the cast only turns an exact sign into 0, a tie that both
// triangles count as inside): claim 2 is checked again with each fallback's exact sign.
SignViolations sign_violations(const Case& c, const std::vector<EdgeSample>& samples) {
  SignViolations sv;
  for (const EdgeSample& s : samples) check_edge_signs(s, sv);
  check_anticommutativity(c.triangles, samples, sv);
  if (sv.shared_sign_mismatch > 0 && sv.fallback_cast > 0) {
    std::vector<EdgeSample> exact = samples;
    auto sign = [](double x) { return x > 0 ? 1.0f : x < 0 ? -1.0f : 0.0f; };
    for (EdgeSample& s : exact)
      if (s.fell_back) s.U = sign(s.Uw), s.V = sign(s.Vw), s.W = sign(s.Ww);
    SignViolations again;
    check_anticommutativity(c.triangles, exact, again);
    sv.shared_sign_mismatch = again.shared_sign_mismatch;
  }
  return sv;
}

void judge_kernel(const KernelInfo& kernel, const Case& c, const CaseFacts& facts) {
  static Judge judge;
  const Judgement o = judge.run(kernel, c, facts);
  // The paper's guarantee: the gate rule restricted to the paper's premise (a failure that
  // an underflow causes is counted by campaigns, but it is not a bug of these kernels).
  const GatedFailures g = gated_failures(o.counts, GateRule{GatePremise::paper});
  if (g.total() > 0) {
    std::string kinds;
    if (g.false_negatives) kinds = failure_kind_name(int(Verdict::false_negative));
    if (g.cracks) kinds.append(kinds.empty() ? "" : ", ").append(failure_kind_name(int(Verdict::crack)));
    fuzz::report_case_finding(kTarget, std::string(kernel.name) + ": " + kinds, c);
  }
  if (!kernel.edges) return;
  std::vector<EdgeSample> samples;
  for (const Triangle& t : c.triangles) samples.push_back(kernel.edges(c.ray, t));
  const SignViolations sv = sign_violations(c, samples);
  if (sv.total() > 0)
    fuzz::report_case_finding(kTarget, std::string(kernel.name) + ": sign check failed (" + sign_violation_names(sv) + ")", c);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const Case c = fuzz::decode_case(data, size);
  if (fuzz::outside_contract(c)) return -1;  // not kept in the corpus
  oracle::Stats stats;
  CaseFacts facts;
  facts.establish(c, stats);
  for (const KernelInfo* k : fuzz::gated_kernels()) judge_kernel(*k, c, facts);
  return 0;
}
