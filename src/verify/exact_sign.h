// Exact sign of a*b - c*d for floats a, b, c, d, in integer arithmetic: each product of
// two 24-bit significands is a 48-bit integer times a power of two, and two such values
// are compared exactly after aligning them. No floating-point operation is involved, so
// this is independent of the double fallback whose exactness it checks.
#pragma once

#include <optional>

namespace wtcheck {

// -1, 0 or +1; nullopt when an input is infinite or NaN.
std::optional<int> exact_sign_of_difference_of_products(float a, float b, float c, float d);

}  // namespace wtcheck
