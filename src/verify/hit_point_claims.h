// The `hit_point_bound` claims of `wtcheck verify`, one per kernel that claims a hit-point
// error bound (kernels/hit_point.h, docs/hit_point.md): for every hit the kernel reports on
// the cases of every generator and on the primary rays of two scenes (a sphere far from the
// origin, an icosphere), the exact hit point p* lies in the claimed box around o + t d. Two
// negative controls, the box without its term for t's error and the box halved: one of them
// must fail somewhere, or the check could not have failed (a kernel whose t is nearly exact,
// as Moller-Trumbore in double, passes the first).
#pragma once

#include <cstdint>
#include <filesystem>
#include <vector>

#include "verify/claims.h"

namespace wtcheck {

std::vector<Claim> check_hit_point_claims(std::uint64_t cases, std::uint64_t rays, std::uint64_t seed, unsigned threads,
                                          const std::filesystem::path& stage);

}  // namespace wtcheck
