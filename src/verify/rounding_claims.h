// Appendix B's rounding workaround, checked for every finite float: multiplying a positive
// number by 1 + 2^-23 rounds it up and by 1 - 2^-23 rounds it down, and the up()/dn()
// helpers for either sign.
#pragma once

#include "verify/claims.h"

namespace wtcheck {

Claim check_rounding_claim(unsigned threads);

}  // namespace wtcheck
