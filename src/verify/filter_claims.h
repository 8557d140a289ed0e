// The oracle's double filter for the sign of a 3x3 determinant (oracle/exact_det.h),
// checked on the determinants the oracle takes on every generator's cases: where it
// answers, its sign is the exact sign, decided in GMP rationals.
#pragma once

#include <cstdint>

#include "verify/claims.h"

namespace wtcheck {

// The claim `exact_sign_filter`, on the first `cases` cases of every generator (at most
// kFilterPairsPerGenerator pairs each) from `seed`.
Claim check_sign_filter_claim(std::uint64_t cases, std::uint64_t seed);

// Pairs per generator the claim takes at most: each gives five determinants, each decided
// exactly in rationals.
inline constexpr std::uint64_t kFilterPairsPerGenerator = 4096;

}  // namespace wtcheck
