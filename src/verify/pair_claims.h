// Claims checked pair by pair on generator cases (every family), with the instrumented
// watertight kernel and exact arithmetic:
//  sign_conservative, anticommutativity, fallback_exact, fallback_cast (Sec. 3.1-3.2),
//  det_zero_degenerate, det_zero_parallel (Sec. 3.1), shear_bound, shear_assumptions
//  (Sec. 3.3), float_products_exact (Sec. 3.2's argument).
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <vector>

#include "kernels/registry.h"
#include "verify/claims.h"

namespace wtcheck {

struct PairClaimsConfig {
  std::uint64_t cases = 20000;  // per generator
  std::uint64_t seed = 1;
  unsigned threads = 1;          // the counts and counterexamples do not depend on it
  std::filesystem::path out;     // counterexamples go to out/counterexamples/
  // The kernel checked: null for the shipped `watertight`. Another must have the
  // instrumented edge stage (KernelInfo::edges); tests plant broken kernels here.
  const KernelInfo* kernel = nullptr;
  // Called from worker threads with (cases done, cases total); may be empty.
  std::function<void(std::uint64_t, std::uint64_t)> progress;
};

std::vector<Claim> check_pair_claims(const PairClaimsConfig& cfg);

}  // namespace wtcheck
