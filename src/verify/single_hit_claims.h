// The `single_hit` claim of `wtcheck verify`: `watertight_single` (docs/single_hit.md)
// reports a ray through an inner edge or vertex exactly once, keeps the watertight
// kernel's zero false negatives and cracks, and the paper's kernel, its negative control,
// does not report them once.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string_view>

#include "verify/claims.h"
#include "verify/exhaustive.h"

namespace wtcheck {

// The campaign evidence (watertight_single, watertight_single_cull and watertight on
// `cases` cases of every generator, failures saved under `stage`/single_hit) and the
// bounded exhaustive search of watertight_single at 6, 8 and 11 bits (its report written
// to `stage`/exhaustive_single_hit.txt); `paper_kernel` is the search of the paper's
// kernel on the same grid, the negative control.
Claim check_single_hit_claim(const ExhaustiveResult& paper_kernel, std::string_view grid_name, std::uint64_t cases,
                             std::uint64_t seed, unsigned threads, const std::filesystem::path& stage);

}  // namespace wtcheck
